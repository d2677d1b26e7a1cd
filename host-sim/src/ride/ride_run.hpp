// One constant-speed run of the core over a host road, in the scalar asked for,
// scored for comfort, with a callback per sample (t = 0 and after every step)
// that sees the sample in double. The base of simulate, sweep and paper.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>

#include "halftruck/comfort/comfort_run.hpp"
#include "halftruck/model/model_features.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "road/host_road.hpp"

namespace halftruck::host {

// The host's running-RMS window: up to 131 s at 1 ms.
inline constexpr std::size_t kHostRmsCapacity = std::size_t{1} << 17;
// A smaller ring for a single run whose window fits it (every window up to 4 s
// at 1 ms): a run's ring is zeroed whole when it is made, and kHostRmsCapacity's
// 1 MiB costs page faults. The capacity does not change the sums.
inline constexpr std::size_t kShortRmsCapacity = 4096;
inline bool fits_short_rms(double tau_s, double dt_s) {
    return tau_s / dt_s < 4000.0;  // the window's entries, as ComfortRun rounds them, with room
}
// f(std::integral_constant<std::size_t, C>{}) with C the ring capacity for a
// run with this window: kShortRmsCapacity where it fits, kHostRmsCapacity else.
template <typename F>
decltype(auto) with_rms_capacity(double tau_s, double dt_s, F&& f) {
    if (fits_short_rms(tau_s, dt_s)) return f(std::integral_constant<std::size_t, kShortRmsCapacity>{});
    return f(std::integral_constant<std::size_t, kHostRmsCapacity>{});
}

// The scalars the host can run the core in.
enum class Scalar { double_precision, single_precision, fixed_point };
const char* scalar_name(Scalar s);
// "double", "float" or "fixed"; InputError naming the option otherwise.
Scalar parse_scalar(const std::string& text);

struct RideRunConfig {
    VehicleParams params{};
    ModelFeatures features = ModelFeatures::nonlinear();
    double speed_kmh = 0.0;
    double dt_s = 0.001;
    double duration_s = -1.0;  // negative: the spec's default for the road
    double tau_s = 1.0;        // running-RMS window
    Scalar scalar = Scalar::double_precision;
    ComfortMetric metric = ComfortMetric::rcl;  // what judges the run (a limit search, a sweep's class)
    double limit_mps2 = kIsoComfortLimitMps2;   // the iso2631 metric's MTVV limit
};

// ISO 2631-1 on one sample: the Wk-weighted acceleration, its running RMS, and
// the run's measures so far (whole_body_vibration.hpp). NaN where the step cannot
// carry the weighting (a step of 5 ms or more: the 100 Hz band limit).
struct IsoSample {
    double weighted_acc_mps2 = __builtin_nan("");
    double running_rms_mps2 = __builtin_nan("");
    double aw_mps2 = __builtin_nan("");
    double mtvv_mps2 = __builtin_nan("");
    double vdv_mps175 = __builtin_nan("");
    double crest_factor = __builtin_nan("");
};

// One sample of a run, whatever the scalar, in double.
struct RideSample {
    double t_s = 0.0;
    double front_x_m = 0.0;
    VehicleState<double> state{};
    ModelEvaluation<double> eval{};
    RoadPoint<double> road_front{};
    RoadPoint<double> road_rear{};
    double running_rcl_db = 0.0;
    double peak_rcl_db = 0.0;     // so far
    double overall_rcl_db = 0.0;  // so far
    IsoSample iso{};
    const VehicleParams* params = nullptr;
};

struct RideRunInfo {
    std::uint64_t steps = 0;
    double duration_s = 0.0;
    double start_m = 0.0;
    std::uint64_t saturations = 0;                     // fixed point: results that hit a format's rail
    WeightingStatus iso_status = WeightingStatus::ok;  // why the ISO 2631-1 measures are missing
};

// Why a step gives no ISO 2631-1 measures, for messages ("" where it gives them).
std::string iso_unavailable_reason(double dt_s);

constexpr double kmh_to_mps(double kmh) {
    return kmh / 3.6;
}

// The number of steps and the duration a run will take; InputError naming the
// option or parameter when the configuration cannot run.
RideRunInfo plan_ride(const HostRoad& road, const RideRunConfig& config);

using SampleSink = std::function<void(const RideSample&)>;
RideRunInfo run_ride(const HostRoad& road, const RideRunConfig& config, const SampleSink& on_sample);

// What a run gives at its end, and the largest |comfort acceleration| of its
// samples: run_ride's last sample and the largest of its samples, the same
// values, without making a sample (three logarithms and the ISO 2631-1
// measures) at every step. A sweep's point.
struct RideEndFigures {
    RideRunInfo info{};
    double peak_acc_mps2 = 0.0;
    double peak_rcl_db = 0.0;
    double overall_rcl_db = 0.0;
    IsoSample iso{};
};
RideEndFigures ride_end_figures(const HostRoad& road, const RideRunConfig& config);

}  // namespace halftruck::host
