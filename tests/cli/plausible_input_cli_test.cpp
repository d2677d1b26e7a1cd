// Errors name what the user gave (issue 16): a parameter beyond its plausible
// range is refused by every command that reads a parameter file, naming the
// file, the line, the key, the value as written and the limit it breaks (once:
// "parameter 'front_stiffness_npm' = -nan: ... outside the range of the
// scalar"); a speed beyond a road vehicle's (0 to 300 km/h) is refused by every
// command that takes one, naming the option and the value (once: 10^9 km/h
// simulated without a word). A drive's speeds are the bus's data, not options:
// the monitor reports them (speed_implausible), as on the ECU.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;

const std::string kBump = " --road half-sine:height=0.06,length=10";

TEST(PlausibleInput, AHugeMassIsNamedAsGivenByEveryCommand) {
    const std::string dir = scratch_dir();
    write_text(dir + "/huge.params", "# a typo of 1e3\nsprung_mass_kg = 1e308\n");
    const std::string want =
        "halftruck: error: " + dir +
        "/huge.params:2: parameter 'sprung_mass_kg' = 1e308: above the plausible maximum of "
        "1000000 kg (the range 0.001 to 1000000 kg: docs/model.md)\n";
    const std::string params = " --params " + dir + "/huge.params";
    for (const std::string& command : {
             "simulate" + kBump + " --speed-kmh 30",
             "sweep" + kBump + " --from-kmh 10 --to-kmh 30 --step-kmh 10",
             "limit" + kBump,
             std::string("replay --road-file data/routes/demo_route.csv --drive data/routes/demo_drive.csv"),
             std::string("map --route-file data/routes/demo_route.csv"),
         }) {
        SCOPED_TRACE(command);
        const CliResult r = run_halftruck(command + params);
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_EQ(r.err, want);
        EXPECT_EQ(r.out, "");
    }
    // The control: the same file with a mass in range runs.
    write_text(dir + "/heavy.params", "sprung_mass_kg = 1e4\n");
    EXPECT_EQ(
        run_halftruck("simulate" + kBump + " --speed-kmh 30 --params " + dir + "/heavy.params").exit_code, 0);
}

TEST(PlausibleInput, AMapPayloadBeyondTheRangeIsNamed) {
    const CliResult r = run_halftruck("map --route-file data/routes/demo_route.csv --masses-kg 7000,2e6");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err,
              "halftruck: error: map: --masses-kg 2000000: parameter 'sprung_mass_kg' = 2000000: above the "
              "plausible maximum of 1000000 kg (the range 0.001 to 1000000 kg: docs/model.md)\n");
}

TEST(PlausibleInput, ASpeedBeyondARoadVehiclesIsRefusedByEveryCommand) {
    const std::string range =
        ": beyond the plausible speed range of a road vehicle, 0 to 300 km/h (docs/simulate.md)\n";
    struct Case {
        std::string args, want;
    };
    for (const Case& c : {
             Case{"simulate" + kBump + " --speed-kmh 1e9", "simulate: --speed-kmh 1e9"},
             Case{"simulate" + kBump + " --speed-kmh 300.5", "simulate: --speed-kmh 300.5"},
             Case{"sweep" + kBump + " --from-kmh 10 --to-kmh 1e9 --step-kmh 1e8", "sweep: --to-kmh 1e9"},
             Case{"sweep" + kBump + " --from-kmh 1e9 --to-kmh 2e9 --step-kmh 1e8", "sweep: --from-kmh 1e9"},
             Case{"limit" + kBump + " --to-kmh 1e9", "limit: --to-kmh 1e9"},
             Case{"limit" + kBump + " --from-kmh 400 --to-kmh 500", "limit: --from-kmh 400"},
         }) {
        SCOPED_TRACE(c.args);
        const CliResult r = run_halftruck(c.args);
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_EQ(r.err, "halftruck: error: " + c.want + range);
        EXPECT_EQ(r.out, "");
    }
    // The range's top is a speed: 300 km/h runs.
    const CliResult top = run_halftruck("simulate" + kBump + " --speed-kmh 300 --json");
    EXPECT_EQ(top.exit_code, 0) << top.err;
    EXPECT_EQ(json_number(top.out, "speed_kmh"), 300.0);
}

TEST(PlausibleInput, ADrivesHugeSpeedIsTheMonitorsFault) {
    const std::string dir = scratch_dir();
    std::string drive = "time_s,speed_kmh\n";
    for (int i = 0; i <= 30; ++i) drive += std::to_string(i * 0.1) + "," + (i == 10 ? "1e9" : "20") + "\n";
    write_text(dir + "/huge_drive.csv", drive);
    const CliResult r =
        run_halftruck("replay --truck damped --road-file data/routes/demo_route.csv --drive " + dir +
                      "/huge_drive.csv --events " + dir + "/huge_events.csv");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(read_text(dir + "/huge_events.csv"), HasSubstr("fault_on,speed_implausible"));
}

}  // namespace
}  // namespace halftruck::test
