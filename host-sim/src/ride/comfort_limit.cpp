#include "ride/comfort_limit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <type_traits>

#include "cli/input_error.hpp"
#include "halftruck/limit/comfort_limit_search.hpp"
#include "halftruck/monitor/calibration_range.hpp"
#include "io/input_text.hpp"
#include "lanes/batched_limit.hpp"
#include "lanes/settled_run.hpp"
#include "ride/host_fixed.hpp"

namespace halftruck::host {

template <typename T, std::size_t IsoCapacity>
LimitResult search_in(const HostRoad& road, const RideRunConfig& base, const SweepConfig& sweep);

LimitSearchConfig search_config(const RideRunConfig& base, const SweepConfig& sweep) {
    LimitSearchConfig config;
    config.sweep = sweep;
    config.run.dt_s = base.dt_s;
    config.run.tau_s = base.tau_s;
    config.metric = MetricConfig{base.metric, base.limit_mps2};
    return config;
}

// The peak level of the core's own run at this speed, as the search runs it
// (stopping at the limit); `otherwise` if it does not start. Its ring as
// small as the window allows (with_rms_capacity).
template <typename T, std::size_t Capacity>
double core_level_at(const HostRoad& road, const RideRunConfig& base, const SweepConfig& sweep,
                     double speed_kmh, double otherwise) {
    const LimitSearchConfig config = search_config(base, sweep);
    ComfortRunConfig run = config.run;
    run.stop_at_limit = true;
    // Ended once settled: its peak is then the whole run's (settled_run.hpp).
    const SettledRun<T> settled(base.params, base.features, road.source<T>(), run.dt_s,
                                config.metric.metric == ComfortMetric::iso2631, true);
    const auto level = [&](auto& exact, ComfortRunStatus started) {
        if (started != ComfortRunStatus::ok) return otherwise;
        settled.finish(exact);
        return exact.peak_level();
    };
    if (config.metric.metric == ComfortMetric::iso2631) {
        // As the core's search judged by ISO 2631-1 runs it (search_in below): the MTVV.
        auto exact = std::make_unique<ComfortRun<T, Capacity, Capacity>>();
        return level(*exact, exact->start(base.params, base.features, road.source<T>(), speed_kmh, run,
                                          config.metric));
    }
    auto exact = std::make_unique<ComfortRun<T, Capacity>>();
    return level(*exact, exact->start(base.params, base.features, road.source<T>(), speed_kmh, run));
}

// The search with its runs in lanes; false where they do not go in lanes.
template <typename T>
bool search_in_lanes(const HostRoad& road, const RideRunConfig& base, const SweepConfig& sweep,
                     unsigned threads, LimitResult& r) {
    const auto started = std::chrono::steady_clock::now();
    BatchedLimit b;
    if (!batched_limit_search<T>(base.params, base.features, road.source<T>(), search_config(base, sweep),
                                 SpeedBand{}, threads, b))
        return false;
    if (b.status == LimitStatus::invalid)
        throw InputError("the comfort-limit search could not run a speed (internal check failed)");
    r.status = b.status;
    r.limit_kmh = b.limit_kmh;
    r.rcl_at_limit_db = b.rcl_at_limit_db;
    // The level at the limit from the core's own run of that speed, so that it
    // is the core's to the last bit (a double lane's pitch may differ from the
    // core's in its last bit: lane_trig.hpp): one run more, a few per cent.
    if (b.status != LimitStatus::invalid && b.status != LimitStatus::running) {
        r.rcl_at_limit_db = with_rms_capacity(base.tau_s, base.dt_s, [&](auto capacity) {
            return core_level_at<T, decltype(capacity)::value>(road, base, sweep, b.limit_kmh,
                                                               r.rcl_at_limit_db);
        });
    }
    r.first_over_kmh = b.first_over_kmh;
    r.runs = b.runs;
    r.steps = b.steps;
    r.lane_steps = b.lane_steps;
    r.settled_steps = b.settled_steps;
    r.core_steps = b.core_steps;
    r.threads = threads;
    r.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return true;
}

// In lanes where they take the runs (double and float, by either metric: the
// lanes weight by Wk as the core's weighted runs do, and give its verdicts);
// otherwise the core's search, the RCL's without the ISO 2631-1 measures (and
// their ring).
template <typename T>
LimitResult search_for_metric(const HostRoad& road, const RideRunConfig& base, const SweepConfig& sweep,
                              const LimitSearchRun& how) {
    if constexpr (std::is_floating_point<T>::value) {
        LimitResult r;
        const unsigned threads =
            how.threads > 0 ? how.threads : std::max(1u, std::thread::hardware_concurrency());
        if (how.lanes && search_in_lanes<T>(road, base, sweep, threads, r)) return r;
    }
    if (base.metric == ComfortMetric::iso2631) return search_in<T, kHostRmsCapacity>(road, base, sweep);
    return search_in<T, 0>(road, base, sweep);
}

LimitResult find_comfort_limit(const HostRoad& road, const RideRunConfig& base, const SweepConfig& sweep,
                               const LimitSearchRun& how) {
    const auto fail = [](const std::string& option, double value, const std::string& why) {
        throw InputError("limit: --" + option + " " + text::format_number(value) + ": " + why);
    };
    if (!std::isfinite(sweep.v_lo_kmh) || !(sweep.v_lo_kmh > 0.0))
        fail("from-kmh", sweep.v_lo_kmh, "must be > 0");
    if (!std::isfinite(sweep.v_hi_kmh) || !(sweep.v_hi_kmh > sweep.v_lo_kmh))
        fail("to-kmh", sweep.v_hi_kmh, "must be above --from-kmh " + text::format_number(sweep.v_lo_kmh));
    if (!std::isfinite(sweep.sweep_step_kmh) || !(sweep.sweep_step_kmh > 0.0))
        fail("step-kmh", sweep.sweep_step_kmh, "must be > 0");
    if ((sweep.v_hi_kmh - sweep.v_lo_kmh) / sweep.sweep_step_kmh >= 100000.0)
        fail("step-kmh", sweep.sweep_step_kmh, "makes 100000 or more sweep speeds (fewer, please)");
    if (!std::isfinite(sweep.resolution_kmh) || !(sweep.resolution_kmh > 0.0))
        fail("resolution-kmh", sweep.resolution_kmh, "must be > 0");
    // The core's bounds on a search that ends (speed_limit_sweep.hpp).
    if (check_sweep(sweep) == SweepField::v_hi_kmh)
        fail("to-kmh", sweep.v_hi_kmh, "must be at most " + text::format_number(kMaxSweepTopKmh));
    if (check_sweep(sweep) == SweepField::resolution_kmh)
        fail(
            "resolution-kmh", sweep.resolution_kmh,
            "must be at least " + text::format_number(kMinResolutionKmh) + " (a finer bisection never ends)");
    if (base.scalar == Scalar::fixed_point && !sweep_fits<HostFixed>(sweep))
        fail("to-kmh", sweep.v_hi_kmh, fixed_point_speed_range());
    SpeedLimitSweep check;
    if (check.start(sweep) != LimitStatus::running) fail("from-kmh", sweep.v_lo_kmh, "speed range refused");
    RideRunConfig probe = base;
    probe.speed_kmh = sweep.v_lo_kmh;
    probe.duration_s = -1.0;
    plan_ride(road, probe);  // every input error, with its message, before the search

    HostSaturations::reset();
    switch (base.scalar) {
        case Scalar::single_precision:
            return search_for_metric<float>(road, base, sweep, how);
        case Scalar::fixed_point:
            road.check_fits_fixed_point();
            return search_for_metric<HostFixed>(road, base, sweep, how);
        case Scalar::double_precision:
            break;
    }
    return search_for_metric<double>(road, base, sweep, how);
}

template <typename T, std::size_t IsoCapacity>
LimitResult search_in(const HostRoad& road, const RideRunConfig& base, const SweepConfig& sweep) {
    const auto started = std::chrono::steady_clock::now();
    auto search = std::make_unique<ComfortLimitSearch<T, kHostRmsCapacity, IsoCapacity>>();
    const LimitSearchConfig config = search_config(base, sweep);
    search->start(base.params, base.features, road.source<T>(), config);  // judged by config.metric
    // Slices of a million steps: the same answer as one call, as the core promises.
    while (search->run(1000000) == LimitStatus::running) {
    }
    if (search->status() == LimitStatus::invalid)
        throw InputError("the comfort-limit search could not run a speed (internal check failed)");
    LimitResult r;
    r.status = search->status();
    r.limit_kmh = search->limit_kmh();
    r.rcl_at_limit_db = search->rcl_at_limit_db();
    r.first_over_kmh = search->first_over_kmh();
    r.runs = search->runs();
    r.steps = search->steps();
    r.saturations = HostSaturations::count();
    r.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return r;
}

}  // namespace halftruck::host
