// The ECU's 64-bit tick count (platform/include/halftruck/platform/tick_count.hpp),
// read while its interrupt handler may run between any two of the reader's
// word loads, near the 32-bit low word's wrap (49.7 days at 1 kHz) and the
// high word's. Every value read is one the count really held, the one before
// the handler or the one after, and reads never go backwards. The control: a
// reader without the second look at the high word does read a torn value.
#include "halftruck/platform/tick_count.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace halftruck::platform {
namespace {

struct Machine;

// One word of the count; each load may first let the handler run.
struct Word {
    std::uint32_t value = 0;
    Machine* machine = nullptr;
    operator std::uint32_t() const;
    Word& operator=(std::uint32_t v) {
        value = v;
        return *this;
    }
};

struct Machine {
    Word low{0, this}, high{0, this};
    int loads = 0;
    int interrupt_before_load = -1;  // the reader's load before which the handler runs
    bool in_handler = false;

    void before_load() {
        if (in_handler || loads++ != interrupt_before_load) return;
        in_handler = true;
        advance_tick_count(low, high);
        in_handler = false;
    }
    std::uint64_t count() const { return (static_cast<std::uint64_t>(high.value) << 32) | low.value; }
};

Word::operator std::uint32_t() const {
    machine->before_load();
    return value;
}

// The reader that the header's comment warns against: one look at each word.
std::uint64_t read_once(const Word& low, const Word& high) {
    const std::uint32_t l = low;
    const std::uint32_t h = high;
    return (static_cast<std::uint64_t>(h) << 32) | l;
}

constexpr std::uint64_t kWrap = std::uint64_t{1} << 32;

TEST(TickCount, TheHandlerCarriesIntoTheHighWord) {
    Machine m;
    set_tick_count(m.low, m.high, kWrap - 2);
    advance_tick_count(m.low, m.high);
    EXPECT_EQ(m.count(), kWrap - 1);
    advance_tick_count(m.low, m.high);
    EXPECT_EQ(m.count(), kWrap);
    set_tick_count(m.low, m.high, 3 * kWrap - 1);
    advance_tick_count(m.low, m.high);
    EXPECT_EQ(m.count(), 3 * kWrap);
}

TEST(TickCount, AReadInterruptedAnywhereIsTheCountBeforeOrAfter) {
    for (const std::uint64_t start :
         {std::uint64_t{0}, kWrap - 2, kWrap - 1, kWrap, 2 * kWrap - 1, ~std::uint64_t{0} - 1}) {
        for (int at = -1; at < 6; ++at) {  // -1: no interrupt
            SCOPED_TRACE(::testing::Message() << "count " << start << ", handler before load " << at);
            Machine m;
            set_tick_count(m.low, m.high, start);
            m.interrupt_before_load = at;
            const std::uint64_t read = read_tick_count(m.low, m.high);
            const std::uint64_t after = m.count();
            EXPECT_TRUE(read == start || read == after) << read;
            EXPECT_EQ(after, at >= 0 && at < 3 ? start + 1 : start);  // 3 loads unless a carry made it retry
        }
    }
}

TEST(TickCount, ReadsNeverGoBackwardsAcrossTheWrap) {
    // Reads back to back from 40 ticks before the wrap to 40 after, the
    // handler running before every load in turn (every position in a read).
    for (int period = 2; period <= 7; ++period) {
        SCOPED_TRACE(::testing::Message() << "a tick every " << period << " loads");
        Machine m;
        set_tick_count(m.low, m.high, kWrap - 40);
        std::uint64_t last = read_tick_count(m.low, m.high);
        int reads = 0;
        while (m.count() < kWrap + 40) {
            m.interrupt_before_load = m.loads + period - 1 - (reads % period);
            const std::uint64_t now = read_tick_count(m.low, m.high);
            ASSERT_GE(now, last) << "read " << reads;
            ASSERT_LE(now, m.count());
            ASSERT_GE(now + 1, m.count());
            last = now;
            ++reads;
        }
        EXPECT_GE(last, kWrap + 39);
    }
}

TEST(TickCount, ControlOneLookAtEachWordTears) {
    // The handler between the low word's load (0xFFFFFFFF) and the high
    // word's (now carried): 2^33 - 1, a count 2^32 ticks (49.7 days) ahead.
    Machine m;
    set_tick_count(m.low, m.high, kWrap - 1);
    m.interrupt_before_load = 1;
    EXPECT_EQ(read_once(m.low, m.high), 2 * kWrap - 1);
    Machine n;
    set_tick_count(n.low, n.high, kWrap - 1);
    n.interrupt_before_load = 1;
    EXPECT_EQ(read_tick_count(n.low, n.high), kWrap);
}

}  // namespace
}  // namespace halftruck::platform
