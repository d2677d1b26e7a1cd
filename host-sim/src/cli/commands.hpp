// The tool's sub-commands. Each takes the words after its name and returns the
// process's exit status; bad input is an InputError, caught in main().
#pragma once

#include <string>
#include <vector>

namespace halftruck::host {

int simulate_command(const std::vector<std::string>& args);
int sweep_command(const std::vector<std::string>& args);
int limit_command(const std::vector<std::string>& args);
int paper_command(const std::vector<std::string>& args);
int road_command(const std::vector<std::string>& args);
int parity_command(const std::vector<std::string>& args);
int replay_command(const std::vector<std::string>& args);
int map_command(const std::vector<std::string>& args);

}  // namespace halftruck::host
