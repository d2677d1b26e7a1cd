#include "io/input_files_json.hpp"

namespace halftruck::host {

void add_input_files(JsonObject& report, const ParsedOptions& options) {
    if (const auto road = options.value("road-file")) report.add("road_file", *road);
    if (const auto params = options.value("params")) report.add("params_file", *params);
}

}  // namespace halftruck::host
