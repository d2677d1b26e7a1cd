#include "cli_runner.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace halftruck::test {

namespace {

// The scratch directory goes when the test binary ends, unless a test failed:
// then it stays for a look, and its name is printed. (ctest runs each test in a
// process of its own: kept, they would pile up in /tmp by the thousand.)
struct ScratchDir {
    std::string path;
    ScratchDir() : path("/tmp/halftruck-cli-" + std::to_string(::getpid())) {
        std::filesystem::create_directories(path);
    }
    ~ScratchDir() {
        const ::testing::UnitTest* unit = ::testing::UnitTest::GetInstance();
        if (unit != nullptr && unit->Failed()) {
            std::fprintf(stderr, "the test's files are kept in %s\n", path.c_str());
            return;
        }
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};

}  // namespace

std::string scratch_dir() {
    static const ScratchDir dir;
    return dir.path;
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

std::string json_string(const std::string& json, const std::string& key) {
    const std::string needle = "\"" + key + "\": \"";
    const auto at = json.find(needle);
    if (at == std::string::npos) return "";
    const auto begin = at + needle.size();
    return json.substr(begin, json.find('"', begin) - begin);
}

std::string shell_word(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

bool path_exists(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0;
}

std::string fresh_dir(const std::string& name) {
    const std::string dir = scratch_dir() + "/" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void cut_profile(const std::string& profile_csv, double from_m, double to_m, const std::string& out) {
    std::istringstream in(read_text(profile_csv));
    std::string line, text = "distance_m,elevation_m\n";
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'd') continue;
        const double x = std::stod(line);
        if (x >= from_m - 1e-9 && x <= to_m + 1e-9) text += line + "\n";
    }
    write_text(out, text);
}

std::vector<std::vector<std::string>> csv_rows(const std::string& path) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(read_text(path));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}

const std::string& obstacle_route_csv() {
    static const std::string path = [] {
        const std::string spec = scratch_dir() + "/map_route.spec", csv = scratch_dir() + "/map_route.csv";
        write_text(spec, "spacing 0.05\nflat 50\nbump 0.06 10\nflat 95\nbump 0.08 3.5\nflat 56.5\n");
        const CliResult r = run_halftruck("road compose " + spec + " --out " + csv);
        EXPECT_EQ(r.exit_code, 0) << "road compose of the map tests' route: " << r.err;
        return csv;
    }();
    return path;
}

std::string map_of(const std::string& extra) {
    return "map --route-file " + obstacle_route_csv() + " --truck damped " + extra;
}

}  // namespace halftruck::test
