#include <cmath>
#include <cstdio>
#include <optional>

#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "cli/input_error.hpp"
#include "cli/run_options.hpp"
#include "halftruck/comfort/ride_comfort.hpp"
#include "halftruck/comfort/whole_body_vibration.hpp"
#include "io/input_files_json.hpp"
#include "io/json_object.hpp"
#include "io/utf8_text.hpp"
#include "ride/ride_csv_writer.hpp"
#include "ride/ride_run.hpp"
#include "ride/ride_summary.hpp"

namespace halftruck::host {

namespace {

std::vector<OptionSpec> simulate_options() {
    return run_command_options(
        {
            {"speed-kmh", true, false, "V", "constant speed, km/h (required)"},
            {"out", true, false, "FILE.csv", "write one row per step"},
            {"json", false, false, "", "print one JSON object instead of the text summary"},
            {"help", false, false, "", "show this help"},
        },
        true);
}

JsonObject features_json(const ModelFeatures& f) {
    JsonObject o;
    for (const auto& name : kFeatureNames) o.add(name.name, f.*(name.member));
    return o;
}

JsonObject axle_json(const AxleSummary& a, double dt_s) {
    JsonObject o;
    o.add("liftoff_s", static_cast<double>(a.liftoff_samples) * dt_s);
    o.add("bump_stop_s", static_cast<double>(a.bump_stop_samples) * dt_s);
    o.add("peak_compression_m", a.peak_travel_m);
    o.add("peak_extension_m", a.peak_rebound_m);
    o.add("peak_tire_force_n", a.peak_tire_force_n);
    o.add("min_tire_force_n", a.min_tire_force_n);
    return o;
}

JsonObject road_json(const HostRoad& road) {
    JsonObject o;
    o.add("kind", road.kind_name());
    o.add("description", road.description());
    if (road.spec().kind != RoadKind::flat && road.kind_name() != std::string("profile")) {
        o.add("height_m", road.spec().height_m);
        o.add("length_m", road.spec().length_m);
        if (road.spec().kind == RoadKind::trapezoid) o.add("ramp_m", road.spec().ramp_m);
        o.add("start_m", road.spec().start_m);
    }
    if (!road.source_name().empty()) {
        o.add("file", road.source_name());
        o.add("samples", static_cast<std::uint64_t>(road.profile().distance_m.size()));
    }
    return o;
}

// ISO 2631-1's measures (null where the step cannot carry the weighting).
JsonObject iso_json(const IsoSample& iso) {
    JsonObject o;
    o.add("weighting", "Wk");
    o.add("aw_mps2", iso.aw_mps2);
    o.add("mtvv_mps2", iso.mtvv_mps2);
    o.add("vdv_mps175", iso.vdv_mps175);
    o.add("crest_factor", iso.crest_factor);
    if (std::isfinite(iso.aw_mps2))
        o.add("comfort_reaction", comfort_reaction_name(comfort_reaction_of(iso.aw_mps2)));
    else
        o.add_null("comfort_reaction");
    return o;
}

void print_text(const RideRunConfig& config, const HostRoad& road, const RideRunInfo& info,
                const RideSummary& s) {
    std::printf("model      %s (%s)\n", model_name(config.features).c_str(), scalar_name(config.scalar));
    std::printf("road       %s\n", road.description().c_str());
    std::printf("speed      %g km/h, dt %g s, %g s, %llu steps\n", config.speed_kmh, config.dt_s,
                info.duration_s, static_cast<unsigned long long>(info.steps));
    std::printf("peak comfort-point acceleration  %.4f m/s^2 at t = %.3f s\n", s.peak_acc_mps2,
                s.peak_acc_time_s);
    std::printf("peak RCL (%g s running RMS)       %.2f dB: %s (limit %g dB)\n", config.tau_s, s.peak_rcl_db,
                comfort_class_name(comfort_class_of_db(s.peak_rcl_db)), kComfortLimitDb);
    std::printf("overall RCL                      %.2f dB\n", s.overall_rcl_db);
    if (std::isfinite(s.iso.aw_mps2)) {
        std::printf("ISO 2631-1 Wk aw                 %.4f m/s^2: %s\n", s.iso.aw_mps2,
                    comfort_reaction_name(comfort_reaction_of(s.iso.aw_mps2)));
        std::printf("ISO 2631-1 MTVV / VDV            %.4f m/s^2 / %.4f m/s^1.75, crest factor %.2f\n",
                    s.iso.mtvv_mps2, s.iso.vdv_mps175, s.iso.crest_factor);
    } else {
        std::printf("ISO 2631-1                       none: %s\n",
                    iso_unavailable_reason(config.dt_s).c_str());
    }
    std::printf("peak body bounce                 %.5f m\n", s.peak_z_m);
    std::printf("peak body pitch                  %.5f rad\n", s.peak_theta_rad);
    // The axles' own displacement (zf_m, zr_m), and apart from it the suspension's
    // compression from static (the CSV's travel_*_m, the JSON's peak_compression_m).
    std::printf("peak axle bounce front / rear    %.5f / %.5f m\n", s.peak_zf_m, s.peak_zr_m);
    std::printf("peak compression front / rear    %.5f / %.5f m (suspension, from static)\n",
                s.front.peak_travel_m, s.rear.peak_travel_m);
    std::printf("wheel off the road front / rear  %.3f / %.3f s\n",
                static_cast<double>(s.front.liftoff_samples) * config.dt_s,
                static_cast<double>(s.rear.liftoff_samples) * config.dt_s);
    std::printf("bump stop pressed front / rear   %.3f / %.3f s\n",
                static_cast<double>(s.front.bump_stop_samples) * config.dt_s,
                static_cast<double>(s.rear.bump_stop_samples) * config.dt_s);
    if (config.scalar == Scalar::fixed_point)
        std::printf("fixed-point saturations          %llu%s\n",
                    static_cast<unsigned long long>(info.saturations),
                    info.saturations ? " (results clipped at a format's range: not to be trusted)" : "");
}

}  // namespace

int simulate_command(const std::vector<std::string>& args) {
    const auto table = simulate_options();
    const ParsedOptions options = parse_options("simulate", table, args);
    if (options.has("help")) {
        std::printf(
            "usage: halftruck simulate [options]\n\nRuns the half truck at constant speed over one "
            "road.\n\n%s",
            options_help(table).c_str());
        return 0;
    }
    RideRunConfig config = ride_config_from(options);
    const HostRoad road = road_from(options);
    const auto speed = options.number("speed-kmh");
    if (!speed) throw InputError("simulate: --speed-kmh is required");
    require_plausible_speed(options, "speed-kmh");
    config.speed_kmh = *speed;
    plan_ride(road, config);  // every input error before any file is created

    std::optional<RideCsvWriter> csv;
    if (const auto out = options.value("out")) csv.emplace(*out);
    RideSummary summary;
    const RideRunInfo info = run_ride(road, config, [&](const RideSample& sample) {
        summary.add(sample);
        if (csv) csv->write(sample);
    });
    if (csv) csv->close();

    if (options.has("json")) {
        JsonObject report;
        report.add("model", model_name(config.features));
        report.add("scalar", scalar_name(config.scalar));
        if (config.scalar == Scalar::fixed_point) report.add("saturations", info.saturations);
        report.add("features", features_json(config.features));
        report.add("road", road_json(road));
        add_input_files(report, options);
        report.add("speed_kmh", config.speed_kmh);
        report.add("dt_s", config.dt_s);
        report.add("duration_s", info.duration_s);
        report.add("steps", info.steps);
        report.add("peak_acc_mps2", summary.peak_acc_mps2);
        report.add("peak_acc_time_s", summary.peak_acc_time_s);
        report.add("peak_z_m", summary.peak_z_m);
        report.add("peak_theta_rad", summary.peak_theta_rad);
        report.add("peak_zf_m", summary.peak_zf_m);
        report.add("peak_zr_m", summary.peak_zr_m);
        report.add("tau_s", config.tau_s);
        report.add("peak_rcl_db", summary.peak_rcl_db);
        report.add("overall_rcl_db", summary.overall_rcl_db);
        report.add("comfort_class", comfort_class_name(comfort_class_of_db(summary.peak_rcl_db)));
        report.add("comfortable", summary.peak_rcl_db <= kComfortLimitDb);
        report.add("iso2631", iso_json(summary.iso));
        report.add("front_axle", axle_json(summary.front, config.dt_s));
        report.add("rear_axle", axle_json(summary.rear, config.dt_s));
        if (const auto out = options.value("out")) report.add("out", *out);
        std::printf("%s\n", report.str().c_str());
    } else {
        print_text(config, road, info, summary);
        if (const auto out = options.value("out"))
            std::printf("wrote %s\n", text::printable_line(*out).c_str());
    }
    return 0;
}

}  // namespace halftruck::host
