// Runs the halftruck binary as a user would and captures what it says.
#pragma once

#include <string>

namespace halftruck::test {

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

}  // namespace halftruck::test
