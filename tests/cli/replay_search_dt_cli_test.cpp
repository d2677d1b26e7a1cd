// `replay --search-dt`: the look-ahead's search stepping longer than the twin
// (issue 11). On an ECU's 8 steps a tick a 5 ms step keeps the look-ahead
// ready at 30 km/h where 1 ms does not, and steps that cannot feed the
// search's ring whole blocks are refused, naming the option and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

// A 300 m route with a 6 cm hump 10 m long at 150 m, and a drive: 4 s
// standing, then 30 km/h (the hump's limit for the damped truck: 25.3 km/h).
std::string write_hump_drive() {
    const std::string dir = scratch_dir() + "/replay_search_dt";
    std::system(("mkdir -p " + dir).c_str());
    std::string route = "distance_m,elevation_m\n";
    for (int i = 0; i <= 6000; ++i) {
        const double x = 0.05 * i;
        const double z =
            x >= 150.0 && x <= 160.0 ? 0.06 * std::sin(3.14159265358979 * (x - 150.0) / 10.0) : 0.0;
        route += std::to_string(x) + "," + std::to_string(z) + "\n";
    }
    write_text(dir + "/route.csv", route);
    std::string drive = "time_s,speed_kmh\n";
    for (int i = 0; i <= 60; ++i) drive += std::to_string(0.5 * i) + (i < 8 ? ",0\n" : ",30\n");
    write_text(dir + "/drive.csv", drive);
    return dir;
}

std::string ecu_replay(const std::string& dir, const std::string& extra) {
    return "replay --road-file " + dir + "/route.csv --drive " + dir +
           "/drive.csv --truck damped --scalar fixed --budget-steps 8 --refine-steps 0 --run-start-steps 3 "
           "--json " +
           extra;
}

TEST(ReplaySearchDt, FiveMillisecondsKeepAnEcusLookaheadReadyAndWarnForTheHump) {
    const std::string dir = write_hump_drive();
    const CliResult fine = run_halftruck(ecu_replay(dir, ""));
    const CliResult coarse = run_halftruck(ecu_replay(dir, "--search-dt 0.005"));
    ASSERT_EQ(fine.exit_code, 0) << fine.err;
    ASSERT_EQ(coarse.exit_code, 0) << coarse.err;
    EXPECT_GT(json_number(fine.out, "seconds_limit_not_ready_moving"), 1.0)
        << "8 steps a tick of 1 ms fell behind before; if they keep up now, this test no longer shows the "
           "step's gain";
    EXPECT_EQ(json_number(coarse.out, "seconds_limit_not_ready_moving"), 0.0);
    EXPECT_EQ(json_number(coarse.out, "warnings"), 1.0) << "the hump, warned for once";
}

TEST(ReplaySearchDt, StepsThatDoNotFitTheRingsBlocksAreRefused) {
    const std::string dir = write_hump_drive();
    for (const char* dt : {"0.003", "0.004", "0.02", "0", "-0.005"}) {
        const CliResult r = run_halftruck(ecu_replay(dir, std::string("--search-dt ") + dt));
        EXPECT_EQ(r.exit_code, 2) << dt << ": " << r.out;
        EXPECT_NE(r.err.find(std::string("--search-dt ") + (dt[0] == '-' ? "-0.005" : dt)), std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("expected a step of at most 0.01 s"), std::string::npos) << r.err;
    }
    // At 8 ticks a second the blocks are 8 ms: 2 ms fits, 5 ms does not.
    const std::string eight_hz = "replay --road-file " + dir + "/route.csv --drive " + dir +
                                 "/drive.csv --rate-hz 8 --json --search-dt ";
    const CliResult two = run_halftruck(eight_hz + "0.002");
    EXPECT_EQ(two.exit_code, 0) << two.err;
    const CliResult five = run_halftruck(eight_hz + "0.005");
    EXPECT_EQ(five.exit_code, 2);
    EXPECT_NE(five.err.find("RMS block of 0.008 s"), std::string::npos) << five.err;
    // ISO 2631-1's Wk filter needs the search below 5 ms.
    const CliResult iso = run_halftruck(ecu_replay(dir, "--metric iso2631 --search-dt 0.005"));
    EXPECT_EQ(iso.exit_code, 2);
    EXPECT_NE(iso.err.find("below 5 ms for --metric iso2631"), std::string::npos) << iso.err;
    const CliResult iso_fits = run_halftruck(ecu_replay(dir, "--metric iso2631 --search-dt 0.0025"));
    EXPECT_EQ(iso_fits.exit_code, 0) << iso_fits.err;
}

}  // namespace
}  // namespace halftruck::test
