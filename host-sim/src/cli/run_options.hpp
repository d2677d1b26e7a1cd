// The options every run-based command shares: the truck, the model and the road.
#pragma once

#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "halftruck/model/model_features.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "ride/ride_run.hpp"
#include "road/host_road.hpp"

namespace halftruck::host {

std::vector<OptionSpec> truck_and_model_options();
// --road and --road-file.
std::vector<OptionSpec> road_options();
// --track-v, --band, --detrend, --envelope-m: how a recorded road file is read.
std::vector<OptionSpec> road_file_option_specs();
RoadFileOptions road_file_options_from(const ParsedOptions& options);

// --model linear|nonlinear (default nonlinear), then each --feature NAME=on|off over it.
ModelFeatures features_from(const ParsedOptions& options);
// "linear", "nonlinear", or "custom" when --feature moved it off both.
std::string model_name(const ModelFeatures& features);
// --truck paper|damped (default paper), then --params FILE over it.
VehicleParams params_from(const ParsedOptions& options);
// Exactly one of --road SPEC and --road-file FILE.
HostRoad road_from(const ParsedOptions& options);

// The table of a command that runs the truck: truck and model, road, road file,
// --dt, --tau, --duration if asked, then the command's own options.
std::vector<OptionSpec> run_command_options(const std::vector<OptionSpec>& own, bool with_duration);
// Truck, model, --dt, --tau, --duration; the speed is left at 0.
RideRunConfig ride_config_from(const ParsedOptions& options);

// --metric rcl|iso2631 and --limit-mps2 A (sweep, limit, map, replay).
std::vector<OptionSpec> metric_options();
// Sets config.metric and config.limit_mps2 from them; InputError on a bad value,
// and on --limit-mps2 without --metric iso2631.
void metric_from(const ParsedOptions& options, RideRunConfig& config);

// InputError unless the model can hold the truck's data in `scalar` (fixed
// point has a finite range per quantity): one line naming the parameter file,
// the line and the value in it, and the coefficient that does not fit.
void check_params_fit(const VehicleParams& params, const ModelFeatures& features, Scalar scalar,
                      const ParsedOptions& options);

// The speeds a command accepts (--speed-kmh, --from-kmh, --to-kmh): a road
// vehicle's, 0 to 300 km/h (docs/simulate.md). Beyond, the tool would simulate
// a truck at 10^9 km/h without a word.
inline constexpr double kMaxPlausibleSpeedKmh = 300.0;

// InputError naming the option and the value given, when it is above that.
void require_plausible_speed(const ParsedOptions& options, const std::string& name);

// Options for commands that sweep speeds (--from-kmh etc.) with their defaults.
double positive_or(const ParsedOptions& options, const std::string& name, double fallback);

// --threads N of the commands that run on several cores: a whole 1 to 1024
// (InputError naming the command and the value otherwise); without it, the
// machine's cores.
unsigned threads_from(const ParsedOptions& options);

}  // namespace halftruck::host
