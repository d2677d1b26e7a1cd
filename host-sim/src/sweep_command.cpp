#include <cmath>
#include <cstdio>
#include <optional>

#include "command_line.hpp"
#include "commands.hpp"
#include "gnuplot_plot.hpp"
#include "halftruck/calibration_range.hpp"
#include "halftruck/ride_comfort.hpp"
#include "host_fixed.hpp"
#include "input_error.hpp"
#include "input_files_json.hpp"
#include "input_text.hpp"
#include "json_object.hpp"
#include "output_file.hpp"
#include "run_options.hpp"
#include "speed_sweep.hpp"

namespace halftruck::host {

namespace {

std::vector<OptionSpec> sweep_options() {
    return run_command_options(
        {
            {"from-kmh", true, false, "A", "first speed, km/h (required)"},
            {"to-kmh", true, false, "B", "last speed, km/h (required)"},
            {"step-kmh", true, false, "S", "speed step, km/h (required)"},
            {"out", true, false, "FILE.csv",
             "write speed_kmh,peak_rcl_db,overall_rcl_db,peak_acc_mps2,comfort_class"},
            {"plot", true, false, "FILE.png|.svg",
             "draw RCL against speed with the 113 dB limit (gnuplot; PNG or SVG by the name)"},
            {"json", false, false, "", "print one JSON object instead of the table"},
            {"help", false, false, "", "show this help"},
        },
        true);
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
    const RideRunConfig config = ride_config_from(options);
    const HostRoad road = road_from(options);
    for (const char* name : {"from-kmh", "to-kmh"}) require_plausible_speed(options, name);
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
    const auto points = run_sweep(road, config, speeds, terminal_progress_bar("sweep"));

    if (csv) {
        csv->print("speed_kmh,peak_rcl_db,overall_rcl_db,peak_acc_mps2,comfort_class\n");
        // No level (-inf dB on a road that never moves the body): an empty cell.
        const auto db = [](double v) {
            char text[32] = "";
            if (std::isfinite(v)) std::snprintf(text, sizeof text, "%.6f", v);
            return std::string(text);
        };
        for (const auto& p : points)
            csv->print("%.6g,%s,%s,%.8g,%s\n", p.speed_kmh, db(p.peak_rcl_db).c_str(),
                       db(p.overall_rcl_db).c_str(), p.peak_acc_mps2, class_of(p.peak_rcl_db).c_str());
        csv->close();
    }
    if (const auto png = options.value("plot")) {
        PlotSpec plot;
        const std::string& file = road.source_name();
        const std::string where = file.empty() ? road.description() : file.substr(file.find_last_of('/') + 1);
        plot.title = "RCL against speed: " + where + ", " + model_name(config.features) + " model";
        plot.x_label = "speed, km/h";
        plot.y_label = "RCL, dB";
        PlotSeries peak{"peak RCL (running RMS)", {}, {}, "linespoints"};
        PlotSeries overall{"overall RCL", {}, {}, "linespoints"};
        for (const auto& p : points) {
            peak.x.push_back(p.speed_kmh);
            peak.y.push_back(p.peak_rcl_db);
            overall.x.push_back(p.speed_kmh);
            overall.y.push_back(p.overall_rcl_db);
        }
        plot.series = {peak, overall};
        plot.horizontal_lines = {kComfortLimitDb};
        plot.horizontal_label = "comfort limit 113 dB";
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
        report.add("points", rows);
        std::printf("%s\n", report.str().c_str());
    } else {
        std::printf("%10s %12s %15s %14s  %s\n", "speed_kmh", "peak_rcl_db", "overall_rcl_db",
                    "peak_acc_mps2", "comfort_class");
        for (const auto& p : points)
            std::printf("%10.6g %12.2f %15.2f %14.4f  %s\n", p.speed_kmh, p.peak_rcl_db, p.overall_rcl_db,
                        p.peak_acc_mps2, class_of(p.peak_rcl_db).c_str());
    }
    return 0;
}

}  // namespace halftruck::host
