#include "ride/speed_sweep.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {

std::vector<double> sweep_speeds(double from_kmh, double to_kmh, double step_kmh) {
    if (!std::isfinite(from_kmh) || from_kmh < 0.0)
        throw InputError("--from-kmh " + text::format_number(from_kmh) + ": must be finite and not negative");
    if (!std::isfinite(to_kmh) || to_kmh < from_kmh)
        throw InputError("--to-kmh " + text::format_number(to_kmh) +
                         ": must be finite and not below --from-kmh");
    if (!std::isfinite(step_kmh) || !(step_kmh > 0.0))
        throw InputError("--step-kmh " + text::format_number(step_kmh) +
                         ": must be finite and greater than zero");
    const double count = std::floor((to_kmh - from_kmh) / step_kmh + 1e-9) + 1.0;
    if (count > 100000.0)
        throw InputError("--step-kmh " + text::format_number(step_kmh) + " makes " +
                         text::format_number(count) + " speeds (at most 100000)");
    std::vector<double> speeds;
    for (int i = 0; i < static_cast<int>(count); ++i) speeds.push_back(from_kmh + i * step_kmh);
    return speeds;
}

void plan_sweep(const HostRoad& road, const RideRunConfig& base, const std::vector<double>& speeds) {
    for (double v : speeds) {
        RideRunConfig config = base;
        config.speed_kmh = v;
        plan_ride(road, config);
    }
}

std::vector<SweepPoint> run_sweep(const HostRoad& road, const RideRunConfig& base,
                                  const std::vector<double>& speeds, const SweepProgress& progress) {
    plan_sweep(road, base, speeds);  // a bad speed fails before the first run
    std::vector<SweepPoint> points;
    for (double v : speeds) {
        RideRunConfig config = base;
        config.speed_kmh = v;
        SweepPoint point;
        point.speed_kmh = v;
        const RideRunInfo info = run_ride(road, config, [&](const RideSample& s) {
            point.peak_acc_mps2 = std::max(point.peak_acc_mps2, std::fabs(s.eval.comfort_acc_mps2));
            point.peak_rcl_db = s.peak_rcl_db;
            point.overall_rcl_db = s.overall_rcl_db;
            point.iso = s.iso;
        });
        point.steps = info.steps;
        point.saturations = info.saturations;
        points.push_back(point);
        if (progress) progress(points.size(), speeds.size());
    }
    return points;
}

SweepProgress terminal_progress_bar(const std::string& label) {
    if (!::isatty(STDERR_FILENO)) return {};
    return [label](std::size_t done, std::size_t total) {
        constexpr int kWidth = 40;
        const int filled = static_cast<int>(kWidth * done / (total ? total : 1));
        std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu", label.c_str(), filled,
                     "########################################", kWidth - filled, "", done, total);
        if (done == total) std::fputc('\n', stderr);
        std::fflush(stderr);
    };
}

}  // namespace halftruck::host
