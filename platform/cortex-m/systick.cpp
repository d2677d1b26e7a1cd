// SysTick as the 1 kHz tick (systick.hpp).
#include "systick.hpp"

#include "halftruck/platform/tick_count.hpp"

namespace {

struct SysTickRegisters {
    volatile std::uint32_t csr;  // control and status
    volatile std::uint32_t rvr;  // reload value
    volatile std::uint32_t cvr;  // current value (counts down)
    volatile std::uint32_t calib;
};

SysTickRegisters& syst() {
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): memory-mapped registers
    return *reinterpret_cast<SysTickRegisters*>(0xE000E010u);
}

constexpr std::uint32_t kEnable = 1u << 0, kTickInterrupt = 1u << 1, kProcessorClock = 1u << 2;

// SCB ICSR: PENDSTSET says a SysTick exception is pending (the counter has
// wrapped, the handler has not counted it yet).
volatile std::uint32_t& icsr() {
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): a memory-mapped register
    return *reinterpret_cast<volatile std::uint32_t*>(0xE000ED04u);
}
constexpr std::uint32_t kSysTickPending = 1u << 26;

// The tick count, two words kept by systick_handler (tick_count.hpp), and the
// clock's set-up: an interrupt handler has no object to reach but these.
// NOLINTBEGIN(cppcoreguidelines-avoid-non-const-global-variables)
volatile std::uint32_t g_ticks_low = 0;
volatile std::uint32_t g_ticks_high = 0;
std::uint32_t g_counts_per_tick = 1;
std::uint32_t g_counts_per_us = 1;
std::uint32_t g_us_per_tick = 1;
// NOLINTEND(cppcoreguidelines-avoid-non-const-global-variables)

}  // namespace

extern "C" void systick_handler() {
    halftruck::platform::advance_tick_count(g_ticks_low, g_ticks_high);
}

namespace halftruck::platform {

bool systick_start(std::uint32_t core_clock_hz, std::uint32_t tick_hz, std::uint64_t first_tick) {
    // now_us() wants whole counts per microsecond and whole microseconds per tick.
    if (core_clock_hz == 0 || core_clock_hz % 1000000u != 0) return false;
    if (tick_hz == 0 || 1000000u % tick_hz != 0) return false;
    const std::uint32_t counts = core_clock_hz / tick_hz;
    if (counts < 2 || counts - 1 > 0x00FFFFFFu) return false;
    syst().csr = 0;
    g_counts_per_tick = counts;
    g_counts_per_us = core_clock_hz / 1000000u;
    g_us_per_tick = 1000000u / tick_hz;
    set_tick_count(g_ticks_low, g_ticks_high, first_tick);  // the tick is stopped: no handler runs
    syst().rvr = counts - 1;
    syst().cvr = 0;  // any write clears the counter; it reloads on the next clock
    syst().csr = kEnable | kTickInterrupt | kProcessorClock;
    return true;
}

void systick_stop() {
    syst().csr = 0;
}

std::uint64_t ticks() {
    return read_tick_count(g_ticks_low, g_ticks_high);
}

std::uint64_t now_us() {
    // SysTick counts down; the tick is its step from 1 to 0, and the next clock
    // reloads it. So since the last tick, a counter of 0 means no count has
    // passed and a counter c > 0 means counts_per_tick - c.
    //
    // The count and the counter are read together: retry if the handler ran in
    // between. If the counter has stepped to 0 but the handler has not run yet
    // (the exception is pending) and the counter was read after that step (it
    // reads 0 or lies in the upper half of its range), that tick counts too.
    // The count is 64 bits, read whole (tick_count.hpp), so the microseconds
    // never fall back when its low word wraps.
    std::uint64_t before = 0, after = 0;
    std::uint32_t counter = 0;
    bool pending = false;
    do {
        before = ticks();
        counter = syst().cvr;
        pending = (icsr() & kSysTickPending) != 0;
        after = ticks();
    } while (before != after);
    const bool wrapped = counter == 0 || counter > g_counts_per_tick / 2;
    const std::uint64_t whole = before + (pending && wrapped ? 1u : 0u);
    const std::uint32_t elapsed = counter == 0 ? 0u : g_counts_per_tick - counter;
    return whole * g_us_per_tick + elapsed / g_counts_per_us;
}

void wait_for_tick(std::uint64_t tick) {
    for (;;) {
        // With interrupts masked a tick cannot slip in between the test and the
        // wfi; a pending SysTick still wakes the wfi, and runs once unmasked.
        __asm__ volatile("cpsid i" ::: "memory");
        if (ticks() >= tick) {
            __asm__ volatile("cpsie i" ::: "memory");
            return;
        }
        __asm__ volatile("wfi\n cpsie i\n isb" ::: "memory");
    }
}

}  // namespace halftruck::platform
