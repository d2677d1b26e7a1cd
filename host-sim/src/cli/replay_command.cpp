// `halftruck replay`: the comfort monitor's controller loop over a recorded
// drive on a route, as the ECU runs it, as fast as the host can.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "cli/input_error.hpp"
#include "cli/run_options.hpp"
#include "halftruck/comfort/ride_comfort.hpp"
#include "io/input_text.hpp"
#include "io/json_object.hpp"
#include "io/utf8_text.hpp"
#include "plot/gnuplot_plot.hpp"
#include "replay/candump_log.hpp"
#include "replay/drive_file.hpp"
#include "replay/replay_log.hpp"
#include "replay/replay_run.hpp"
#include "road/road_file.hpp"
#include "road/route_table.hpp"

namespace halftruck::host {

namespace {

std::vector<OptionSpec> replay_options() {
    std::vector<OptionSpec> table = truck_and_model_options();
    table.push_back(
        {"road-file", true, false, "ROUTE", "the route: a .csv profile or an OpenCRG .crg (required)"});
    for (auto& o : road_file_option_specs()) table.push_back(o);
    table.push_back({"route-spacing-m", true, false, "S",
                     "spacing of the route table for an unevenly spaced profile, m (default 0.05)"});
    table.push_back({"drive", true, false, "DRIVE.csv",
                     "the drive: time_s,speed_kmh[,acc_mps2] (this or --can-log is required)"});
    table.push_back({"can-log", true, false, "LOG",
                     "the drive as a recorded CAN log (candump -l): J1939 CCVS1 speed, VW axle loads"});
    table.push_back({"can-out", true, false, "LOG", "write the monitor's own J1939 frames (candump -l)"});
    table.push_back(
        {"rate-hz", true, false, "F", "ticks a second of the monitor's task, 1 to 1000 (default 1000)"});
    table.push_back({"search", true, false, "band|full",
                     "the look-ahead's search: the speeds around the truck's (band, default) or every "
                     "window's whole sweep (full, the limits a map holds)"});
    table.push_back({"budget-steps", true, false, "N",
                     "model steps a tick, the twin's and the search's (default 200; an ECU's is 20)"});
    table.push_back({"refine-steps", true, false, "N",
                     "of those, the most a tick spends refining band answers into the whole sweep's "
                     "(default: all; an ECU's is 0)"});
    table.push_back(
        {"run-start-steps", true, false, "N",
         "of those, what the search charges for a run's start (default 0; the Cortex-M3's is 3)"});
    table.push_back({"search-dt", true, false, "S",
                     "the search's integration step, s: up to 0.01, a whole number of them in the "
                     "twin's RMS block (10 ms at 1 kHz; default 0.001, the twin's; the ECUs' 0.005)"});
    table.push_back(
        {"late-tick", true, true, "T:MS", "inject a late tick: the tick due at T s comes MS ms late"});
    for (auto& o : metric_options()) table.push_back(o);
    table.push_back({"out", true, false, "log.csv", "write one row per tick"});
    table.push_back(
        {"windows", true, false, "windows.csv", "write each look-ahead window searched and its limit"});
    table.push_back({"events", true, false, "events.csv", "write the warning and fault events"});
    table.push_back({"plot", true, false, "plot.png|.svg",
                     "plot speed, limit ahead and RCL along the route (gnuplot; PNG or SVG by the name)"});
    table.push_back({"json", false, false, "", "print one JSON object instead of the text summary"});
    table.push_back({"help", false, false, "", "show this help"});
    return table;
}

std::pair<double, double> parse_late_tick(const std::string& text) {
    const auto colon = text.find(':');
    double at = 0.0, ms = 0.0;
    if (colon == std::string::npos || text::parse_number(text.substr(0, colon), at) ||
        text::parse_number(text.substr(colon + 1), ms) || !(ms > 0.0) || ms > 60000.0)
        throw InputError("replay: --late-tick " + text::quote(text) +
                         ": expected T:MS, a drive time in s and a delay of 0 to 60000 ms, e.g. 12.5:4");
    return {at, ms * 1e-3};
}

// A late tick the drive never reaches would be silently dropped, and one
// before its start moved to the first tick: both are refused.
void check_late_ticks_inside(const std::vector<std::string>& texts, const Drive& drive) {
    const double first_s = drive.first_s(), last_s = drive.last_s();
    for (const std::string& late : texts) {
        const double at_s = parse_late_tick(late).first;
        if (at_s < first_s || at_s > last_s)
            throw InputError("replay: --late-tick " + text::quote(late) + ": drive time " +
                             text::format_number(at_s) + " s lies outside the drive, " +
                             text::format_number(first_s) + " to " + text::format_number(last_s) + " s");
    }
}

JsonObject event_json(const ReplayEvent& e) {
    JsonObject o;
    o.add("t_s", e.t_s).add("x_m", e.x_m).add("speed_kmh", e.speed_kmh);
    if (std::isfinite(e.limit_kmh)) {
        o.add("limit_kmh", e.limit_kmh).add("limit_from_m", e.limit_from_m);
    } else {
        o.add_null("limit_kmh").add_null("limit_from_m");
    }
    o.add("kind", e.kind).add("reason", e.reason);
    return o;
}

// Every 100 ms of the drive, for the plot.
struct PlotTrace {
    std::vector<double> x, speed, limit, rcl, warning;
    bool iso = false;  // rcl holds the twin's Wk-weighted running RMS as a level
    double next_t_s = -1e300;
    void add(const ReplayTick& t) {
        if (t.t_s < next_t_s) return;
        next_t_s = t.t_s + 0.1;
        x.push_back(t.out.front_x_m);
        speed.push_back(t.out.speed_kmh);
        limit.push_back(t.out.limit_known ? t.out.limit_ahead_kmh : std::nan(""));
        const double level =
            iso ? (t.out.predicted_wk_rms_mps2 > 0.0
                       ? rcl_db_of_mean_square(t.out.predicted_wk_rms_mps2 * t.out.predicted_wk_rms_mps2)
                       : -HUGE_VAL)
                : t.out.predicted_rcl_db;
        rcl.push_back(std::isfinite(level) && level > 60.0  // below 60 dB: still, not drawn
                          ? level
                          : std::nan(""));
        warning.push_back(t.out.warning ? 5.0 : 0.0);
    }
};

void draw(const PlotTrace& p, const std::string& path, const std::string& title,
          const MonitorCalibration& c) {
    PlotSpec spec;
    spec.title = title;
    spec.x_label = "front axle along the route, m";
    spec.y_label = p.iso ? "km/h (speed, limit ahead), dB re 1e-6 m/s^2 (Wk RMS)"
                         : "km/h (speed, limit ahead), dB (RCL)";
    spec.series.push_back({"speed, km/h", p.x, p.speed});
    spec.series.push_back({"comfort limit ahead, km/h", p.x, p.limit});
    spec.series.push_back(
        {p.iso ? "predicted Wk-weighted 1 s RMS (digital twin), dB" : "predicted RCL (digital twin), dB", p.x,
         p.rcl});
    spec.series.push_back({"warning (on = 5)", p.x, p.warning, "steps"});
    if (p.iso) {
        spec.horizontal_lines = {rcl_db_of_mean_square(c.limit_mps2 * c.limit_mps2)};
        spec.horizontal_label = "MTVV limit " + text::format_number(c.limit_mps2) + " m/s^2";
    } else {
        spec.horizontal_lines = {c.limit_db};
        spec.horizontal_label = text::format_number(c.limit_db) + " dB";
    }
    spec.width_px = 1400;
    write_plot(spec, path);
}

// The drive: a DRIVE.csv (--drive) or a recorded CAN log (--can-log), exactly one.
std::pair<Drive, std::string> read_drive_input(const ParsedOptions& options) {
    const auto drive_file = options.value("drive");
    const auto can_log = options.value("can-log");
    if (drive_file && can_log)
        throw InputError("replay: --drive and --can-log both give the drive: give one");
    if (can_log) return {read_candump_file(*can_log), *can_log};
    if (!drive_file) throw InputError("replay: --drive DRIVE.csv or --can-log LOG is required");
    return {read_drive_file(*drive_file), *drive_file};
}

std::string can_log_summary(const Drive& d, const std::string& name, double duration_s) {
    char line[256];
    std::snprintf(line, sizeof line,
                  ": candump log, %zu frames, %zu CCVS1 (speed), %zu VW (axle loads), %.1f s", d.can_lines,
                  d.speed_frames, d.load_frames, duration_s);
    return text::printable_line(name) + line;
}

// --can-out: the frames at the log's own time (a CAN log) or the drive file's (seconds, not negative).
void write_can_out(OutputFile& file, const ReplaySummary& s, const Drive& drive) {
    const std::uint64_t start_us = drive.from_can_log()
                                       ? drive.bus_start_us
                                       : static_cast<std::uint64_t>(std::llround(drive.first_s() * 1e6));
    write_candump(file, s.sent_frames, start_us, drive.bus_interface.empty() ? "can0" : drive.bus_interface);
}

void check_can_out_times(const Drive& drive) {
    if (!drive.from_can_log() && drive.first_s() < 0.0)
        throw InputError("replay: --can-out: the drive starts at a negative time, " +
                         text::format_number(drive.first_s()) + " s, which a candump log cannot hold");
}

void print_text(const ReplaySummary& s, const RouteTable& route, const std::string& route_name,
                const std::string& drive_name, const Drive& drive, const ReplayConfig& c) {
    const CompactRoute& r = route.route();
    std::printf("route      %s\n", route_name.c_str());
    std::printf("           %zu samples at %g m, %g mm a count: %zu bytes of table\n", r.count, r.spacing_m,
                r.quantum_m * 1000.0, route.bytes());
    if (drive.from_can_log())
        std::printf("drive      %s\n", can_log_summary(drive, drive_name, s.duration_s).c_str());
    else
        std::printf("drive      %s: %zu rows, %.1f s%s\n", text::printable_line(drive_name).c_str(),
                    drive.frames.size(), s.duration_s, drive.has_acc_column ? ", with acceleration" : "");
    std::printf(
        "monitor    %s core, %g Hz, budget %u steps a tick; windows %g m every %g m, at worst %llu steps "
        "each (keeps up to %.0f km/h)\n",
        scalar_name(c.scalar), 1.0 / c.calibration.tick_period_s, c.calibration.budget_steps_per_tick,
        c.calibration.window_length_m, c.calibration.window_hop_m,
        static_cast<unsigned long long>(s.worst_window_steps), s.sustained_speed_kmh);
    std::printf("warnings   %llu, on for %.1f s; %.1f s above the limit ahead\n",
                static_cast<unsigned long long>(s.warnings), s.seconds_warning, s.seconds_over_limit);
    std::printf("faults     %llu\n", static_cast<unsigned long long>(s.faults));
    if (c.calibration.metric == ComfortMetric::iso2631) {
        std::printf("metric     iso2631: ISO 2631-1 MTVV at most %g m/s^2 (ahead and measured)\n",
                    c.calibration.limit_mps2);
        std::printf("predicted  MTVV %.4f m/s^2, %.1f s over %g m/s^2\n", s.predicted_mtvv_mps2,
                    s.seconds_predicted_over_limit, c.calibration.limit_mps2);
        if (std::isfinite(s.measured_mtvv_mps2))
            std::printf("measured   MTVV %.4f m/s^2\n", s.measured_mtvv_mps2);
        else if (drive.has_acc_column)
            std::printf("measured   no MTVV: never a full 1 s of valid accelerometer readings\n");
    } else {
        std::printf("metric     rcl: peak RCL at most %g dB\n", c.calibration.limit_db);
        std::printf("predicted  worst RCL %.2f dB, %.1f s over %g dB\n", s.worst_predicted_rcl_db,
                    s.seconds_predicted_over_limit, c.calibration.limit_db);
    }
    if (c.calibration.metric == ComfortMetric::rcl) {
        if (std::isfinite(s.worst_measured_rcl_db))
            std::printf("measured   worst RCL %.2f dB\n", s.worst_measured_rcl_db);
        else if (s.worst_measured_rms_mps2 == 0.0)
            std::printf("measured   worst RMS 0 m/s^2: the accelerometer read 0 throughout (no RCL in dB)\n");
        else if (drive.has_acc_column)
            std::printf("measured   no RCL: never a full 1 s of valid accelerometer readings\n");
    }
    std::printf("look-ahead limit not ready for %.1f s (%.1f s of them moving)\n", s.seconds_limit_not_ready,
                s.seconds_limit_not_ready_moving);
    std::printf("work       %llu model steps, at most %u in a tick, %llu windows searched, %llu overruns\n",
                static_cast<unsigned long long>(s.total_steps), s.max_steps_per_tick,
                static_cast<unsigned long long>(s.windows_searched),
                static_cast<unsigned long long>(s.overruns));
    std::printf("speed      %.1f s of driving in %.3f s: real-time factor %.0f\n", s.duration_s, s.wall_s,
                s.realtime_factor);
    if (!s.events.empty())
        std::printf("events     t_s       x_m  speed_kmh  limit_kmh  kind         reason\n");
    for (const ReplayEvent& e : s.events)
        std::printf("       %8.2f  %8.1f  %9.1f  %9s  %-11s  %s\n", e.t_s, e.x_m, e.speed_kmh,
                    std::isfinite(e.limit_kmh)
                        ? text::format_rounded(e.limit_kmh, 1, true).c_str()  // never above the limit
                        : "-",
                    e.kind.c_str(), e.reason.c_str());
}

}  // namespace

int replay_command(const std::vector<std::string>& args) {
    const auto table = replay_options();
    const ParsedOptions options = parse_options("replay", table, args);
    if (options.has("help")) {
        std::printf(
            "usage: halftruck replay --road-file ROUTE --drive DRIVE.csv|--can-log LOG [options]\n\n"
            "Runs the comfort monitor's controller loop over a recorded drive, as the ECU does, as fast as "
            "it can.\n"
            "--metric iso2631 judges comfort by ISO 2631-1's MTVV instead of the RCL: the look-ahead "
            "searches each window for the speed whose largest 1 s running RMS of the Wk-weighted "
            "acceleration is at most --limit-mps2 A (default 0.315 m/s^2), and the accelerometer warns "
            "above A; the twin's and the accelerometer's weighted RMS go to the log, the JSON and the "
            "summary. It needs --rate-hz 1000 (the weighting runs at the model's 1 ms step on both).\n\n%s",
            options_help(table).c_str());
        return 0;
    }
    ReplayConfig config;
    config.features = features_from(options);
    config.params = params_from(options);
    if (const auto scalar = options.value("scalar")) config.scalar = parse_scalar(*scalar);
    check_params_fit(config.params, config.features, config.scalar, options);
    const auto road_file = options.value("road-file");
    if (!road_file) throw InputError("replay: --road-file ROUTE is required (a .csv profile or a .crg)");
    if (!options.has("drive") && !options.has("can-log"))
        throw InputError("replay: --drive DRIVE.csv or --can-log LOG is required");
    config.calibration = calibration_for_rate(options.number("rate-hz").value_or(1000.0));
    config.calibration.has_accelerometer = false;
    {
        RideRunConfig metric;
        metric_from(options, metric);
        config.calibration.metric = metric.metric;
        config.calibration.limit_mps2 = metric.limit_mps2;
        config.calibration.measured_iso_on_mps2 = metric.limit_mps2;
        // The hysteresis: the RCL's 1 dB below the threshold, as a ratio (0.035 at 0.315 m/s^2).
        config.calibration.measured_iso_hysteresis_mps2 =
            metric.limit_mps2 * (1.0 - std::pow(10.0, -1.0 / 20.0));
        if (metric.metric == ComfortMetric::iso2631 &&
            config.calibration.tick_period_s != config.calibration.model_dt_s)
            throw InputError(
                "replay: --metric iso2631 needs --rate-hz 1000: the Wk weighting runs at the model's "
                "1 ms step on the twin and the accelerometer alike");
    }
    if (const auto search = options.value("search")) {
        if (*search != "band" && *search != "full")
            throw InputError("replay: --search " + text::quote(*search) + ": expected band or full");
        config.calibration.search_speed_band = *search == "band";
    }
    if (const auto budget = options.number("budget-steps")) {
        // The twin needs the tick's steps, the search at least one more.
        const double least = config.calibration.tick_period_s / config.calibration.model_dt_s + 1.0;
        if (!(*budget >= least) || *budget > 1e6 || *budget != std::floor(*budget))
            throw InputError("replay: --budget-steps " + text::format_number(*budget) +
                             ": expected a whole number of steps from " + text::format_number(least) +
                             " (the tick's twin steps and one) to 1000000");
        config.calibration.budget_steps_per_tick = static_cast<std::uint32_t>(*budget);
    }
    if (const auto refine = options.number("refine-steps")) {
        if (!(*refine >= 0.0) || *refine > 1e6 || *refine != std::floor(*refine))
            throw InputError("replay: --refine-steps " + text::format_number(*refine) +
                             ": expected a whole number of steps from 0 to 1000000");
        config.calibration.refine_steps_per_tick = static_cast<std::uint32_t>(*refine);
    }
    if (const auto start = options.number("run-start-steps")) {
        const double most = config.calibration.budget_steps_per_tick;
        if (!(*start >= 0.0) || *start > most || *start != std::floor(*start))
            throw InputError("replay: --run-start-steps " + text::format_number(*start) +
                             ": expected a whole number of steps from 0 to the budget, " +
                             text::format_number(most));
        config.calibration.search_run_start_steps = static_cast<std::uint32_t>(*start);
    }
    if (const auto dt = options.number("search-dt")) {
        MonitorCalibration tried = config.calibration;
        tried.search_dt_s = *dt;
        // The step's own checks; any other field is the monitor's set-up's to name.
        const char* refused = check_calibration(tried).field;
        if (refused != nullptr && (std::string(refused) == "search_dt_s" || std::string(refused) == "metric"))
            throw InputError(
                "replay: --search-dt " + text::format_number(*dt) + ": expected a step of at most " +
                text::format_number(kMaxSearchDtS) + " s that divides the twin's RMS block of " +
                text::format_number(config.calibration.rms_block_samples * config.calibration.model_dt_s) +
                " s into whole steps" +
                (config.calibration.metric == ComfortMetric::iso2631
                     ? ", and below " + text::format_number(500.0 / kWeightingWk.f2_hz) +
                           " ms for --metric iso2631 (the Wk band's edge below the search's Nyquist "
                           "frequency)"
                     : ""));
        config.calibration.search_dt_s = *dt;
    }
    for (const std::string& late : options.values("late-tick"))
        config.late_ticks.push_back(parse_late_tick(late));
    const double spacing = positive_or(options, "route-spacing-m", 0.05);

    const RoadFile road = read_road_file(*road_file, road_file_options_from(options));
    const RouteTable route = RouteTable::from_profile(road.profile, *road_file, spacing);
    const auto [drive, drive_name] = read_drive_input(options);
    const std::optional<std::string> drive_file = drive_name;
    check_late_ticks_inside(options.values("late-tick"), drive);
    config.calibration.has_accelerometer = drive.has_acc_column;
    config.calibration.has_load_sensor = drive.has_loads;
    config.send_frames = options.has("can-out");
    if (config.send_frames) check_can_out_times(drive);
    if (const auto plot = options.value("plot")) check_plot_target(*plot);

    // Every output file is created before the run, so a bad path fails before any work.
    std::optional<ReplayLogWriter> log;
    if (const auto out = options.value("out")) log.emplace(*out);
    std::optional<OutputFile> events_file, windows_file;
    if (const auto events = options.value("events")) events_file.emplace(*events);
    if (const auto windows = options.value("windows")) windows_file.emplace(*windows);
    std::optional<OutputFile> can_out;
    if (const auto out = options.value("can-out")) can_out.emplace(*out);
    PlotTrace trace;
    trace.iso = config.calibration.metric == ComfortMetric::iso2631;
    const bool plotting = options.has("plot");
    const ReplaySummary s = run_replay(route, drive, config, [&](const ReplayTick& t) {
        if (log) log->write(t);
        if (plotting) trace.add(t);
    });
    if (log) log->close();
    if (events_file) write_replay_events(*events_file, s.events);
    if (windows_file) write_replay_windows(*windows_file, s.windows);
    if (can_out) write_can_out(*can_out, s, drive);
    if (const auto plot = options.value("plot"))
        draw(trace, *plot, "replay of " + *drive_file + " over " + *road_file, config.calibration);

    if (options.has("json")) {
        JsonObject report;
        report.add("warnings", s.warnings);
        report.add("faults", s.faults);
        report.add("seconds_over_limit", s.seconds_over_limit);
        report.add("seconds_warning", s.seconds_warning);
        report.add("seconds_limit_not_ready", s.seconds_limit_not_ready);
        report.add("seconds_limit_not_ready_moving", s.seconds_limit_not_ready_moving);
        report.add("seconds_predicted_over_limit", s.seconds_predicted_over_limit);
        report.add("metric", comfort_metric_name(config.calibration.metric));
        report.add("accelerometer", drive.has_acc_column);
        if (config.calibration.metric == ComfortMetric::iso2631) {
            report.add("limit_mps2", config.calibration.limit_mps2);
            // The largest Wk-weighted 1 s running RMS: the twin's, the accelerometer's (null: none).
            report.add("predicted_mtvv_mps2", s.predicted_mtvv_mps2);
            report.add("measured_mtvv_mps2", s.measured_mtvv_mps2);
        } else {
            report.add("limit_db", config.calibration.limit_db);
            report.add("worst_predicted_rcl_db", s.worst_predicted_rcl_db);
            // null: no value (JSON has no -inf); the RMS tells zeros (0) from none (null).
            report.add("worst_measured_rcl_db", s.worst_measured_rcl_db);
            report.add("worst_measured_rms_mps2", s.worst_measured_rms_mps2);
        }
        report.add("realtime_factor", s.realtime_factor);
        report.add("duration_s", s.duration_s);
        report.add("wall_s", s.wall_s);
        report.add("distance_m", s.distance_m);
        report.add("ticks", s.ticks);
        report.add("rate_hz", 1.0 / config.calibration.tick_period_s);
        report.add("total_steps", s.total_steps);
        report.add("max_steps_per_tick", static_cast<std::uint64_t>(s.max_steps_per_tick));
        report.add("budget_steps_per_tick",
                   static_cast<std::uint64_t>(config.calibration.budget_steps_per_tick));
        report.add("windows_searched", s.windows_searched);
        report.add("search", config.calibration.search_speed_band ? "band" : "full");
        report.add("speed_resets", s.speed_resets);
        report.add("refinements", s.refinements);
        report.add("worst_window_steps", s.worst_window_steps);
        report.add("sustained_speed_kmh", s.sustained_speed_kmh);
        report.add("overruns", s.overruns);
        report.add("scalar", scalar_name(config.scalar));
        if (config.scalar == Scalar::fixed_point) report.add("saturations", s.saturations);
        report.add("model", model_name(config.features));
        report.add("route", road.description);
        report.add("route_file", *road_file);
        report.add("drive_file", *drive_file);
        report.add("drive_format", drive.from_can_log() ? "candump" : "csv");
        if (options.has("can-out"))
            report.add("can_frames_sent", static_cast<std::uint64_t>(s.sent_frames.size()));
        if (const auto params = options.value("params")) report.add("params_file", *params);
        report.add("route_samples", static_cast<std::uint64_t>(route.route().count));
        report.add("route_quantum_m", route.route().quantum_m);
        report.add("route_bytes", static_cast<std::uint64_t>(route.bytes()));
        std::vector<JsonObject> events;
        for (const ReplayEvent& e : s.events) events.push_back(event_json(e));
        report.add("events", events);
        std::printf("%s\n", report.str().c_str());
    } else {
        print_text(s, route, road.description, *drive_file, drive, config);
        if (const auto out = options.value("out"))
            std::printf("wrote %s\n", text::printable_line(*out).c_str());
        if (const auto events = options.value("events"))
            std::printf("wrote %s\n", text::printable_line(*events).c_str());
        if (const auto windows = options.value("windows"))
            std::printf("wrote %s\n", text::printable_line(*windows).c_str());
        if (const auto out = options.value("can-out"))
            std::printf("wrote %s: %zu frames\n", text::printable_line(*out).c_str(), s.sent_frames.size());
        if (const auto plot = options.value("plot"))
            std::printf("wrote %s\n", text::printable_line(*plot).c_str());
    }
    return 0;
}

}  // namespace halftruck::host
