// The 1 kHz SysTick tick in virtual time. Run under QEMU with -icount shift=0:
// every instruction is 1 ns of virtual time, so a stretch of a known number of
// instructions (busy_loop.hpp) is a known time, and the tick must count it.
#include "systick.hpp"

#include <cstdint>

#include "busy_loop.hpp"
#include "semihosting.hpp"
#include "stack_report.hpp"
#include "target_config.hpp"
#include "target_text.hpp"

namespace {

using halftruck::platform::semihost_write;
using halftruck::selftest::Line;

int check(bool ok, const Line& what) {
    semihost_write(Line().text(ok ? "ok   " : "FAIL ").text(what.c_str()).text("\n").c_str());
    return ok ? 0 : 1;
}

// From just after a tick, a stretch of `ns` nanoseconds must see exactly
// floor(ns / 1 ms) more ticks, and now_us() must advance by ns / 1000 within
// `bar_us` (the few instructions around the stretch and the tick handler's,
// about 20 per tick).
int check_stretch(std::uint32_t ns, double bar_us) {
    using namespace halftruck::platform;
    wait_for_tick(ticks() + 1);
    const std::uint32_t t0 = ticks();
    const std::uint64_t us0 = now_us();
    halftruck::selftest::busy_instructions(ns / 2);
    const std::uint64_t us1 = now_us();
    const std::uint32_t t1 = ticks();
    const std::uint32_t want_ticks = ns / 1000000u;
    const double got_us = static_cast<double>(us1 - us0), want_us = ns / 1000.0;
    const double off_us = got_us > want_us ? got_us - want_us : want_us - got_us;
    return check(t1 - t0 == want_ticks, Line()
                                            .text("a stretch of ")
                                            .integer(ns)
                                            .text(" instructions from a tick: ")
                                            .integer(t1 - t0)
                                            .text(" ticks (want ")
                                            .integer(want_ticks)
                                            .text(")")) +
           check(off_us <= bar_us, Line()
                                       .text("  now_us() advanced ")
                                       .integer(static_cast<std::int64_t>(us1 - us0))
                                       .text(" us (want ")
                                       .decimal(want_us, 1)
                                       .text(" within ")
                                       .decimal(bar_us, 0)
                                       .text(")"));
}

}  // namespace

int main() {
    using namespace halftruck::platform;
    using halftruck::selftest::kTargetCpuName;
    semihost_write(Line().text("SysTick tick on ").text(kTargetCpuName).text(", in virtual time\n").c_str());
    const std::uint32_t calib = *reinterpret_cast<volatile std::uint32_t*>(0xE000E01Cu);
    semihost_write(Line().text("(SYST_CALIB reads ").integer(calib).text(")\n").c_str());
    int failures = 0;
    failures +=
        check(!systick_start(kMps2CoreClockHz, 7), Line().text("refuses a rate that does not divide 1 MHz"));
    failures +=
        check(!systick_start(kMps2CoreClockHz, 1), Line().text("refuses a reload beyond 24 bits (1 Hz)"));
    failures += check(systick_start(), Line().text("starts at 1 kHz from the 25 MHz processor clock"));
    const std::uint32_t before = ticks();
    wait_for_tick(before + 3);
    failures += check(ticks() == before + 3, Line().text("wait_for_tick returns at the tick it waits for"));
    failures += check_stretch(999000u, 2.0);      // just under one tick: no tick
    failures += check_stretch(1001000u, 2.0);     // just over: one tick
    failures += check_stretch(19990000u, 4.0);    // 20 ms less 10 us
    failures += check_stretch(50010000u, 4.0);    // 50 ms and 10 us
    failures += check_stretch(100000000u, 10.0);  // 0.1 s
    systick_stop();
    failures += halftruck::selftest::report_stack(256) ? 0 : 1;
    semihost_write(failures == 0 ? "PASS\n" : "FAILED\n");
    return failures;
}
