// RCL against speed: one full constant-speed run per speed (spec section 11's RCL(v)).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "ride/ride_run.hpp"
#include "road/host_road.hpp"

namespace halftruck::host {

struct SweepPoint {
    double speed_kmh = 0.0;
    double peak_rcl_db = 0.0;
    double overall_rcl_db = 0.0;
    double peak_acc_mps2 = 0.0;
    IsoSample iso{};                // ISO 2631-1's measures of the run (NaN: the step cannot carry them)
    std::uint64_t saturations = 0;  // fixed point only
    std::uint64_t steps = 0;
};

// The speeds from, from + step, ... up to `to` (inclusive within rounding).
// InputError for a range that is empty, not finite, negative, or over 100000 speeds.
std::vector<double> sweep_speeds(double from_kmh, double to_kmh, double step_kmh);

// Checks every speed's set-up (InputError naming the problem) without running.
void plan_sweep(const HostRoad& road, const RideRunConfig& base, const std::vector<double>& speeds);

// Called after each speed with (done, total), from one thread at a time.
using SweepProgress = std::function<void(std::size_t, std::size_t)>;

// One run per speed on up to `threads` threads (0: one), each speed the core's
// own run, so the points (in speed order) are the same for any thread count.
// An error in a run is rethrown here, the lowest speed's first.
std::vector<SweepPoint> run_sweep(const HostRoad& road, const RideRunConfig& base,
                                  const std::vector<double>& speeds, const SweepProgress& progress = {},
                                  unsigned threads = 1);

// A bar on stderr, drawn only when stderr is a terminal.
SweepProgress terminal_progress_bar(const std::string& label);

}  // namespace halftruck::host
