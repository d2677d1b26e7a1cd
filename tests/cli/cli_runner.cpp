#include "cli_runner.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace halftruck::test {

std::string scratch_dir() {
    static const std::string dir = [] {
        std::string d = "/tmp/halftruck-cli-" + std::to_string(::getpid());
        std::system(("mkdir -p " + d).c_str());
        return d;
    }();
    return dir;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

CliResult run_halftruck(const std::string& args) {
    return run_in_source_dir(std::string(HALFTRUCK_BIN) + " " + args);
}

CliResult run_in_source_dir(const std::string& command_line) {
    static int counter = 0;
    const std::string base = scratch_dir() + "/run" + std::to_string(++counter);
    const std::string command = std::string("cd ") + HALFTRUCK_SOURCE_DIR + " && " + command_line + " >" +
                                base + ".out 2>" + base + ".err";
    const int status = std::system(command.c_str());
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = read_text(base + ".out");
    r.err = read_text(base + ".err");
    return r;
}

double json_number(const std::string& json, const std::string& key) {
    const std::string needle = "\"" + key + "\": ";
    const auto at = json.find(needle);
    if (at == std::string::npos) return std::nan("");
    return std::strtod(json.c_str() + at + needle.size(), nullptr);
}

}  // namespace halftruck::test
