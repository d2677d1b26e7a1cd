#include "ride/speed_sweep.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <system_error>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "threads/spread_thread.hpp"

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

namespace {

SweepPoint run_one_speed(const HostRoad& road, const RideRunConfig& base, double speed_kmh) {
    RideRunConfig config = base;
    config.speed_kmh = speed_kmh;
    const RideEndFigures end = ride_end_figures(road, config);
    SweepPoint point;
    point.speed_kmh = speed_kmh;
    point.peak_acc_mps2 = end.peak_acc_mps2;
    point.peak_rcl_db = end.peak_rcl_db;
    point.overall_rcl_db = end.overall_rcl_db;
    point.iso = end.iso;
    point.steps = end.info.steps;
    point.saturations = end.info.saturations;
    return point;
}

}  // namespace

std::vector<SweepPoint> run_sweep(const HostRoad& road, const RideRunConfig& base,
                                  const std::vector<double>& speeds, const SweepProgress& progress,
                                  unsigned threads) {
    plan_sweep(road, base, speeds);  // a bad speed fails before the first run
    const std::size_t n = speeds.size();
    std::vector<SweepPoint> points(n);
    std::vector<std::exception_ptr> errors(n);
    // Speeds are taken in order; after an error none is started, but every
    // lower speed was taken already and finishes, so the first error by speed
    // order is the one a run one speed after another would have met.
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::mutex progress_mutex;
    std::size_t done = 0;
    const auto worker = [&]() {
        // `failed` is checked before a speed is taken, never after: a speed taken always runs.
        while (!failed) {
            const std::size_t i = next++;
            if (i >= n) break;
            try {
                points[i] = run_one_speed(road, base, speeds[i]);
                if (progress) {
                    const std::lock_guard<std::mutex> lock(progress_mutex);
                    progress(++done, n);
                }
            } catch (...) {
                errors[i] = std::current_exception();
                failed = true;
            }
        }
    };
    std::vector<SpreadThread> pool;
    const std::size_t wanted = std::min<std::size_t>(std::max(threads, 1u), n);
    pool.reserve(wanted);  // before any thread starts: emplace_back then throws only for the thread
    for (std::size_t t = 1; t < wanted; ++t) {
        try {
            pool.emplace_back(static_cast<unsigned>(t), worker);
        } catch (const std::system_error&) {
            break;  // no more threads to be had: the ones running share the speeds, the points are the same
        }
    }
    worker();
    for (SpreadThread& t : pool) t.join();
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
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
