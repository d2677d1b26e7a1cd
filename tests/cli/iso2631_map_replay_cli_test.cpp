// `halftruck map` and `halftruck replay` judged by ISO 2631-1 (--metric
// iso2631 --limit-mps2 A), as a user runs them:
//  * each window of a map built by the MTVV has the limit `limit --metric
//    iso2631` finds on that window's stretch alone, and the map's JSON, CSV,
//    text, image and its check say which metric and threshold built it;
//  * a manifest may give each route its own metric: each route's files say
//    which, and an image of either still checks against its route;
//  * replay warns ahead by the MTVV and names the metric and the twin's
//    MTVV in its JSON, text and log; it warns on an accelerometer's weighted
//    RMS;
//  * bad values of --limit-mps2, --metric and the manifest's cells are one
//    line and exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;

std::string first_line(const std::string& path) {
    std::istringstream in(read_text(path));
    std::string line;
    std::getline(in, line);
    return line;
}

// The search is the same code on the same stretch (the light ring of the map's
// windows is the measures' ring to the bit: tests/core/iso2631_monitor_test.cpp),
// so the limits agree on the search's grid of 1/16 km/h: 0.05 km/h tells one
// grid step apart. The route table holds the heights in 0.1 mm counts and the
// cut CSV the profile's own: on this route's obstacles that moves no answer.
// (The window starting at the route's beginning is left out: there the map's
// window and a profile starting at 0 differ in their run-up before the route,
// for the RCL as for the MTVV; map_cli_test.cpp allows it 0.5 km/h.)
TEST(Iso2631MapCli, EachWindowsLimitIsLimitsOnItsStretch) {
    const std::string dir = scratch_dir();
    const CliResult r = run_halftruck(
        map_of("--metric iso2631 --windows " + dir + "/iso_w.csv --csv " + dir + "/iso_seg.csv --json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("\"metric\": \"iso2631\""));
    EXPECT_DOUBLE_EQ(json_number(r.out, "limit_mps2"), 0.315);
    int compared = 0;
    for (const auto& c : csv_rows(dir + "/iso_w.csv")) {
        const double start_m = std::stod(c[2]), to_m = std::stod(c[3]), limit_kmh = std::stod(c[6]);
        if (c[4] == "1" || start_m == 0.0) continue;  // level, or the route's first window
        const std::string cut = dir + "/iso_window" + c[1] + ".csv";
        cut_profile(obstacle_route_csv(), start_m, to_m, cut);
        const CliResult alone =
            run_halftruck("limit --truck damped --road-file " + cut + " --metric iso2631 --json");
        ASSERT_EQ(alone.exit_code, 0) << alone.err;
        EXPECT_NEAR(json_number(alone.out, "limit_kmh"), limit_kmh, 0.05) << "window " << c[1];
        EXPECT_THAT(alone.out, HasSubstr("\"status\": \"" + c[5] + "\"")) << "window " << c[1];
        ++compared;
    }
    EXPECT_GE(compared, 3);  // the hump's second window and both of the speed bump's
    // The CSV says what built it on every row.
    EXPECT_EQ(first_line(dir + "/iso_seg.csv"), "from_m,to_m,limit_kmh,status,metric,limit_mps2");
    for (const auto& c : csv_rows(dir + "/iso_seg.csv")) {
        EXPECT_EQ(c[4], "iso2631");
        EXPECT_EQ(c[5], "0.315");
    }
}

// The MTVV's limits are not the RCL's: on the hump the ISO limit lies a few
// km/h above (docs/comfort.md's worked example: 28.3 against 25.3), and a
// stricter threshold gives a lower map.
TEST(Iso2631MapCli, TheMetricAndThresholdMoveTheLimits) {
    const CliResult rcl = run_halftruck(map_of("--json"));
    const CliResult iso = run_halftruck(map_of("--metric iso2631 --json"));
    const CliResult strict = run_halftruck(map_of("--metric iso2631 --limit-mps2 0.2 --json"));
    ASSERT_EQ(rcl.exit_code, 0) << rcl.err;
    ASSERT_EQ(iso.exit_code, 0) << iso.err;
    ASSERT_EQ(strict.exit_code, 0) << strict.err;
    EXPECT_THAT(rcl.out, HasSubstr("\"metric\": \"rcl\""));
    EXPECT_DOUBLE_EQ(json_number(rcl.out, "limit_db"), 113.0);
    // The first rough segment (the hump's): its limit.
    const auto hump_limit = [](const std::string& json) {
        const std::size_t at = json.find("\"status\": \"found\"");
        const std::size_t key = json.rfind("\"limit_kmh\"", at);
        return std::stod(json.substr(json.find(':', key) + 1));
    };
    EXPECT_GT(hump_limit(iso.out), hump_limit(rcl.out) + 1.0);
    EXPECT_LT(hump_limit(strict.out), hump_limit(iso.out) - 1.0);
}

TEST(Iso2631MapCli, ImageRecordsTheMetricAndChecks) {
    const std::string dir = scratch_dir();
    const CliResult made = run_halftruck(
        map_of("--metric iso2631 --limit-mps2 0.4 --image " + dir + "/iso.bin --c-array " + dir + "/iso.c"));
    ASSERT_EQ(made.exit_code, 0) << made.err;
    EXPECT_THAT(made.out, HasSubstr("metric     iso2631: ISO 2631-1 MTVV at most 0.4 m/s^2"));
    const std::string image = read_text(dir + "/iso.bin");
    ASSERT_GT(image.size(), 64u);
    EXPECT_EQ(static_cast<unsigned char>(image[4]), 2u);   // format version 2
    EXPECT_EQ(static_cast<unsigned char>(image[10]), 1u);  // metric 1: iso2631
    float threshold = 0.0f;
    std::memcpy(&threshold, image.data() + 60, 4);
    EXPECT_EQ(threshold, 0.4f);
    EXPECT_THAT(read_text(dir + "/iso.c"), HasSubstr("format version 2"));
    EXPECT_THAT(read_text(dir + "/iso.c"), HasSubstr("iso2631"));
    const CliResult check =
        run_halftruck("map --check-image " + dir + "/iso.bin --route-file " + obstacle_route_csv());
    ASSERT_EQ(check.exit_code, 0) << check.err;
    EXPECT_THAT(check.out, HasSubstr("format version 2"));
    EXPECT_THAT(check.out, HasSubstr("metric     iso2631: ISO 2631-1 MTVV at most 0.4 m/s^2"));
}

TEST(Iso2631MapCli, MixedMetricManifest) {
    const std::string dir = scratch_dir() + "/iso_fleet";
    std::system(("mkdir -p " + dir + "/routes").c_str());
    write_text(dir + "/routes/a.csv", read_text(obstacle_route_csv()));
    write_text(dir + "/routes/b.csv", read_text(obstacle_route_csv()));
    write_text(dir + "/routes/c.csv", read_text(obstacle_route_csv()));
    write_text(dir + "/fleet.csv",
               "route,metric,limit_mps2\nroutes/a.csv,iso2631,0.5\nroutes/b.csv,rcl,\nroutes/c.csv,,\n");
    // The command's --metric iso2631 for the row without its own (c), the rows' own for a and b.
    const CliResult r = run_halftruck("map --manifest " + dir + "/fleet.csv --out " + dir +
                                      "/out --truck damped --metric iso2631");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string a = read_text(dir + "/out/a.json"), b = read_text(dir + "/out/b.json"),
                      c = read_text(dir + "/out/c.json");
    EXPECT_THAT(a, HasSubstr("\"metric\": \"iso2631\""));
    EXPECT_DOUBLE_EQ(json_number(a, "limit_mps2"), 0.5);
    EXPECT_THAT(b, HasSubstr("\"metric\": \"rcl\""));
    EXPECT_DOUBLE_EQ(json_number(b, "limit_db"), 113.0);
    EXPECT_THAT(c, HasSubstr("\"metric\": \"iso2631\""));
    EXPECT_DOUBLE_EQ(json_number(c, "limit_mps2"), 0.315);
    for (const char* stem : {"a", "b", "c"})
        EXPECT_EQ(run_halftruck("map --check-image " + dir + "/out/" + stem + ".bin --route-file " + dir +
                                "/routes/" + stem + ".csv")
                      .exit_code,
                  0)
            << stem;
    EXPECT_THAT(
        run_halftruck("map --check-image " + dir + "/out/b.bin --route-file " + dir + "/routes/b.csv").out,
        HasSubstr("metric     rcl: peak RCL at most 113 dB"));
}

// A regression: a run judged by the MTVV compared its first sample (t = 0)
// with the limit of the run before, or none for the first run, so a float
// search, whose first sample is rarely exactly 0, was "below 5 km/h" after one
// step. Every scalar now finds double's limit, to one step of the search's
// 1/16 km/h grid (float and fixed point move the MTVV by parts in 10^5:
// docs/comfort.md).
TEST(Iso2631LimitScalars, FloatAndFixedFindDoublesLimit) {
    const std::string road =
        "limit --truck damped --road half-sine:height=0.06,length=10 --metric iso2631 --json";
    const CliResult d = run_halftruck(road);
    ASSERT_EQ(d.exit_code, 0) << d.err;
    const double limit = json_number(d.out, "limit_kmh");
    EXPECT_NEAR(limit, 28.375, 0.07);
    for (const std::string scalar : {"float", "fixed"}) {
        const CliResult r = run_halftruck(road + " --scalar " + scalar);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_THAT(r.out, HasSubstr("\"status\": \"found\"")) << scalar;
        EXPECT_NEAR(json_number(r.out, "limit_kmh"), limit, 0.0625 + 1e-9) << scalar;
    }
}

void refused(const std::string& args, const std::string& says) {
    const CliResult r = run_halftruck(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_THAT(r.err, HasSubstr(says)) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Iso2631MapCli, BadValuesAreOneLineAndExit2) {
    for (const std::string bad : {"0", "-0.3", "nan", "inf", "1000", "abc", ""}) {
        refused(map_of("--metric iso2631 --limit-mps2 '" + bad + "'"), "--limit-mps2");
    }
    refused(map_of("--limit-mps2 0.3"), "--limit-mps2 is the limit of --metric iso2631");
    refused(map_of("--metric wk"), "--metric 'wk'");
    const std::string dir = scratch_dir() + "/iso_bad_fleet";
    std::system(("mkdir -p " + dir).c_str());
    write_text(dir + "/r.csv", read_text(obstacle_route_csv()));
    const auto manifest = [&](const std::string& text) {
        write_text(dir + "/m.csv", text);
        return "map --manifest " + dir + "/m.csv --out " + dir + "/out --truck damped";
    };
    refused(manifest("route,metric\nr.csv,mtvv\n"), "line 2: metric 'mtvv'");
    refused(manifest("route,metric,limit_mps2\nr.csv,iso2631,-1\n"), "line 2: limit_mps2 '-1'");
    refused(manifest("route,metric,limit_mps2\nr.csv,iso2631,x\n"), "line 2: limit_mps2 'x'");
    refused(manifest("route,metric,limit_mps2\nr.csv,rcl,0.3\n"), "on a row whose metric is rcl");
}

// A drive over the route: 4 s standing, up to 40 km/h at 1 m/s^2 and on to
// the end; with an accelerometer that reads gravity and, while standing, a
// 5 Hz sine of 1 m/s^2 from 1 to 3 s (weighted RMS 0.73 m/s^2).
std::string drive_csv(bool accelerometer) {
    std::string text = accelerometer ? "time_s,speed_kmh,acc_mps2\n" : "time_s,speed_kmh\n";
    double x = 0.0;
    for (int i = 0; x < 214.0; ++i) {
        const double t = 0.01 * i;
        const double v_kmh = t < 4.0 ? 0.0 : std::min(40.0, 3.6 * (t - 4.0));
        x += v_kmh / 3.6 * 0.01;
        char row[96];
        if (accelerometer) {
            const double a =
                9.81 + (t >= 1.0 && t < 3.0 ? std::sin(2.0 * 3.14159265358979323846 * 5.0 * t) : 0.0);
            std::snprintf(row, sizeof row, "%.2f,%.3f,%.6f\n", t, v_kmh, a);
        } else {
            std::snprintf(row, sizeof row, "%.2f,%.3f\n", t, v_kmh);
        }
        text += row;
    }
    return text;
}

// The truck at 40 km/h over a hump whose MTVV limit is 28.3 km/h and a speed
// bump of 8.2: it is warned ahead of both, by the MTVV's limits (the map's
// 28.3 and 8.2 to the band search's 0.5 km/h), in every scalar alike.
TEST(Iso2631ReplayCli, WarnsAheadByTheMtvvAndNamesIt) {
    const std::string dir = scratch_dir();
    write_text(dir + "/iso_drive.csv", drive_csv(false));
    for (const std::string scalar : {"double", "float", "fixed"}) {
        const std::string log = dir + "/iso_log_" + scalar + ".csv";
        const CliResult r =
            run_halftruck("replay --truck damped --road-file " + obstacle_route_csv() + " --drive " + dir +
                          "/iso_drive.csv --metric iso2631 --json --out " + log + " --scalar " + scalar);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_THAT(r.out, HasSubstr("\"metric\": \"iso2631\""));
        EXPECT_DOUBLE_EQ(json_number(r.out, "limit_mps2"), 0.315);
        EXPECT_GT(json_number(r.out, "predicted_mtvv_mps2"), 0.315);  // 40 km/h is over both limits
        EXPECT_GE(json_number(r.out, "warnings"), 2.0) << scalar;
        // Each warning ahead names a limit within 0.5 km/h (the band's
        // resolution) of the map's MTVV limit of the obstacle ahead.
        std::size_t at = 0;
        int warned = 0;
        while ((at = r.out.find("\"kind\": \"warning_on\"", at)) != std::string::npos) {
            const std::size_t key = r.out.rfind("\"limit_kmh\"", at);
            const double limit = std::stod(r.out.substr(r.out.find(':', key) + 1));
            EXPECT_TRUE(std::fabs(limit - 28.3) < 0.6 || std::fabs(limit - 8.2) < 0.6)
                << scalar << " " << limit;
            ++warned;
            ++at;
        }
        EXPECT_GE(warned, 2);
        EXPECT_EQ(first_line(log).substr(first_line(log).rfind("measured_rms_mps2")),
                  "measured_rms_mps2,metric,predicted_wk_rms_mps2,measured_wk_rms_mps2");
        const auto rows = csv_rows(log);
        ASSERT_FALSE(rows.empty());
        EXPECT_EQ(rows.back()[18], "iso2631");
        EXPECT_TRUE(rows.back()[8].empty());  // no predicted RCL: this monitor weighs by Wk
    }
    const CliResult text = run_halftruck("replay --truck damped --road-file " + obstacle_route_csv() +
                                         " --drive " + dir + "/iso_drive.csv --metric iso2631");
    EXPECT_THAT(text.out, HasSubstr("metric     iso2631: ISO 2631-1 MTVV at most 0.315 m/s^2"));
    EXPECT_THAT(text.out, HasSubstr("predicted  MTVV "));
}

TEST(Iso2631ReplayCli, TheAccelerometersWeightedRmsWarns) {
    const std::string dir = scratch_dir();
    write_text(dir + "/iso_acc_drive.csv", drive_csv(true));
    const CliResult r = run_halftruck("replay --truck damped --road-file " + obstacle_route_csv() +
                                      " --drive " + dir + "/iso_acc_drive.csv --metric iso2631 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("\"reason\": \"measured_iso2631\""));
    // The burst's weighted RMS: 1.036 / sqrt(2) of the analog, within 3 % (the
    // window's phase in the 10 ms blocks and the filter's 0.01 dB).
    EXPECT_NEAR(json_number(r.out, "measured_mtvv_mps2"), 0.7326, 0.022);
}

TEST(Iso2631ReplayCli, BadValuesAreOneLineAndExit2) {
    const std::string dir = scratch_dir();
    write_text(dir + "/iso_bad_drive.csv", drive_csv(false));
    const std::string base = "replay --truck damped --road-file " + obstacle_route_csv() + " --drive " + dir +
                             "/iso_bad_drive.csv ";
    for (const std::string bad : {"0", "-1", "nan", "1e9", "x"})
        refused(base + "--metric iso2631 --limit-mps2 " + bad, "--limit-mps2");
    refused(base + "--limit-mps2 0.3", "--limit-mps2 is the limit of --metric iso2631");
    refused(base + "--metric iso2631 --rate-hz 100", "--metric iso2631 needs --rate-hz 1000");
}

}  // namespace
}  // namespace halftruck::test
