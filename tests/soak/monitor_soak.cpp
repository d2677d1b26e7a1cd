// The comfort monitor soaked: hours of 1 kHz ticks in one scalar (double, the
// M4F's float, the M3's fixed point), as ./scripts/soak and, for 20 minutes,
// ./scripts/test run it. A level route of 2 000 km at 1 m (4 MB of counts),
// driven at the constant speed that covers it in 24 h (83.25 km/h), the speed frame every 10 ms, an
// accelerometer reading a stationary 2 Hz sine of 0.3 m/s^2. At the end, and against bounds stated with them:
//  * memory: the maximum resident size after the first tenth of the run and at
//    the end (getrusage; ./scripts/soak prints /usr/bin/time's as well): nothing
//    grows with the ticks;
//  * the measured running RMS against its analytical value A/sqrt(2) (1 s
//    windows hold 2 whole periods, so every window's RMS is exactly that);
//  * the position along the route against the exact distance, per km;
//  * no saturation (fixed point), no fault, no warning, no overrun of the budget.
// Exit status 0 when every figure is within its bound.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "halftruck/monitor/comfort_monitor.hpp"
#include "ride/host_fixed.hpp"

namespace {

using namespace halftruck;

constexpr double kRouteM = 2000000.0;  // 2 000 km
constexpr double kSpacingM = 1.0;
constexpr double kAmplitude = 0.3;  // m/s^2: 106.5 dB, below the 113 dB warning
constexpr double kFrequencyHz = 2.0;
constexpr double kPi = 3.14159265358979323846;

long max_rss_kib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;  // KiB on Linux
}

struct Bars {
    double rms_relative;  // |RMS - A/sqrt(2)| / (A/sqrt(2))
    const char* rms_why;
};

// The measured RMS's bar by scalar: what the window's rounding allows, with no
// room for an error that grows with the ticks (a drift of the running sums).
Bars bars_for(const std::string& scalar) {
    if (scalar == "double")
        return {1e-12, "double's rounding of a window's sums (2^-53 each), no growth with the ticks"};
    if (scalar == "float")
        return {1e-4,
                "float's 2^-24 in each of the window's 1 000 sums at worst, 6e-5, no growth with the ticks"};
    return {1e-4,
            "a sample's rounding to the acceleration format (Q19: 1.9e-6 m/s^2) over the 0.21 m/s^2 RMS, "
            "9e-6, twice in its square; no growth with the ticks"};
}

template <typename T>
int soak(const std::string& scalar, double hours) {
    const auto started = std::chrono::steady_clock::now();
    std::vector<std::int16_t> counts(static_cast<std::size_t>(kRouteM / kSpacingM) + 1, 0);
    CompactRoute route;
    route.counts = counts.data();
    route.count = counts.size();
    route.spacing_m = kSpacingM;
    MonitorCalibration cal;  // the defaults, with the accelerometer the truck has here
    cal.has_accelerometer = true;
    auto monitor = std::make_unique<ComfortMonitor<T>>();
    const MonitorSetup setup =
        monitor->initialize(damped_example_truck(), ModelFeatures::nonlinear(), route, cal);
    if (!setup.ok()) {
        std::printf("FAIL the monitor refused its set-up: %s\n", describe(setup.status));
        return 1;
    }
    const auto ticks = static_cast<std::uint64_t>(hours * 3600.0 * 1000.0 + 0.5);
    const double speed_kmh = 3.6 * (kRouteM * 0.999) / (24.0 * 3600.0);  // 24 h end within the route
    host::HostSaturations::reset();
    long rss_early = 0;
    std::uint64_t fault_ticks = 0, warning_ticks = 0, over_budget = 0;
    for (std::uint64_t t = 0; t < ticks; ++t) {
        MonitorInputs in;
        in.time_us = t * 1000;
        in.speed_kmh = speed_kmh;
        in.speed_valid = true;
        in.speed_frame = static_cast<std::uint32_t>(t / 10);
        // The sine's phase from the tick's count modulo its period: exact however long the run.
        in.acc_mps2 = kAmplitude * std::sin(2.0 * kPi * static_cast<double>(t % 500) / 500.0);
        in.acc_valid = true;
        const MonitorOutputs& out = monitor->step(in);
        fault_ticks += out.fault ? 1 : 0;
        warning_ticks += out.warning ? 1 : 0;
        over_budget += out.steps_this_tick > cal.budget_steps_per_tick ? 1 : 0;
        if (t == ticks / 10) rss_early = max_rss_kib();
    }
    const long rss_end = max_rss_kib();
    const MonitorOutputs& out = monitor->outputs();
    const double seconds = static_cast<double>(ticks - 1) * 1e-3;  // the first tick has no time before it
    const double exact_m = speed_kmh / 3.6 * seconds;
    const double distance_m = out.front_x_m - route.begin_m;
    const double error_mm_per_km = std::fabs(distance_m - exact_m) * 1000.0 / (exact_m / 1000.0);
    const double rms = 1e-6 * std::pow(10.0, out.measured_rcl_db / 20.0);
    const double want_rms = kAmplitude / std::sqrt(2.0);
    const double rms_error = std::fabs(rms - want_rms) / want_rms;
    const Bars bars = bars_for(scalar);
    const std::uint64_t saturations = host::HostSaturations::count();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    int failures = 0;
    const auto check = [&](bool ok) {
        failures += ok ? 0 : 1;
        return ok ? "ok  " : "FAIL";
    };
    std::printf("soak %s: %.2f h, %llu ticks at %.3f km/h, %.3f km, %.0f s (%.0f times real time)\n",
                scalar.c_str(), hours, static_cast<unsigned long long>(ticks), speed_kmh, distance_m / 1000.0,
                wall_s, seconds / wall_s);
    // A few pages of the allocator's: the process's resident size does not grow with the ticks.
    std::printf(
        "%s memory: max resident %ld KiB after a tenth of the run, %ld KiB at the end (bar: +256 KiB)\n",
        check(rss_end - rss_early <= 256), rss_early, rss_end);
    std::printf("%s measured RMS at the end %.12f m/s^2, analytical %.12f: %.3g relative (bar %.0e: %s)\n",
                check(out.measured_rcl_valid && rms_error <= bars.rms_relative), rms, want_rms, rms_error,
                bars.rms_relative, bars.rms_why);
    // 1 cm a km: the bar; a double sum of 10^8 steps of a few mm rounds far below it.
    std::printf("%s position %.6f m against the exact %.6f m: %.6f mm a km (bar 10 mm a km)\n",
                check(error_mm_per_km <= 10.0), distance_m, exact_m, error_mm_per_km);
    std::printf(
        "%s saturations %llu, ticks with a fault %llu, with a warning %llu, over the budget %llu (bar: 0)\n",
        check(saturations == 0 && fault_ticks == 0 && warning_ticks == 0 && over_budget == 0),
        static_cast<unsigned long long>(saturations), static_cast<unsigned long long>(fault_ticks),
        static_cast<unsigned long long>(warning_ticks), static_cast<unsigned long long>(over_budget));
    std::printf("figure soak.%s.rms_relative %.3g\nfigure soak.%s.position_mm_per_km %.6f\n", scalar.c_str(),
                rms_error, scalar.c_str(), error_mm_per_km);
    return failures;
}

}  // namespace

int main(int argc, char** argv) {
    double hours = 24.0;
    std::vector<std::string> scalars;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--hours") == 0 && i + 1 < argc) {
            hours = std::atof(argv[++i]);
        } else if (std::strcmp(argv[i], "--scalar") == 0 && i + 1 < argc) {
            scalars.emplace_back(argv[++i]);
        } else {
            std::fprintf(
                stderr, "usage: halftruck_soak [--hours H (default 24)] [--scalar double|float|fixed ...]\n");
            return 2;
        }
    }
    if (!(hours > 0.0 && hours <= 24.0)) {
        std::fprintf(
            stderr,
            "halftruck_soak: --hours %g: expected more than 0, at most 24 (the replay's longest drive)\n",
            hours);
        return 2;
    }
    if (scalars.empty()) scalars = {"double"};
    int failures = 0;
    for (const std::string& s : scalars) {
        if (s == "double")
            failures += soak<double>(s, hours);
        else if (s == "float")
            failures += soak<float>(s, hours);
        else if (s == "fixed")
            failures += soak<host::HostFixed>(s, hours);
        else {
            std::fprintf(stderr, "halftruck_soak: --scalar %s: expected double, float or fixed\n", s.c_str());
            return 2;
        }
    }
    std::printf(failures == 0 ? "PASS\n" : "FAILED\n");
    return failures == 0 ? 0 : 1;
}
