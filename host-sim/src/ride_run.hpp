// One constant-speed run of the double-precision model over a host road, scored
// for comfort, with a callback per sample (t = 0 and after every step). The base
// of simulate and sweep.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "halftruck/comfort_run.hpp"
#include "halftruck/model_features.hpp"
#include "halftruck/vehicle_params.hpp"
#include "host_road.hpp"

namespace halftruck::host {

// The host's running-RMS window: up to 131 s at 1 ms.
inline constexpr std::size_t kHostRmsCapacity = std::size_t{1} << 17;
using HostComfortRun = ComfortRun<double, kHostRmsCapacity>;

struct RideRunConfig {
    VehicleParams params{};
    ModelFeatures features = ModelFeatures::nonlinear();
    double speed_kmh = 0.0;
    double dt_s = 0.001;
    double duration_s = -1.0;  // negative: the spec's default for the road
    double tau_s = 1.0;        // running-RMS window
};

struct RideRunInfo {
    std::uint64_t steps = 0;
    double duration_s = 0.0;
    double start_m = 0.0;
};

constexpr double kmh_to_mps(double kmh) { return kmh / 3.6; }

// The number of steps and the duration a run will take; InputError naming the
// option or parameter when the configuration cannot run.
RideRunInfo plan_ride(const HostRoad& road, const RideRunConfig& config);

using SampleSink = std::function<void(const HostComfortRun&)>;
RideRunInfo run_ride(const HostRoad& road, const RideRunConfig& config, const SampleSink& on_sample);

}  // namespace halftruck::host
