// The 1 kHz tick of the Cortex-M targets: SysTick, clocked by the processor
// clock, interrupts once per tick and its handler counts ticks.
//
// QEMU's MPS2 boards (AN385, AN386) run the processor from their 25 MHz SYSCLK,
// as the real FPGA images do; SysTick's processor-clock source is that clock.
// (QEMU's SysTick reference clock on these boards is 1 MHz; we do not use it.)
// Under -icount shift=0 every instruction advances virtual time by 1 ns, so
// one tick of 1 ms is 1 000 000 instructions, not the 25 000 cycles of the
// real board: figures from the emulator are instructions, not cycles.
#pragma once

#include <cstdint>

namespace halftruck::platform {

inline constexpr std::uint32_t kMps2CoreClockHz = 25000000u;
inline constexpr std::uint32_t kTickHz = 1000u;

// Starts the tick: reload = core clock / tick rate - 1 (at most 2^24 - 1),
// counter cleared, interrupt on, the count at `first_tick` (0 on an ECU; the
// tests start it just before the 32-bit count's wrap, at 2^32 - a few ticks,
// to cross it in virtual time instead of after 49.7 days). Returns false, and
// starts nothing, when the rate does not divide the clock or the reload does
// not fit in 24 bits.
bool systick_start(std::uint32_t core_clock_hz = kMps2CoreClockHz, std::uint32_t tick_hz = kTickHz,
                   std::uint64_t first_tick = 0);
void systick_stop();

// Ticks since systick_start: a 64-bit count (tick_count.hpp), monotonic for
// 584 million years at 1 kHz.
std::uint64_t ticks();

// Microseconds since systick_start (plus first_tick's), to the counter's
// resolution (40 ns at 25 MHz): whole ticks plus the elapsed part of the
// current one; never less than an earlier reading. Call it with interrupts
// enabled (the tick count must be able to advance).
std::uint64_t now_us();

// Sleeps (wfi) until ticks() has reached `tick`; returns at once if it has.
void wait_for_tick(std::uint64_t tick);

}  // namespace halftruck::platform

extern "C" void systick_handler();

namespace halftruck::platform {

// The SysTick tick as the clock of a FixedRateLoop (fixed_rate_loop.hpp).
struct SysTickClock {
    static std::uint64_t ticks() { return platform::ticks(); }
    static std::uint64_t now_us() { return platform::now_us(); }
    static void wait_for_tick(std::uint64_t tick) { platform::wait_for_tick(tick); }
};

}  // namespace halftruck::platform
