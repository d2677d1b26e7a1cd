#include "ride/ride_run.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "cli/input_error.hpp"
#include "halftruck/model/run_length.hpp"
#include "halftruck/monitor/calibration_range.hpp"
#include "io/input_text.hpp"
#include "io/param_file.hpp"
#include "ride/host_fixed.hpp"

namespace halftruck::host {

namespace {

std::string setup_message(const SimSetup& setup, const RideRunConfig& config) {
    switch (setup.status) {
        case SimStatus::invalid_params:
            return std::string("parameter '") + setup.params.key +
                   "' = " + text::format_number(setup.params.value) + ": " + param_problem(setup.params);
        case SimStatus::invalid_road:
            return std::string("road: ") + describe(setup.road);
        case SimStatus::step_not_positive:
            return "--dt " + text::format_number(config.dt_s) + ": " + describe(setup.status);
        case SimStatus::speed_not_valid:
            return "--speed-kmh " + text::format_number(config.speed_kmh) + ": " + describe(setup.status);
        case SimStatus::ok:
            break;
    }
    return "ok";
}

}  // namespace

RideRunInfo plan_ride(const HostRoad& road, const RideRunConfig& config) {
    if (!std::isfinite(config.speed_kmh) || config.speed_kmh < 0.0)
        throw InputError("--speed-kmh " + text::format_number(config.speed_kmh) +
                         ": must be finite and not negative");
    if (config.scalar == Scalar::fixed_point && !holds_speed_kmh<HostFixed>(config.speed_kmh))
        throw InputError("--speed-kmh " + text::format_number(config.speed_kmh) + ": " +
                         fixed_point_speed_range());
    if (!std::isfinite(config.dt_s) || !(config.dt_s > 0.0))
        throw InputError("--dt " + text::format_number(config.dt_s) +
                         ": must be finite and greater than zero");
    const ParamCheck check = check_params(config.params);
    if (!check.ok())
        throw InputError(std::string("parameter '") + check.key + "' = " + text::format_number(check.value) +
                         ": " + param_problem(check));
    const RoadSource<double> source = road.source();
    const RoadStatus road_status = source.check();
    if (road_status != RoadStatus::ok)
        throw InputError("road " + road.description() + ": " + describe(road_status));

    RideRunInfo info;
    info.start_m = default_start_m(source);
    double duration = config.duration_s;
    if (duration < 0.0) {
        duration = default_duration_s(source, config.params.wheelbase_m(), kmh_to_mps(config.speed_kmh),
                                      info.start_m);
        if (duration < 0.0)
            throw InputError("--speed-kmh 0: the truck never reaches the end of the road; give --duration");
    } else if (!std::isfinite(duration) || !(duration > 0.0)) {
        throw InputError("--duration " + text::format_number(duration) +
                         ": must be finite and greater than zero");
    }
    const double steps = run_steps(duration, config.dt_s);
    if (!(steps <= kMaxRunSteps))
        throw InputError("--duration " + text::format_number(duration) + " with --dt " +
                         text::format_number(config.dt_s) + " would take " + text::format_number(steps) +
                         " steps (at most 2e9)");
    const double window = config.tau_s / config.dt_s;
    if (!std::isfinite(config.tau_s) || !(window >= 0.5) || !(window < kHostRmsCapacity + 0.5))
        throw InputError("--tau " + text::format_number(config.tau_s) + ": the window must hold 1 to " +
                         std::to_string(kHostRmsCapacity) + " steps of --dt " +
                         text::format_number(config.dt_s));
    if (config.metric == ComfortMetric::iso2631) {
        const std::string reason = iso_unavailable_reason(config.dt_s);
        if (!reason.empty()) throw InputError("--metric iso2631 with " + reason);
        if (!std::isfinite(config.limit_mps2) || !(config.limit_mps2 > 0.0))
            throw InputError("--limit-mps2 " + text::format_number(config.limit_mps2) +
                             ": must be finite and greater than zero");
    }
    info.steps = static_cast<std::uint64_t>(steps);
    info.duration_s = static_cast<double>(info.steps) * config.dt_s;
    return info;
}

std::string iso_unavailable_reason(double dt_s) {
    const WeightingStatus status = design_weighting(kWeightingWk, dt_s).status;
    if (status == WeightingStatus::ok) return "";
    return "--dt " + text::format_number(dt_s) +
           ": ISO 2631-1's Wk weighting needs a step below 0.005 s (its 100 Hz band limit under half the "
           "rate)";
}

const char* scalar_name(Scalar s) {
    switch (s) {
        case Scalar::single_precision:
            return "float";
        case Scalar::fixed_point:
            return "fixed";
        case Scalar::double_precision:
            break;
    }
    return "double";
}

Scalar parse_scalar(const std::string& text) {
    if (text == "double") return Scalar::double_precision;
    if (text == "float") return Scalar::single_precision;
    if (text == "fixed") return Scalar::fixed_point;
    throw InputError("--scalar " + text::quote(text) + ": expected 'double', 'float' or 'fixed'");
}

namespace {

template <typename T>
StateRate<double> widened(const StateRate<T>& r) {
    const auto d = [](auto v) { return as_double(v); };
    return {d(r.z), d(r.theta), d(r.zf), d(r.zr), d(r.vz), d(r.vtheta), d(r.vzf), d(r.vzr)};
}

template <typename T>
AxleForces<double> widened(const AxleForces<T>& f) {
    const auto d = [](auto v) { return as_double(v); };
    return {d(f.spring),
            d(f.damper),
            d(f.bump_stop),
            d(f.suspension),
            d(f.tire),
            d(f.tire_compression_m),
            d(f.suspension_travel_m)};
}

template <typename T>
using HostRun = ComfortRun<T, kHostRmsCapacity, kHostRmsCapacity>;

// ISO 2631-1's measures of the run so far (NaN where the step cannot carry them).
template <typename Run>
IsoSample iso_of(const Run& run) {
    IsoSample iso;
    if (run.iso_status() == WeightingStatus::ok) {
        const auto& m = run.iso();
        iso.weighted_acc_mps2 = as_double(m.weighted());
        iso.running_rms_mps2 = m.running_rms_mps2();
        iso.aw_mps2 = m.aw_mps2();
        iso.mtvv_mps2 = m.mtvv_mps2();
        iso.vdv_mps175 = m.vdv_mps175();
        iso.crest_factor = m.crest_factor();
    }
    return iso;
}

template <typename T>
RideSample sample_of(const HostRun<T>& run, const VehicleParams& params) {
    const auto d = [](auto v) { return as_double(v); };
    const RideSimulation<T>& sim = run.simulation();
    const VehicleState<T>& y = sim.state();
    const ModelEvaluation<T>& e = sim.current();
    RideSample s;
    s.t_s = sim.time_s();
    s.front_x_m = static_cast<double>(sim.front_x_m());
    s.state = {d(y.z_m),    d(y.theta_rad),    d(y.zf_m),    d(y.zr_m),
               d(y.vz_mps), d(y.vtheta_radps), d(y.vzf_mps), d(y.vzr_mps)};
    s.eval = {widened(e.rate), widened(e.front), widened(e.rear), d(e.comfort_acc_mps2)};
    const RoadPoint<T> front = sim.road_front(), rear = sim.road_rear();
    s.road_front = {d(front.elevation_m), d(front.slope)};
    s.road_rear = {d(rear.elevation_m), d(rear.slope)};
    s.running_rcl_db = run.running_rcl_db();
    s.peak_rcl_db = run.peak_rcl_db();
    s.overall_rcl_db = run.overall_rcl_db();
    s.iso = iso_of(run);
    s.params = &params;
    return s;
}

// The run started as the configuration asks; InputError where it cannot start.
template <typename T, typename Run = HostRun<T>>
std::unique_ptr<Run> started_run(const HostRoad& road, const RideRunConfig& config, RideRunInfo& info) {
    // A HostRun's rings are 1 MiB each: on the heap, not the stack.
    auto run = std::make_unique<Run>();
    ComfortRunConfig run_config;
    run_config.dt_s = config.dt_s;
    run_config.tau_s = config.tau_s;
    run_config.duration_s = info.duration_s;
    const ComfortRunStatus status =
        run->start(config.params, config.features, road.source<T>(), config.speed_kmh, run_config,
                   MetricConfig{config.metric, config.limit_mps2});
    if (status == ComfortRunStatus::invalid_setup) throw InputError(setup_message(run->sim_setup(), config));
    if (status != ComfortRunStatus::ok) throw InputError("the run could not start (internal check failed)");
    info.iso_status = run->iso_status();
    return run;
}

template <typename T>
void run_in(const HostRoad& road, const RideRunConfig& config, RideRunInfo& info,
            const SampleSink& on_sample) {
    const auto run = started_run<T>(road, config, info);
    on_sample(sample_of(*run, config.params));
    while (!run->finished()) {
        run->advance(1);
        on_sample(sample_of(*run, config.params));
    }
    info.saturations = HostSaturations::count();
}

// As run_in with a sink keeping the largest |comfort acceleration| and the
// last sample's levels: std::max(peak, |a|) from 0, as a sweep's sink does.
template <typename T, typename Run>
void end_figures_in(const HostRoad& road, const RideRunConfig& config, RideEndFigures& end) {
    const auto run = started_run<T, Run>(road, config, end.info);
    const auto acc = [&] { return std::fabs(as_double(run->simulation().current().comfort_acc_mps2)); };
    double peak = std::max(0.0, acc());
    while (!run->finished()) {
        run->advance(1);
        peak = std::max(peak, acc());
    }
    end.peak_acc_mps2 = peak;
    end.peak_rcl_db = run->peak_rcl_db();
    end.overall_rcl_db = run->overall_rcl_db();
    end.iso = iso_of(*run);
    end.info.saturations = HostSaturations::count();
}

// The rings as short as the window allows (with_rms_capacity): a run's rings
// are zeroed whole when it is made, and a sweep makes one a speed.
template <typename T>
void end_figures_in(const HostRoad& road, const RideRunConfig& config, RideEndFigures& end) {
    with_rms_capacity(config.tau_s, config.dt_s, [&](auto capacity) {
        constexpr std::size_t kCapacity = decltype(capacity)::value;
        end_figures_in<T, ComfortRun<T, kCapacity, kCapacity>>(road, config, end);
    });
}

// f(ScalarTag<T>{}) with T the scalar the configuration asks for, the
// saturation count cleared first (a fixed-point road checked for its format).
template <typename T>
struct ScalarTag {
    using type = T;
};
template <typename F>
void in_scalar(const HostRoad& road, Scalar scalar, F&& f) {
    HostSaturations::reset();
    switch (scalar) {
        case Scalar::single_precision:
            f(ScalarTag<float>{});
            return;
        case Scalar::fixed_point:
            road.check_fits_fixed_point();
            f(ScalarTag<HostFixed>{});
            return;
        case Scalar::double_precision:
            break;
    }
    f(ScalarTag<double>{});
}

}  // namespace

RideEndFigures ride_end_figures(const HostRoad& road, const RideRunConfig& config) {
    RideEndFigures end;
    end.info = plan_ride(road, config);
    in_scalar(road, config.scalar,
              [&](auto tag) { end_figures_in<typename decltype(tag)::type>(road, config, end); });
    return end;
}

RideRunInfo run_ride(const HostRoad& road, const RideRunConfig& config, const SampleSink& on_sample) {
    RideRunInfo info = plan_ride(road, config);
    in_scalar(road, config.scalar,
              [&](auto tag) { run_in<typename decltype(tag)::type>(road, config, info, on_sample); });
    return info;
}

}  // namespace halftruck::host
