// The input files of a run, each by its whole name in a field of its own, for
// the commands' --json (descriptions are for people and may say more).
#pragma once

#include "cli/command_line.hpp"
#include "io/json_object.hpp"

namespace halftruck::host {

// "road_file" for --road-file, "params_file" for --params, when given.
void add_input_files(JsonObject& report, const ParsedOptions& options);

}  // namespace halftruck::host
