#include "replay/replay_run.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "cli/input_error.hpp"
#include "halftruck/comfort/ride_comfort.hpp"
#include "halftruck/monitor/comfort_monitor.hpp"
#include "halftruck/platform/can/j1939_node.hpp"
#include "halftruck/platform/controller_loop.hpp"
#include "io/input_text.hpp"
#include "io/param_file.hpp"
#include "replay_platform.hpp"
#include "ride/host_fixed.hpp"

namespace halftruck::host {

MonitorCalibration calibration_for_rate(double rate_hz) {
    // The measured RCL is the RMS of the last rms_tau_s of ticks: a whole
    // number of ticks only at whole rates.
    if (!std::isfinite(rate_hz) || !(rate_hz >= 1.0) || !(rate_hz <= 1000.0) ||
        rate_hz != std::floor(rate_hz))
        throw InputError("replay: --rate-hz " + text::format_number(rate_hz) +
                         ": expected 1 to 1000 ticks a second, a whole number (the measured RCL is "
                         "the RMS of 1 s of ticks; the model steps at 1 ms)");
    MonitorCalibration c;
    const double scale = (1.0 / rate_hz) / c.tick_period_s;
    c.tick_period_s = 1.0 / rate_hz;
    c.late_tick_tolerance_s = 0.5 * c.tick_period_s;
    c.budget_steps_per_tick = static_cast<std::uint32_t>(std::lround(c.budget_steps_per_tick * scale));
    // One block size serves the twin (1000 model steps in 1 s) and the
    // measured RMS (rate ticks in 1 s): a divisor of both, so that each window
    // is a whole number of blocks, the largest up to the ECU's 10 (at multiples
    // of 10 Hz the ECU's own: 100 entries for the twin, rate / 10 measured).
    const auto rate = static_cast<std::uint32_t>(rate_hz);
    const std::uint32_t model_steps_a_second = 1000;
    std::uint32_t block = c.rms_block_samples;
    while (block > 1 && (rate % block != 0 || model_steps_a_second % block != 0)) --block;
    c.rms_block_samples = block;
    return c;
}

namespace {

std::string setup_message(const MonitorSetup& s) {
    switch (s.status) {
        case MonitorStatus::invalid_calibration:
            return std::string("monitor calibration '") + s.calibration_field + "': out of range";
        case MonitorStatus::invalid_params:
            return std::string("parameter '") + s.params.key + "' = " + text::format_number(s.params.value) +
                   ": " + param_problem(s.params);
        case MonitorStatus::invalid_route:
            return std::string("route: ") + describe(s.route) +
                   (s.road != RoadStatus::ok ? std::string(", ") + describe(s.road) : "");
        default:
            return std::string("monitor: ") + describe(s.status);
    }
}

template <typename T>
ReplaySummary replay_in(const RouteTable& route, const Drive& drive, const ReplayConfig& config,
                        const TickSink& on_tick) {
    using Monitor = ComfortMonitor<T, kReplayRmsCapacity>;
    ReplaySummary sum;
    sum.worst_predicted_rcl_db = -HUGE_VAL;
    sum.worst_measured_rcl_db = std::nan("");
    sum.worst_measured_rms_mps2 = std::nan("");
    const bool iso = config.calibration.metric == ComfortMetric::iso2631;
    sum.measured_mtvv_mps2 = iso ? std::nan("") : 0.0;
    MonitorOutputs previous{};
    bool first = true;
    std::unique_ptr<ReplayPlatform> platform;
    const auto event = [&](const ReplayTick& t, const char* kind, const char* reason) {
        ReplayEvent e;
        e.t_s = t.t_s;
        e.x_m = t.out.front_x_m;
        e.speed_kmh = t.out.speed_kmh;
        e.limit_kmh = t.out.limit_known ? t.out.limit_ahead_kmh : std::nan("");
        e.limit_from_m = t.out.limit_from_m;
        e.kind = kind;
        e.reason = reason;
        sum.events.push_back(e);
    };
    const double dt = config.calibration.tick_period_s;
    const auto publish = [&](const MonitorOutputs& out) {
        const ReplayTick tick{platform->drive_time_s(out.time_us), out};
        if (!first) {
            if (out.warning && !previous.warning) {
                ++sum.warnings;
                event(tick, "warning_on", warning_reason_name(out.warning_reason));
            } else if (!out.warning && previous.warning) {
                event(tick, "warning_off", warning_reason_name(previous.warning_reason));
            }
        }
        const std::uint32_t before = first ? 0 : previous.fault_bits;
        for (int i = 1; i < kFaultReasonCount; ++i) {
            const std::uint32_t bit = fault_bit(static_cast<FaultReason>(i));
            if ((out.fault_bits & bit) && !(before & bit)) {
                ++sum.faults;
                event(tick, "fault_on", fault_reason_name(static_cast<FaultReason>(i)));
            } else if (!(out.fault_bits & bit) && (before & bit)) {
                event(tick, "fault_off", fault_reason_name(static_cast<FaultReason>(i)));
            }
        }
        if (out.limit_known && out.speed_kmh > out.limit_ahead_kmh) sum.seconds_over_limit += dt;
        if (out.warning) sum.seconds_warning += dt;
        if (out.limit_state == LimitState::not_ready) {
            sum.seconds_limit_not_ready += dt;
            // Standing still, the search has all the time it needs: moving, it must keep up.
            if (out.speed_kmh > 0.0) sum.seconds_limit_not_ready_moving += dt;
        }
        if (iso) {
            if (out.predicted_wk_rms_mps2 > config.calibration.limit_mps2)
                sum.seconds_predicted_over_limit += dt;
            if (out.predicted_wk_rms_mps2 > sum.predicted_mtvv_mps2)
                sum.predicted_mtvv_mps2 = out.predicted_wk_rms_mps2;
            if (out.measured_rcl_valid && !(out.measured_wk_rms_mps2 <= sum.measured_mtvv_mps2))
                sum.measured_mtvv_mps2 = out.measured_wk_rms_mps2;
        } else {
            if (out.predicted_rcl_db > config.calibration.limit_db) sum.seconds_predicted_over_limit += dt;
            if (out.predicted_rcl_db > sum.worst_predicted_rcl_db)
                sum.worst_predicted_rcl_db = out.predicted_rcl_db;
        }
        if (!iso && out.measured_rcl_valid && !(out.measured_rcl_db <= sum.worst_measured_rcl_db)) {
            sum.worst_measured_rcl_db = out.measured_rcl_db;
            // An RMS of 0 has no level in dB (-inf): the RMS says it as a number.
            sum.worst_measured_rms_mps2 = std::isfinite(out.measured_rcl_db)
                                              ? kReferenceAccMps2 * std::pow(10.0, out.measured_rcl_db / 20.0)
                                              : 0.0;
        }
        if (out.steps_this_tick > sum.max_steps_per_tick) sum.max_steps_per_tick = out.steps_this_tick;
        previous = out;
        first = false;
        if (on_tick) on_tick(tick);
    };
    const auto log_line = [&](const std::string& line) { sum.log_lines.push_back(line); };
    if (drive.from_can_log())
        platform = std::make_unique<ReplayPlatform>(drive.bus, drive.bus_end_us, publish, log_line);
    else
        platform = std::make_unique<ReplayPlatform>(drive.frames, publish, log_line);
    for (const auto& [at_s, delay_s] : config.late_ticks) platform->add_late_tick(at_s, delay_s);

    auto monitor = std::make_unique<Monitor>();
    ControllerLoop<Monitor, j1939::Node> loop(*platform, *monitor);
    // The J1939 node: a CAN log's speed and load, and the monitor's own message.
    j1939::Node node;
    j1939::NodeConfig bus = j1939::node_config_for(config.params);
    bus.inputs_from_bus = drive.from_can_log();
    node.reset(bus);
    if (drive.from_can_log() || config.send_frames) loop.attach_bus(node);
    const MonitorSetup setup =
        loop.initialize(config.params, config.features, route.route(), config.calibration);
    if (!setup.ok()) throw InputError(setup_message(setup));
    const auto started = std::chrono::steady_clock::now();
    const auto& ahead = monitor->lookahead();
    std::size_t searched = 0;
    while (loop.step()) {
        if (ahead.windows_searched() == searched) continue;
        searched = ahead.windows_searched();
        // Every window the tick's search finished (several: level ones are quick; a
        // re-searched one, when the speed left its band, is not the last new one).
        for (std::size_t i = 0; i < ahead.windows_completed(); ++i) {
            const std::size_t k = ahead.completed_window(i);
            ReplayWindow w;
            w.from_m = ahead.window_start_m(k);
            w.to_m = ahead.window_to_m(k);
            w.apply_from_m = ahead.window_apply_from_m(k);
            w.apply_to_m = ahead.window_apply_to_m(k);
            w.limit_kmh = ahead.window_limit_kmh(k);
            w.status = limit_status_name(ahead.window_status(k));
            w.steps = ahead.window_steps(k);
            w.done_t_s = platform->drive_time_s(monitor->outputs().time_us);
            sum.windows.push_back(w);
        }
    }
    sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const MonitorOutputs& last = monitor->outputs();
    sum.ticks = last.ticks;
    sum.duration_s = static_cast<double>(last.time_us) * 1e-6;
    sum.realtime_factor = sum.wall_s > 0.0 ? sum.duration_s / sum.wall_s : 0.0;
    sum.distance_m = last.front_x_m - route.route().begin_m;
    sum.total_steps = last.total_steps;
    sum.windows_searched = last.windows_searched;
    sum.overruns = loop.overruns();
    sum.worst_window_steps = monitor->lookahead().worst_steps();
    sum.speed_resets = monitor->lookahead().speed_resets();
    sum.refinements = monitor->lookahead().refinements();
    sum.sustained_speed_kmh = monitor->sustained_speed_kmh();
    sum.sent_frames = platform->sent();
    return sum;
}

}  // namespace

ReplaySummary run_replay(const RouteTable& route, const Drive& drive, const ReplayConfig& config,
                         const TickSink& on_tick) {
    HostSaturations::reset();
    ReplaySummary sum;
    switch (config.scalar) {
        case Scalar::single_precision:
            sum = replay_in<float>(route, drive, config, on_tick);
            break;
        case Scalar::fixed_point:
            route.check_fits_fixed_point();
            sum = replay_in<HostFixed>(route, drive, config, on_tick);
            break;
        case Scalar::double_precision:
            sum = replay_in<double>(route, drive, config, on_tick);
            break;
    }
    sum.saturations = HostSaturations::count();
    return sum;
}

}  // namespace halftruck::host
