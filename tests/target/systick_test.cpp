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
    const std::uint64_t t0 = ticks();
    const std::uint64_t us0 = now_us();
    halftruck::selftest::busy_instructions(ns / 2);
    const std::uint64_t us1 = now_us();
    const std::uint64_t t1 = ticks();
    const std::uint32_t want_ticks = ns / 1000000u;
    const double got_us = static_cast<double>(us1 - us0), want_us = ns / 1000.0;
    const double off_us = got_us > want_us ? got_us - want_us : want_us - got_us;
    return check(t1 - t0 == want_ticks, Line()
                                            .text("a stretch of ")
                                            .integer(ns)
                                            .text(" instructions from a tick: ")
                                            .integer(static_cast<std::int64_t>(t1 - t0))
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

// Across the 32-bit count's wrap, in virtual time: the tick restarted 20 ticks
// before 2^32 (49.7 days at 1 kHz). A 32-bit count would fall back to 0 there,
// and the microseconds made from it from 4 294 967 296 000 to 0.
int check_wrap() {
    using namespace halftruck::platform;
    constexpr std::uint64_t kWrap = std::uint64_t{1} << 32;
    systick_stop();
    int failures = check(systick_start(kMps2CoreClockHz, kTickHz, kWrap - 20),
                         Line().text("restarts 20 ticks before the 32-bit count wraps"));
    const std::uint64_t first_us = now_us();
    std::uint64_t last_us = first_us, worst_step_us = 0, readings = 0;
    bool fell_back = false;
    while (ticks() < kWrap + 20) {
        const std::uint64_t us = now_us();
        fell_back = fell_back || us < last_us;
        if (us >= last_us && us - last_us > worst_step_us) worst_step_us = us - last_us;
        last_us = us;
        ++readings;
    }
    failures += check(
        first_us / 1000 == kWrap - 20,
        Line().text("the first reading is in tick ").integer(static_cast<std::int64_t>(first_us / 1000)));
    failures += check(!fell_back && last_us / 1000 >= kWrap + 19,
                      Line()
                          .text("now_us() read back to back ")
                          .integer(static_cast<std::int64_t>(readings))
                          .text(" times from tick 2^32 - 20 to 2^32 + 20: never fell back, ended at ")
                          .integer(static_cast<std::int64_t>(last_us))
                          .text(" us"));
    // A reading takes about a hundred instructions (0.1 us of virtual time): a
    // step of 10 us between two would be a tick counted twice or half a tick lost.
    failures += check(worst_step_us <= 10, Line()
                                               .text("  the largest step between two readings ")
                                               .integer(static_cast<std::int64_t>(worst_step_us))
                                               .text(" us (at most 10)"));
    wait_for_tick(kWrap + 25);
    failures += check(ticks() == kWrap + 25, Line().text("wait_for_tick(2^32 + 25) returns at that tick"));
    systick_stop();
    failures += check(systick_start(kMps2CoreClockHz, kTickHz, kWrap - 5),
                      Line().text("restarts 5 ticks before the wrap"));
    failures += check_stretch(10010000u, 4.0);  // 10 ms and 10 us across the wrap
    return failures;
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
    const std::uint64_t before = ticks();
    wait_for_tick(before + 3);
    failures += check(ticks() == before + 3, Line().text("wait_for_tick returns at the tick it waits for"));
    failures += check_stretch(999000u, 2.0);      // just under one tick: no tick
    failures += check_stretch(1001000u, 2.0);     // just over: one tick
    failures += check_stretch(19990000u, 4.0);    // 20 ms less 10 us
    failures += check_stretch(50010000u, 4.0);    // 50 ms and 10 us
    failures += check_stretch(100000000u, 10.0);  // 0.1 s
    failures += check_wrap();
    systick_stop();
    failures += halftruck::selftest::report_stack(256) ? 0 : 1;
    semihost_write(failures == 0 ? "PASS\n" : "FAILED\n");
    return failures;
}
