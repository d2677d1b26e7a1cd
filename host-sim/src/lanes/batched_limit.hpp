// The core's comfort-limit search (comfort_limit_search.hpp) with its runs in
// SIMD lanes (lane_runs.hpp) on several threads. The search is the core's own
// SpeedLimitSweep, fed the verdicts in its order, so the answer is the core's;
// the lanes run ahead of it: the speeds it is likeliest to ask next (the next
// sweep speeds, both halves of a bisection), each run once, any no longer
// reachable dropped. Host only; double and float, judged by the RCL or by
// ISO 2631-1's MTVV (LimitSearchConfig::metric).
#pragma once

#include <cstdint>

#include "halftruck/limit/comfort_limit_search.hpp"
#include "halftruck/road/road_source.hpp"

namespace halftruck::host {

struct BatchedLimit {
    // As ComfortLimitSearch gives them, for the same search.
    LimitStatus status = LimitStatus::invalid;
    double limit_kmh = 0.0;
    double rcl_at_limit_db = 0.0;
    double first_over_kmh = 0.0;
    double checked_from_kmh = 0.0;
    bool reached_top = false;
    double over_front_x_m = 0.0;
    std::uint64_t runs = 0;   // the runs the core's search makes
    std::uint64_t steps = 0;  // and their model steps
    // Of those steps, the ones not run: their runs had settled, and neither
    // verdict nor peak could change (settled_tail.hpp).
    std::uint64_t settled_steps = 0;
    // The work done: every run, the ones run ahead and not asked for included
    // (lane_runs), the steps in lanes and those of the runs the core ran alone
    // (the search's first run, on two threads and more).
    std::uint64_t lane_runs = 0;
    std::uint64_t lane_steps = 0;
    std::uint64_t core_steps = 0;
};

// The lanes per thread: one AVX-512 register of the scalar (8 doubles, 16 floats).
template <typename S>
constexpr int kLaneWidth = sizeof(S) == 8 ? 8 : 16;

// False, with nothing run, when the runs cannot go in lanes (a window or step
// the lanes do not take): run the core's search instead. threads >= 1.
// `settle` false runs every run to its end (for measuring what settling saves).
template <typename S>
bool batched_limit_search(const VehicleParams& params, const ModelFeatures& features,
                          const RoadSource<S>& road, const LimitSearchConfig& config, const SpeedBand& band,
                          unsigned threads, BatchedLimit& out, bool settle = true);

extern template bool batched_limit_search<double>(const VehicleParams&, const ModelFeatures&,
                                                  const RoadSource<double>&, const LimitSearchConfig&,
                                                  const SpeedBand&, unsigned, BatchedLimit&, bool);
extern template bool batched_limit_search<float>(const VehicleParams&, const ModelFeatures&,
                                                 const RoadSource<float>&, const LimitSearchConfig&,
                                                 const SpeedBand&, unsigned, BatchedLimit&, bool);

}  // namespace halftruck::host
