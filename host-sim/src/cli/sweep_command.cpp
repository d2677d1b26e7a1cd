#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "cli/input_error.hpp"
#include "cli/run_options.hpp"
#include "halftruck/comfort/ride_comfort.hpp"
#include "halftruck/comfort/whole_body_vibration.hpp"
#include "halftruck/monitor/calibration_range.hpp"
#include "io/input_files_json.hpp"
#include "io/input_text.hpp"
#include "io/json_object.hpp"
#include "io/output_file.hpp"
#include "plot/gnuplot_plot.hpp"
#include "ride/host_fixed.hpp"
#include "ride/speed_sweep.hpp"

namespace halftruck::host {

namespace {

std::vector<OptionSpec> sweep_options() {
    std::vector<OptionSpec> own = metric_options();
    const std::vector<OptionSpec> rest = {
        {"from-kmh", true, false, "A", "first speed, km/h (required)"},
        {"to-kmh", true, false, "B", "last speed, km/h (required)"},
        {"step-kmh", true, false, "S", "speed step, km/h (required)"},
        {"out", true, false, "FILE.csv",
         "write speed_kmh,peak_rcl_db,overall_rcl_db,peak_acc_mps2,comfort_class,mtvv_mps2,aw_mps2,"
         "vdv_mps175,comfort_reaction"},
        {"plot", true, false, "FILE.png|.svg",
         "draw the RCL and ISO 2631-1's MTVV and aw (as levels) against speed with both limits (gnuplot; PNG "
         "or SVG by the name)"},
        {"json", false, false, "", "print one JSON object instead of the table"},
        {"threads", true, false, "N", "threads running the speeds (default: the machine's cores)"},
        {"help", false, false, "", "show this help"},
    };
    own.insert(own.end(), rest.begin(), rest.end());
    return run_command_options(own, true);
}

std::string reaction_of(double aw_mps2) {
    return std::isfinite(aw_mps2) ? comfort_reaction_name(comfort_reaction_of(aw_mps2)) : "";
}

// A value to 6 decimals, or an empty cell where it does not exist.
std::string cell(double v, const char* format) {
    char text[32] = "";
    if (std::isfinite(v)) std::snprintf(text, sizeof text, format, v);
    return std::string(text);
}

double required(const ParsedOptions& options, const char* name) {
    const auto v = options.number(name);
    if (!v) throw InputError(std::string("sweep: --") + name + " is required");
    return *v;
}

std::string class_of(double rcl_db) {
    return comfort_class_name(comfort_class_of_db(rcl_db));
}

}  // namespace

int sweep_command(const std::vector<std::string>& args) {
    const auto table = sweep_options();
    const ParsedOptions options = parse_options("sweep", table, args);
    if (options.has("help")) {
        std::printf(
            "usage: halftruck sweep [options]\n\nPeak and overall RCL at each speed of a range.\n\n%s",
            options_help(table).c_str());
        return 0;
    }
    RideRunConfig config = ride_config_from(options);
    metric_from(options, config);
    const bool iso = config.metric == ComfortMetric::iso2631;
    const HostRoad road = road_from(options);
    for (const char* name : {"from-kmh", "to-kmh"}) require_plausible_speed(options, name);
    const unsigned threads = threads_from(options);
    const auto speeds = sweep_speeds(required(options, "from-kmh"), required(options, "to-kmh"),
                                     required(options, "step-kmh"));
    if (config.scalar == Scalar::fixed_point) {
        const double to_kmh = required(options, "to-kmh");
        if (!holds_speed_kmh<HostFixed>(to_kmh) || !holds_speed_kmh<HostFixed>(speeds.back()))
            throw InputError("--to-kmh " + text::format_number(to_kmh) + ": " + fixed_point_speed_range());
    }
    // Every input error before any file is created or any run is made.
    plan_sweep(road, config, speeds);
    if (const auto png = options.value("plot")) check_plot_target(*png);
    std::optional<OutputFile> csv;
    if (const auto out = options.value("out")) csv.emplace(*out);
    const auto points = run_sweep(road, config, speeds, terminal_progress_bar("sweep"), threads);

    if (csv) {
        csv->print(
            "speed_kmh,peak_rcl_db,overall_rcl_db,peak_acc_mps2,comfort_class,mtvv_mps2,aw_mps2,vdv_mps175,"
            "comfort_reaction\n");
        // No level (-inf dB on a road that never moves the body): an empty cell.
        const auto db = [](double v) {
            char text[32] = "";
            if (std::isfinite(v)) std::snprintf(text, sizeof text, "%.6f", v);
            return std::string(text);
        };
        for (const auto& p : points)
            csv->print("%.6g,%s,%s,%.8g,%s,%s,%s,%s,%s\n", p.speed_kmh, db(p.peak_rcl_db).c_str(),
                       db(p.overall_rcl_db).c_str(), p.peak_acc_mps2, class_of(p.peak_rcl_db).c_str(),
                       cell(p.iso.mtvv_mps2, "%.8g").c_str(), cell(p.iso.aw_mps2, "%.8g").c_str(),
                       cell(p.iso.vdv_mps175, "%.8g").c_str(), reaction_of(p.iso.aw_mps2).c_str());
        csv->close();
    }
    if (const auto png = options.value("plot")) {
        PlotSpec plot;
        const std::string& file = road.source_name();
        const std::string where = file.empty() ? road.description() : file.substr(file.find_last_of('/') + 1);
        plot.title =
            "RCL and ISO 2631-1 against speed: " + where + ", " + model_name(config.features) + " model";
        plot.x_label = "speed, km/h";
        plot.y_label = "level, dB re 1e-6 m/s^2";
        PlotSeries peak{"peak RCL (running RMS)", {}, {}, "linespoints"};
        PlotSeries overall{"overall RCL", {}, {}, "linespoints"};
        PlotSeries mtvv{"ISO 2631-1 MTVV (Wk, 1 s running RMS)", {}, {}, "linespoints"};
        PlotSeries aw{"ISO 2631-1 aw (Wk, overall)", {}, {}, "linespoints"};
        const auto level = [](double rms) { return 20.0 * std::log10(rms / kReferenceAccMps2); };
        for (const auto& p : points) {
            peak.x.push_back(p.speed_kmh);
            peak.y.push_back(p.peak_rcl_db);
            overall.x.push_back(p.speed_kmh);
            overall.y.push_back(p.overall_rcl_db);
            if (std::isfinite(p.iso.mtvv_mps2) && p.iso.mtvv_mps2 > 0.0) {
                mtvv.x.push_back(p.speed_kmh);
                mtvv.y.push_back(level(p.iso.mtvv_mps2));
                aw.x.push_back(p.speed_kmh);
                aw.y.push_back(level(p.iso.aw_mps2));
            }
        }
        plot.series = {peak, overall};
        if (!mtvv.x.empty()) plot.series.push_back(mtvv), plot.series.push_back(aw);
        plot.horizontal_lines = {kComfortLimitDb, level(config.limit_mps2)};
        char label[96];
        std::snprintf(label, sizeof label, "limits: RCL 113 dB; MTVV %g m/s^2 (%.1f dB)", config.limit_mps2,
                      level(config.limit_mps2));
        plot.horizontal_label = label;
        write_plot(plot, *png);
    }
    if (options.has("json")) {
        std::vector<JsonObject> rows;
        for (const auto& p : points) {
            JsonObject row;
            row.add("speed_kmh", p.speed_kmh)
                .add("peak_rcl_db", p.peak_rcl_db)
                .add("overall_rcl_db", p.overall_rcl_db)
                .add("peak_acc_mps2", p.peak_acc_mps2)
                .add("comfort_class", class_of(p.peak_rcl_db));
            // ISO 2631-1's measures beside the RCL's, flat in the point as simulate's iso2631 object.
            row.add("mtvv_mps2", p.iso.mtvv_mps2)
                .add("aw_mps2", p.iso.aw_mps2)
                .add("vdv_mps175", p.iso.vdv_mps175)
                .add("crest_factor", p.iso.crest_factor);
            if (std::isfinite(p.iso.aw_mps2))
                row.add("comfort_reaction", reaction_of(p.iso.aw_mps2));
            else
                row.add_null("comfort_reaction");
            row.add("comfortable",
                    iso ? p.iso.mtvv_mps2 <= config.limit_mps2 : p.peak_rcl_db <= kComfortLimitDb);
            rows.push_back(row);
        }
        JsonObject report;
        report.add("model", model_name(config.features));
        report.add("scalar", scalar_name(config.scalar));
        if (config.scalar == Scalar::fixed_point) {
            std::uint64_t saturations = 0;
            for (const auto& p : points) saturations += p.saturations;
            report.add("saturations", saturations);
        }
        report.add("road", road.description());
        add_input_files(report, options);
        report.add("tau_s", config.tau_s);
        report.add("dt_s", config.dt_s);
        report.add("metric", comfort_metric_name(config.metric));
        if (iso)
            report.add("limit_mps2", config.limit_mps2);
        else
            report.add("limit_db", kComfortLimitDb);
        report.add("points", rows);
        std::printf("%s\n", report.str().c_str());
    } else {
        // The metric's own verdict last: the RCL's class, or the ISO 2631-1 comfort reaction.
        std::printf("%10s %12s %15s %14s %10s %8s  %s\n", "speed_kmh", "peak_rcl_db", "overall_rcl_db",
                    "peak_acc_mps2", "mtvv_mps2", "aw_mps2", iso ? "comfort_reaction" : "comfort_class");
        for (const auto& p : points)
            std::printf("%10.6g %12.2f %15.2f %14.4f %10s %8s  %s\n", p.speed_kmh, p.peak_rcl_db,
                        p.overall_rcl_db, p.peak_acc_mps2, cell(p.iso.mtvv_mps2, "%.4f").c_str(),
                        cell(p.iso.aw_mps2, "%.4f").c_str(),
                        iso ? reaction_of(p.iso.aw_mps2).c_str() : class_of(p.peak_rcl_db).c_str());
    }
    return 0;
}

}  // namespace halftruck::host
