#include "cli/run_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "cli/input_error.hpp"
#include "halftruck/model/half_truck_model.hpp"
#include "io/input_text.hpp"
#include "io/param_file.hpp"
#include "ride/host_fixed.hpp"
#include "road/road_spec.hpp"

namespace halftruck::host {

std::vector<OptionSpec> truck_and_model_options() {
    return {
        {"model", true, false, "linear|nonlinear", "model variant (default nonlinear, the paper's model)"},
        {"feature", true, true, "NAME=on|off",
         "switch one non-linear feature: large_angle, spring, damper, bump_stop, tire_liftoff"},
        {"truck", true, false, "paper|damped", "built-in truck data (default paper: the paper's Table 2)"},
        {"params", true, false, "FILE", "parameter file (key = value) over the truck's data"},
        {"scalar", true, false, "double|float|fixed", "the scalar the core runs in (default double)"},
    };
}

std::vector<OptionSpec> road_options() {
    return {
        {"road", true, false, "SPEC",
         "flat | half-sine:height=H,length=L[,start=X0] | trapezoid:height=H,length=L[,ramp=R][,start=X0]"},
        {"road-file", true, false, "FILE",
         "recorded road: a .csv profile (distance_m,elevation_m) or an OpenCRG .crg"},
        {"follow-grade", false, false, "",
         "see a recorded road on the grade of its first 8 m and continue its last 8 m's grade for 150 m, "
         "as the monitor sees a window (docs/monitor.md)"},
    };
}

std::vector<OptionSpec> road_file_option_specs() {
    return {
        {"track-v", true, false, "V",
         "OpenCRG: lateral offset of the wheel track, m (default 0: the reference line)"},
        {"band", true, false, "V1:V2", "OpenCRG: take the mean of the long sections from V1 to V2 m instead"},
        {"channel", true, false, "NAME|N",
         "profilometer file (.erd, .txt export): the profile channel, by name or number"},
        {"detrend", false, false, "", "remove the recorded profile's grade (least-squares line)"},
        {"envelope-m", true, false, "L", "average the recorded profile over a tire contact patch of L m"},
    };
}

ModelFeatures features_from(const ParsedOptions& options) {
    ModelFeatures features = ModelFeatures::nonlinear();
    if (const auto model = options.value("model")) {
        if (*model == "linear")
            features = ModelFeatures::linear();
        else if (*model != "nonlinear")
            throw InputError(options.command + ": --model '" + *model +
                             "': expected 'linear' or 'nonlinear'");
    }
    for (const std::string& item : options.values("feature")) {
        const auto eq = item.find('=');
        const std::string name = item.substr(0, eq);
        const std::string state = eq == std::string::npos ? "" : item.substr(eq + 1);
        bool ModelFeatures::*member = nullptr;
        for (const auto& f : kFeatureNames)
            if (name == f.name) member = f.member;
        if (!member)
            throw InputError(options.command + ": --feature '" + item + "': unknown feature '" + name +
                             "' (known: large_angle, spring, damper, bump_stop, tire_liftoff)");
        if (state != "on" && state != "off")
            throw InputError(options.command + ": --feature '" + item + "': expected NAME=on or NAME=off");
        features.*member = state == "on";
    }
    return features;
}

std::string model_name(const ModelFeatures& features) {
    if (features == ModelFeatures::linear()) return "linear";
    if (features == ModelFeatures::nonlinear()) return "nonlinear";
    return "custom";
}

VehicleParams params_from(const ParsedOptions& options) {
    VehicleParams params = paper_truck();
    if (const auto truck = options.value("truck")) {
        if (*truck == "damped")
            params = damped_example_truck();
        else if (*truck != "paper")
            throw InputError(options.command + ": --truck '" + *truck + "': expected 'paper' or 'damped'");
    }
    if (const auto path = options.value("params")) params = read_param_file(*path, params);
    return params;
}

HostRoad road_from(const ParsedOptions& options) {
    const auto spec = options.value("road");
    const auto file = options.value("road-file");
    if (spec && file) throw InputError(options.command + ": give either --road or --road-file, not both");
    RoadFileOptions file_options = road_file_options_from(options);
    file_options.follow_grade = options.has("follow-grade");
    if (!file && (file_options.track_v_m || file_options.band_v_m || file_options.detrend ||
                  file_options.envelope_m || file_options.follow_grade || file_options.channel))
        throw InputError(
            options.command +
            ": --track-v, --band, --channel, --detrend, --envelope-m and --follow-grade need --road-file");
    if (spec) return HostRoad::from_spec(parse_road_spec(*spec));
    if (file) return HostRoad::from_file(*file, file_options);
    throw InputError(options.command + ": no road: give --road SPEC or --road-file FILE.csv");
}

RoadFileOptions road_file_options_from(const ParsedOptions& options) {
    RoadFileOptions file_options;
    file_options.track_v_m = options.number("track-v");
    if (const auto band = options.value("band")) file_options.band_v_m = parse_band(*band);
    file_options.channel = options.value("channel");
    file_options.detrend = options.has("detrend");
    file_options.envelope_m = options.number("envelope-m");
    return file_options;
}

std::vector<OptionSpec> run_command_options(const std::vector<OptionSpec>& own, bool with_duration) {
    std::vector<OptionSpec> table = truck_and_model_options();
    for (auto& o : road_options()) table.push_back(o);
    for (auto& o : road_file_option_specs()) table.push_back(o);
    table.push_back({"dt", true, false, "S", "integration step, s (default 0.001)"});
    table.push_back(
        {"tau", true, false, "S", "running-RMS window for the RCL and the ISO 2631-1 MTVV, s (default 1)"});
    if (with_duration)
        table.push_back({"duration", true, false, "S",
                         "run time, s (default: until the rear axle has left the road's feature, + 3 s)"});
    table.insert(table.end(), own.begin(), own.end());
    return table;
}

std::vector<OptionSpec> metric_options() {
    return {
        {"metric", true, false, "rcl|iso2631",
         "judge by the peak RCL (113 dB) or by ISO 2631-1's MTVV of the Wk-weighted acceleration (default "
         "rcl)"},
        {"limit-mps2", true, false, "A", "with --metric iso2631: the MTVV limit, m/s^2 (default 0.315)"},
    };
}

void metric_from(const ParsedOptions& options, RideRunConfig& config) {
    if (const auto metric = options.value("metric")) {
        if (*metric == "rcl")
            config.metric = ComfortMetric::rcl;
        else if (*metric == "iso2631")
            config.metric = ComfortMetric::iso2631;
        else
            throw InputError(options.command + ": --metric " + text::quote(*metric) +
                             ": expected 'rcl' or 'iso2631'");
    }
    if (const auto limit = options.number("limit-mps2")) {
        if (config.metric != ComfortMetric::iso2631)
            throw InputError(options.command + ": --limit-mps2 is the limit of --metric iso2631");
        if (!std::isfinite(*limit) || !(*limit > 0.0))
            throw InputError(options.command + ": --limit-mps2 " + *options.value("limit-mps2") +
                             ": must be finite and greater than zero");
        if (*limit > 100.0)  // a map's image and a monitor's calibration hold at most this
            throw InputError(options.command + ": --limit-mps2 " + *options.value("limit-mps2") +
                             ": must be at most 100 m/s^2 (about 10 g)");
        config.limit_mps2 = *limit;
    }
}

RideRunConfig ride_config_from(const ParsedOptions& options) {
    RideRunConfig config;
    config.features = features_from(options);
    config.params = params_from(options);
    if (const auto dt = options.number("dt")) config.dt_s = *dt;
    if (const auto tau = options.number("tau")) config.tau_s = *tau;
    if (const auto scalar = options.value("scalar")) config.scalar = parse_scalar(*scalar);
    if (const auto duration = options.number("duration")) {
        if (!(*duration > 0.0))
            throw InputError(options.command + ": --duration " + *options.value("duration") +
                             ": must be > 0");
        config.duration_s = *duration;
    }
    check_params_fit(config.params, config.features, config.scalar, options);
    return config;
}

void check_params_fit(const VehicleParams& params, const ModelFeatures& features, Scalar scalar,
                      const ParsedOptions& options) {
    // Only fixed point has ranges that real data can leave; check_params (every
    // scalar) is the reader's and the run's.
    if (scalar != Scalar::fixed_point || !check_params(params).ok()) return;
    HalfTruckModel<HostFixed> model;
    const ParamCheck check = model.initialize(params, features);
    if (check.status != ParamStatus::outside_scalar_range) return;
    const auto path = options.value("params");
    const std::string truck = options.value("truck").value_or("paper");
    char folded[32];
    std::snprintf(folded, sizeof folded, "%.6g", check.value);
    throw InputError(
        param_origin(params, check.key, path ? &*path : nullptr, truck) +
        ": outside the range of --scalar fixed (folded per mass into the model's " + folded +
        ", beyond its fixed-point format: docs/fixed-point.md); --scalar float or double runs it");
}

void require_plausible_speed(const ParsedOptions& options, const std::string& name) {
    const auto v = options.number(name);
    if (!v || !(*v > kMaxPlausibleSpeedKmh)) return;  // NaN and negatives: each command's own message
    throw InputError(options.command + ": --" + name + " " + *options.value(name) +
                     ": beyond the plausible speed range of a road vehicle, 0 to " +
                     text::format_number(kMaxPlausibleSpeedKmh) + " km/h (docs/simulate.md)");
}

double positive_or(const ParsedOptions& options, const std::string& name, double fallback) {
    const auto v = options.number(name);
    if (!v) return fallback;
    if (!(*v > 0.0))
        throw InputError(options.command + ": --" + name + " " + *options.value(name) +
                         ": must be greater than zero");
    return *v;
}

unsigned threads_from(const ParsedOptions& options) {
    const auto threads = options.number("threads");
    if (!threads) return std::max(1u, std::thread::hardware_concurrency());
    if (!(*threads >= 1.0 && *threads <= 1024.0) || std::floor(*threads) != *threads)
        throw InputError(options.command + ": --threads " + *options.value("threads") +
                         ": expected a whole 1 to 1024");
    return static_cast<unsigned>(*threads);
}

}  // namespace halftruck::host
