// Runs the halftruck binary as a user would and captures what it says.
#pragma once

#include <string>
#include <vector>

namespace halftruck::test {

// The tests' usual road and truck: a 6 cm half-sine hump 10 m long, the damped truck.
inline constexpr const char* kDampedHump = "--road half-sine:height=0.06,length=10 --truck damped";

struct CliResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

// `args` is appended to the binary's path as shell words (quote as needed).
CliResult run_halftruck(const std::string& args);
// Any command line (shell words), run from the repository's top directory.
CliResult run_in_source_dir(const std::string& command_line);

// A fresh scratch directory for this test binary's files.
std::string scratch_dir();

std::string read_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);

// The number after "key": in a JSON text; NaN when absent.
double json_number(const std::string& json, const std::string& key);
// The string after "key": in a JSON text (no escapes); empty when absent.
std::string json_string(const std::string& json, const std::string& key);

// `text` as one POSIX shell word, whatever it holds.
std::string shell_word(const std::string& text);
bool path_exists(const std::string& path);
// An empty directory `name` under scratch_dir(), whatever was there before.
std::string fresh_dir(const std::string& name);
// The rows of a CSV profile (distance_m first) from from_m to to_m, as a CSV file.
void cut_profile(const std::string& profile_csv, double from_m, double to_m, const std::string& out);
// A CSV file's rows after its header, as cells.
std::vector<std::vector<std::string>> csv_rows(const std::string& path);

// The map tests' route, composed once per test binary: two obstacles (6 cm x
// 10 m at 50 m, 8 cm x 3.5 m at 155 m) between level road, 215 m at 5 cm.
const std::string& obstacle_route_csv();
// `halftruck map` of that route with the damped truck, then `extra`.
std::string map_of(const std::string& extra);

}  // namespace halftruck::test
