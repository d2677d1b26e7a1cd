// The comfort monitor soaked on the emulated ECU, in the part's own scalar
// (float on the M4F, fixed point on the M3): the host soak's drive
// (tests/soak/monitor_soak.cpp) for as many ticks as the command line asks
// (`-append ticks=N`; 200 000 without one, as ctest runs it; ./scripts/soak
// runs 20 million, 5.6 hours of driving). A level route of 1 000 km at 1 m in
// RAM, driven at 90 km/h, the speed frame every 10 ms, an accelerometer
// reading a stationary 2 Hz sine of 0.3 m/s^2. The monitor is stepped back to
// back with each tick's time (the 1 kHz clock and its wrap are
// target_systick's and the firmware's tests), so the emulator runs as fast as
// it can. At the end, each against its bound:
//  * memory: no heap (the image's check), and the stack's high-water mark after
//    a tenth of the run and at the end: nothing grows with the ticks;
//  * the measured running RMS against its analytical value A/sqrt(2);
//  * the front axle's position against the exact distance, per km;
//  * no saturation (fixed point), no fault, no warning, no tick over its budget.
#include <cmath>
#include <cstdint>

#include "ecu_calibration.hpp"
#include "halftruck/monitor/comfort_monitor.hpp"
#include "semihosting.hpp"
#include "stack_paint.hpp"
#include "target_config.hpp"
#include "target_text.hpp"

namespace {

using namespace halftruck;
using platform::semihost_write;
using selftest::Line;

// Saturations counted, as the host's soak counts them: the soak's own scalar
// differs from the firmware's only in that count.
struct SoakSaturations {
    static inline std::uint32_t count = 0;
    static void add() { ++count; }
};
#if defined(HALFTRUCK_TARGET_SCALAR_FIXED)
using SoakScalar = FixedScalar<CountSaturations<SoakSaturations>>;
// A sample's rounding to the Q19 acceleration (1.9e-6 m/s^2) over the 0.21
// m/s^2 RMS, twice in its square: 2e-5; no room for a drift of the sums.
constexpr double kRmsBar = 1e-4;
#else
using SoakScalar = float;
// float's 2^-24 in each of the window's sums at worst: 6e-5; no room for a drift.
constexpr double kRmsBar = 1e-4;
#endif

constexpr std::size_t kRouteSamples = 1000001;  // 1 000 km at 1 m
constexpr double kSpeedKmh = 90.0;              // 25 mm a tick: 40 million ticks cover the route
constexpr std::uint64_t kMaxTicks = 39000000;   // the route's end, less the look-ahead
constexpr double kAmplitude = 0.3;              // m/s^2: 106.5 dB, below the 113 dB warning
constexpr int kSinePeriodTicks = 500;           // 2 Hz

std::int16_t g_counts[kRouteSamples];  // level: all zero
double g_sine[kSinePeriodTicks];
ComfortMonitor<SoakScalar> g_monitor;

// The tick count from the emulator's command line (`ticks=N`), else the default.
std::uint64_t ticks_asked(std::uint64_t fallback) {
    char text[64] = {};
    struct {
        char* buffer;
        int length;
    } block = {text, static_cast<int>(sizeof text)};
    if (platform::semihost_call(0x15, &block) != 0) return fallback;  // SYS_GET_CMDLINE
    const char* p = text;
    while (*p != '\0' &&
           !(p[0] == 't' && p[1] == 'i' && p[2] == 'c' && p[3] == 'k' && p[4] == 's' && p[5] == '='))
        ++p;
    if (*p == '\0') return fallback;
    std::uint64_t n = 0;
    for (p += 6; *p >= '0' && *p <= '9'; ++p) n = n * 10 + static_cast<std::uint64_t>(*p - '0');
    return n;
}

int failures = 0;
const char* check(bool ok) {
    failures += ok ? 0 : 1;
    return ok ? "ok   " : "FAIL ";
}

}  // namespace

int main() {
    const std::uint64_t ticks = ticks_asked(200000);
    if (ticks < 10 || ticks > kMaxTicks) {
        semihost_write(Line()
                           .text("FAIL ticks=")
                           .integer(static_cast<std::int64_t>(ticks))
                           .text(": expected 10 to ")
                           .integer(static_cast<std::int64_t>(kMaxTicks))
                           .text(" (the route is 1 000 km)\nFAILED\n")
                           .c_str());
        return 1;
    }
    CompactRoute route;
    route.counts = g_counts;
    route.count = kRouteSamples;
    route.spacing_m = 1.0;
    for (int i = 0; i < kSinePeriodTicks; ++i)
        g_sine[i] = kAmplitude * std::sin(2.0 * 3.14159265358979323846 * i / kSinePeriodTicks);
    MonitorCalibration cal = selftest::kEcuCalibration;
    cal.has_accelerometer = true;
    const MonitorSetup setup =
        g_monitor.initialize(damped_example_truck(), ModelFeatures::nonlinear(), route, cal);
    if (!setup.ok()) {
        semihost_write(Line()
                           .text("FAIL the monitor refused its set-up: ")
                           .text(describe(setup.status))
                           .text("\nFAILED\n")
                           .c_str());
        return 1;
    }
    std::uint64_t fault_ticks = 0, warning_ticks = 0, over_budget = 0;
    std::size_t stack_early = 0;
    for (std::uint64_t t = 0; t < ticks; ++t) {
        MonitorInputs in;
        in.time_us = t * 1000;
        in.speed_kmh = kSpeedKmh;
        in.speed_valid = true;
        in.speed_frame = static_cast<std::uint32_t>(t / 10);
        in.acc_mps2 = g_sine[t % kSinePeriodTicks];  // the phase from the count: exact however long
        in.acc_valid = true;
        const MonitorOutputs& out = g_monitor.step(in);
        fault_ticks += out.fault ? 1 : 0;
        warning_ticks += out.warning ? 1 : 0;
        over_budget += out.steps_this_tick > cal.budget_steps_per_tick ? 1 : 0;
        if (t == ticks / 10) stack_early = platform::stack_used_bytes();
    }
    const std::size_t stack_end = platform::stack_used_bytes();
    const MonitorOutputs& out = g_monitor.outputs();
    const double seconds = static_cast<double>(ticks - 1) * 1e-3;  // the first tick has no time before it
    const double exact_m = kSpeedKmh / 3.6 * seconds;
    const double distance_m = out.front_x_m - route.begin_m;
    const double error_mm_per_km = std::fabs(distance_m - exact_m) * 1000.0 / (exact_m / 1000.0);
    const double rms = 1e-6 * std::pow(10.0, out.measured_rcl_db / 20.0);
    const double want_rms = kAmplitude / std::sqrt(2.0);
    const double rms_error = std::fabs(rms - want_rms) / want_rms;

    semihost_write(Line()
                       .text("soak on the ")
                       .text(selftest::kTargetCpuName)
                       .text(", ")
                       .text(selftest::kTargetScalarName)
                       .text(": ")
                       .integer(static_cast<std::int64_t>(ticks))
                       .text(" ticks (")
                       .decimal(seconds / 3600.0, 2)
                       .text(" h) at 90 km/h, ")
                       .decimal(distance_m / 1000.0, 3)
                       .text(" km\n")
                       .c_str());
    semihost_write(Line()
                       .text(check(stack_end == stack_early))
                       .text("memory: no heap; stack used ")
                       .integer(static_cast<std::int64_t>(stack_early))
                       .text(" B after a tenth of the run, ")
                       .integer(static_cast<std::int64_t>(stack_end))
                       .text(" B at the end (bar: the same)\n")
                       .c_str());
    semihost_write(Line()
                       .text(check(out.measured_rcl_valid && rms_error <= kRmsBar))
                       .text("measured RMS at the end ")
                       .decimal(rms, 9)
                       .text(" m/s^2, analytical ")
                       .decimal(want_rms, 9)
                       .text(": ")
                       .decimal(rms_error * 1e6, 2)
                       .text(" ppm (bar ")
                       .decimal(kRmsBar * 1e6, 0)
                       .text(" ppm)\n")
                       .c_str());
    // 1 cm a km: the bar.
    semihost_write(Line()
                       .text(check(error_mm_per_km <= 10.0))
                       .text("position ")
                       .decimal(distance_m, 4)
                       .text(" m against the exact ")
                       .decimal(exact_m, 4)
                       .text(" m: ")
                       .decimal(error_mm_per_km, 4)
                       .text(" mm a km (bar 10 mm a km)\n")
                       .c_str());
    semihost_write(Line()
                       .text(check(SoakSaturations::count == 0 && fault_ticks == 0 && warning_ticks == 0 &&
                                   over_budget == 0))
                       .text("saturations ")
                       .integer(SoakSaturations::count)
                       .text(", ticks with a fault ")
                       .integer(static_cast<std::int64_t>(fault_ticks))
                       .text(", with a warning ")
                       .integer(static_cast<std::int64_t>(warning_ticks))
                       .text(", over the budget ")
                       .integer(static_cast<std::int64_t>(over_budget))
                       .text(" (bar: 0)\n")
                       .c_str());
    semihost_write(failures == 0 ? "PASS\n" : "FAILED\n");
    return failures == 0 ? 0 : 1;
}
