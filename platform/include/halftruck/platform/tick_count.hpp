// A 64-bit tick count kept by one interrupt handler and read by the code it
// interrupts, on a 32-bit machine that loads and stores one word at a time.
//
// The count is two 32-bit words. The handler is the only writer: it adds one
// to the low word and, when that carries, one to the high word; it runs to
// completion, so a reader sees either none or all of one handler's stores. A
// reader can be interrupted between its own loads, so it reads the high word,
// the low word, then the high word again, and reads again when the two high
// words differ (a carry came in between): the value it returns is one the
// count really held. A retry needs a carry, one in 2^32 ticks, so the loop
// runs twice at most in practice (a handler every instruction could keep it
// going: a tick of 1 ms is a million instructions).
//
// At 1 kHz the count wraps after 2^64 ticks: 584 million years. A 32-bit count
// wraps after 49.7 days, and a microsecond clock made from it runs backwards.
//
// Word is the storage of one word: `volatile std::uint32_t` on the ECU (the
// compiler keeps the order and number of the loads and stores); the host's
// tests give a word that runs a simulated handler between any two loads.
// Freestanding: no host header, no heap.
#pragma once

#include <cstdint>

namespace halftruck::platform {

// The handler's step: one tick more.
template <typename Word>
inline void advance_tick_count(Word& low, Word& high) {
    const std::uint32_t next = static_cast<std::uint32_t>(low) + 1u;
    low = next;
    // cppcheck-suppress knownConditionTrueFalse ; it wraps, once in 2^32 ticks
    if (next == 0u) high = static_cast<std::uint32_t>(high) + 1u;
}

// The count as the handler left it, whole, from code the handler may interrupt.
template <typename Word>
inline std::uint64_t read_tick_count(const Word& low, const Word& high) {
    for (;;) {
        const std::uint32_t high_before = high;
        const std::uint32_t low_now = low;
        const std::uint32_t high_after = high;
        // cppcheck-suppress knownConditionTrueFalse ; the handler may run between the reads
        if (high_before == high_after) return (static_cast<std::uint64_t>(high_after) << 32) | low_now;
    }
}

// Sets the count. Only with the handler unable to run (its interrupt off):
// at start-up, and in tests that start the count near a wrap.
template <typename Word>
inline void set_tick_count(Word& low, Word& high, std::uint64_t ticks) {
    low = static_cast<std::uint32_t>(ticks);
    high = static_cast<std::uint32_t>(ticks >> 32);
}

}  // namespace halftruck::platform
