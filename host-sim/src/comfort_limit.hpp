// The comfort speed limit of a host road, by the core's ComfortLimitSearch run
// to completion in the scalar asked for.
#pragma once

#include <cstdint>

#include "halftruck/speed_limit_sweep.hpp"
#include "host_road.hpp"
#include "ride_run.hpp"

namespace halftruck::host {

struct LimitResult {
    LimitStatus status = LimitStatus::invalid;
    double limit_kmh = 0.0;
    double rcl_at_limit_db = 0.0;  // the level at the limit in the metric's unit (dB, or the MTVV in m/s^2)
    double first_over_kmh = 0.0;
    std::uint64_t runs = 0;
    std::uint64_t steps = 0;
    std::uint64_t saturations = 0;  // fixed point only
    double elapsed_s = 0.0;
};

// base's speed and duration are ignored: each run lasts the spec's default.
// InputError when the set-up cannot run (parameters, road, dt, tau, range).
LimitResult find_comfort_limit(const HostRoad& road, const RideRunConfig& base, const SweepConfig& sweep);

}  // namespace halftruck::host
