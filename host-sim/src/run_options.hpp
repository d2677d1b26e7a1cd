// The options every run-based command shares: the truck, the model and the road.
#pragma once

#include <string>
#include <vector>

#include "command_line.hpp"
#include "halftruck/model_features.hpp"
#include "halftruck/vehicle_params.hpp"
#include "host_road.hpp"
#include "ride_run.hpp"

namespace halftruck::host {

std::vector<OptionSpec> truck_and_model_options();
std::vector<OptionSpec> road_options();

// --model linear|nonlinear (default nonlinear), then each --feature NAME=on|off over it.
ModelFeatures features_from(const ParsedOptions& options);
// "linear", "nonlinear", or "custom" when --feature moved it off both.
std::string model_name(const ModelFeatures& features);
// --truck paper|damped (default paper), then --params FILE over it.
VehicleParams params_from(const ParsedOptions& options);
// Exactly one of --road SPEC and --road-file FILE.
HostRoad road_from(const ParsedOptions& options);

// --dt and --tau (and --duration when the table has it).
std::vector<OptionSpec> step_options();
// Truck, model, --dt, --tau, --duration; the speed is left at 0.
RideRunConfig ride_config_from(const ParsedOptions& options);

// Options for commands that sweep speeds (--from-kmh etc.) with their defaults.
double positive_or(const ParsedOptions& options, const std::string& name, double fallback);

}  // namespace halftruck::host
