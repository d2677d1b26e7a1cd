#include "ride_run.hpp"

#include <cmath>
#include <memory>

#include "halftruck/run_length.hpp"
#include "input_error.hpp"
#include "input_text.hpp"

namespace halftruck::host {

namespace {

std::string setup_message(const SimSetup& setup, const RideRunConfig& config) {
    switch (setup.status) {
        case SimStatus::invalid_params:
            return std::string("parameter '") + setup.params.key + "' = " + text::format_number(setup.params.value) + ": " +
                   describe(setup.params.status);
        case SimStatus::invalid_road: return std::string("road: ") + describe(setup.road);
        case SimStatus::step_not_positive: return "--dt " + text::format_number(config.dt_s) + ": " + describe(setup.status);
        case SimStatus::speed_not_valid:
            return "--speed-kmh " + text::format_number(config.speed_kmh) + ": " + describe(setup.status);
        case SimStatus::ok: break;
    }
    return "ok";
}

}  // namespace

RideRunInfo plan_ride(const HostRoad& road, const RideRunConfig& config) {
    if (!std::isfinite(config.speed_kmh) || config.speed_kmh < 0.0)
        throw InputError("--speed-kmh " + text::format_number(config.speed_kmh) + ": must be finite and not negative");
    if (!std::isfinite(config.dt_s) || !(config.dt_s > 0.0))
        throw InputError("--dt " + text::format_number(config.dt_s) + ": must be finite and greater than zero");
    const ParamCheck check = check_params(config.params);
    if (!check.ok())
        throw InputError(std::string("parameter '") + check.key + "' = " + text::format_number(check.value) + ": " +
                         describe(check.status));
    const RoadSource<double> source = road.source();
    const RoadStatus road_status = source.check();
    if (road_status != RoadStatus::ok) throw InputError("road " + road.description() + ": " + describe(road_status));

    RideRunInfo info;
    info.start_m = default_start_m(source);
    double duration = config.duration_s;
    if (duration < 0.0) {
        duration = default_duration_s(source, config.params.wheelbase_m(), kmh_to_mps(config.speed_kmh), info.start_m);
        if (duration < 0.0)
            throw InputError("--speed-kmh 0: the truck never reaches the end of the road; give --duration");
    } else if (!std::isfinite(duration) || !(duration > 0.0)) {
        throw InputError("--duration " + text::format_number(duration) + ": must be finite and greater than zero");
    }
    const double steps = run_steps(duration, config.dt_s);
    if (!(steps <= kMaxRunSteps))
        throw InputError("--duration " + text::format_number(duration) + " with --dt " +
                         text::format_number(config.dt_s) + " would take " + text::format_number(steps) +
                         " steps (at most 2e9)");
    const double window = config.tau_s / config.dt_s;
    if (!std::isfinite(config.tau_s) || !(window >= 0.5) || !(window < kHostRmsCapacity + 0.5))
        throw InputError("--tau " + text::format_number(config.tau_s) + ": the window must hold 1 to " +
                         std::to_string(kHostRmsCapacity) + " steps of --dt " + text::format_number(config.dt_s));
    info.steps = static_cast<std::uint64_t>(steps);
    info.duration_s = static_cast<double>(info.steps) * config.dt_s;
    return info;
}

RideRunInfo run_ride(const HostRoad& road, const RideRunConfig& config, const SampleSink& on_sample) {
    const RideRunInfo info = plan_ride(road, config);
    // The running-RMS ring is 1 MiB: on the heap, not the stack.
    auto run = std::make_unique<HostComfortRun>();
    ComfortRunConfig run_config;
    run_config.dt_s = config.dt_s;
    run_config.tau_s = config.tau_s;
    run_config.duration_s = info.duration_s;
    const ComfortRunStatus status =
        run->start(config.params, config.features, road.source(), config.speed_kmh, run_config);
    if (status == ComfortRunStatus::invalid_setup) throw InputError(setup_message(run->sim_setup(), config));
    if (status != ComfortRunStatus::ok) throw InputError("the run could not start (internal check failed)");
    on_sample(*run);
    while (!run->finished()) {
        run->advance(1);
        on_sample(*run);
    }
    return info;
}

}  // namespace halftruck::host
