#include "comfort_limit.hpp"

#include <chrono>
#include <memory>

#include "halftruck/comfort_limit_search.hpp"
#include "input_error.hpp"
#include "input_text.hpp"

namespace halftruck::host {

LimitResult find_comfort_limit(const HostRoad& road, const RideRunConfig& base, const SweepConfig& sweep) {
    SpeedLimitSweep check;
    if (check.start(sweep) != LimitStatus::running)
        throw InputError("speed range " + text::format_number(sweep.v_lo_kmh) + " to " +
                         text::format_number(sweep.v_hi_kmh) + " km/h in steps of " +
                         text::format_number(sweep.sweep_step_kmh) + " to " +
                         text::format_number(sweep.resolution_kmh) +
                         " km/h: need 0 < from < to, step > 0, resolution > 0");
    RideRunConfig probe = base;
    probe.speed_kmh = sweep.v_lo_kmh;
    probe.duration_s = -1.0;
    plan_ride(road, probe);  // every input error, with its message, before the search

    const auto started = std::chrono::steady_clock::now();
    auto search = std::make_unique<ComfortLimitSearch<double, kHostRmsCapacity>>();
    LimitSearchConfig config;
    config.sweep = sweep;
    config.run.dt_s = base.dt_s;
    config.run.tau_s = base.tau_s;
    search->start(base.params, base.features, road.source(), config);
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
    r.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return r;
}

}  // namespace halftruck::host
