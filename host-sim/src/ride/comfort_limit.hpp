// The comfort speed limit of a host road, by the core's ComfortLimitSearch run
// to completion in the scalar asked for.
#pragma once

#include <cstdint>

#include "halftruck/limit/speed_limit_sweep.hpp"
#include "ride/ride_run.hpp"
#include "road/host_road.hpp"

namespace halftruck::host {

struct LimitResult {
    LimitStatus status = LimitStatus::invalid;
    double limit_kmh = 0.0;
    double rcl_at_limit_db = 0.0;  // the level at the limit in the metric's unit (dB, or the MTVV in m/s^2)
    double first_over_kmh = 0.0;
    std::uint64_t runs = 0;
    std::uint64_t steps = 0;
    std::uint64_t saturations = 0;    // fixed point only
    std::uint64_t lane_steps = 0;     // the steps run in lanes, those run ahead included (0: no lanes)
    std::uint64_t core_steps = 0;     // beside the lanes, the steps of runs the core ran alone
    std::uint64_t settled_steps = 0;  // of `steps`, those not run: their runs had settled (lanes only)
    unsigned threads = 1;
    double elapsed_s = 0.0;
};

// How the search runs: its runs in SIMD lanes on threads (batched_limit.hpp),
// or one at a time on one core, the core's own search (the reference). Both
// give the same answer, runs and steps.
struct LimitSearchRun {
    bool lanes = true;     // double and float, by either metric; fixed point is always the core's
    unsigned threads = 0;  // 0: every core of the machine
};

// base's speed and duration are ignored: each run lasts the spec's default.
// InputError when the set-up cannot run (parameters, road, dt, tau, range).
LimitResult find_comfort_limit(const HostRoad& road, const RideRunConfig& base, const SweepConfig& sweep,
                               const LimitSearchRun& how = {});

}  // namespace halftruck::host
