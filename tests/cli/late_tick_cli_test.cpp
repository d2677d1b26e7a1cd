// `replay --late-tick`: every tick of the log has a time of its own, however
// late a tick comes (the next one is the first on the tick grid after it), and
// a late tick at a time the drive does not reach is refused, never moved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

std::string write_inputs(const std::string& name, double first_s) {
    const std::string dir = scratch_dir() + "/" + name;
    std::system(("mkdir -p " + dir).c_str());
    std::string route = "distance_m,elevation_m\n";
    for (int i = 0; i <= 4000; ++i) route += std::to_string(0.05 * i) + ",0\n";
    write_text(dir + "/route.csv", route);
    std::string drive = "time_s,speed_kmh\n";
    for (int i = 0; i <= 10; ++i) drive += std::to_string(first_s + i) + ",30\n";
    write_text(dir + "/drive.csv", drive);
    return dir;
}

std::vector<double> log_times(const std::string& path) {
    std::istringstream in(read_text(path));
    std::string line;
    std::getline(in, line);  // header
    std::vector<double> t;
    while (std::getline(in, line)) t.push_back(std::stod(line));
    return t;
}

TEST(LateTick, EveryLogRowHasATimeOfItsOwn) {
    const std::string dir = write_inputs("late_tick_rows", 0.0);
    struct Case {
        std::string rate, late;
    };
    // Delays shorter than, equal to, and longer than a period (1 ms; 10 ms at 100 Hz).
    for (const Case& c : {Case{"1000", "--late-tick 2:0.4 --late-tick 3:1 --late-tick 4:4 --late-tick 5:2.5"},
                          Case{"100", "--late-tick 2:10 --late-tick 3:15 --late-tick 4:35"}}) {
        const CliResult r =
            run_halftruck("replay --road-file " + dir + "/route.csv --drive " + dir +
                          "/drive.csv --rate-hz " + c.rate + " " + c.late + " --out " + dir + "/log.csv");
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const std::vector<double> t = log_times(dir + "/log.csv");
        ASSERT_GT(t.size(), 100u);
        for (std::size_t i = 1; i < t.size(); ++i)
            ASSERT_GT(t[i], t[i - 1])
                << "rows " << i << " and " << i + 1 << " at " << c.rate << " Hz, " << c.late;
    }
}

TEST(LateTick, ALateTickOutsideTheDriveIsRefused) {
    const std::string dir = write_inputs("late_tick_outside", 100.0);  // the drive: 100 to 110 s
    for (const char* late : {"99.9:4", "110.5:4", "0:4", "1e6:4"}) {
        const CliResult r = run_halftruck("replay --road-file " + dir + "/route.csv --drive " + dir +
                                          "/drive.csv --late-tick " + late);
        EXPECT_EQ(r.exit_code, 2) << late << ": " << r.out;
        EXPECT_NE(r.err.find("--late-tick '" + std::string(late) + "'"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("100 to 110 s"), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    // Inside, at both ends too, is accepted.
    for (const char* late : {"100:4", "105.5:4", "110:4"}) {
        const CliResult r = run_halftruck("replay --road-file " + dir + "/route.csv --drive " + dir +
                                          "/drive.csv --late-tick " + late);
        EXPECT_EQ(r.exit_code, 0) << late << ": " << r.err;
    }
}

}  // namespace
}  // namespace halftruck::test
