// `--follow-grade`: a recorded road seen on the grade of its run-up, as the
// monitor sees a window cut from a route (issue 17, item 1: grades invented
// bumps; the monitor and `limit` must agree on a graded stretch). A constant
// grade is a rigid rotation of the truck's world: the hump on a 4 % grade has
// the limit of the same hump on level road.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace halftruck {
namespace {

using test::CliResult;
using test::json_number;
using test::run_halftruck;
using test::scratch_dir;
using test::write_text;

// 120 m at 5 cm from the height function.
std::string profile_csv(const std::string& name, const std::function<double(double)>& height_m) {
    std::ostringstream csv;
    csv << "distance_m,elevation_m\n";
    char row[64];
    for (int i = 0; i <= 2400; ++i) {
        const double x = 0.05 * i;
        std::snprintf(row, sizeof row, "%.2f,%.9f\n", x, height_m(x));
        csv << row;
    }
    const std::string path = scratch_dir() + "/" + name;
    write_text(path, csv.str());
    return path;
}

double hump(double x) {
    return x >= 60.0 && x <= 70.0 ? 0.06 * std::sin(3.14159265358979 * (x - 60.0) / 10.0) : 0.0;
}

TEST(FollowGrade, AHumpOnAGradeHasTheLevelHumpsLimit) {
    const std::string level = profile_csv("level_hump.csv", hump);
    const std::string graded = profile_csv("graded_hump.csv", [](double x) { return 0.04 * x + hump(x); });
    const CliResult a = run_halftruck("limit --truck damped --road-file " + level + " --json");
    const CliResult b =
        run_halftruck("limit --truck damped --road-file " + graded + " --follow-grade --json");
    ASSERT_EQ(a.exit_code, 0) << a.err;
    ASSERT_EQ(b.exit_code, 0) << b.err;
    // The same road in the truck's frame: the bisection's resolution apart at most.
    EXPECT_NEAR(json_number(b.out, "limit_kmh"), json_number(a.out, "limit_kmh"), 0.1);
    EXPECT_NE(b.out.find("on its run-up grade"), std::string::npos);
}

TEST(FollowGrade, ACrestIsNoObstacle) {
    // 3 % up, a 2 000 m crest, 3 % down: v^2 / R reaches 113 dB near 108 km/h.
    const std::string crest = profile_csv("crest.csv", [](double x) {
        const double r = 2000.0, g = 0.03;
        if (x < 20.0) return g * x;
        const double c = x - 20.0;
        if (c < 100.0) return g * 20.0 + g * c - c * c / (2.0 * r);
        return g * 20.0 + g * 100.0 - 100.0 * 100.0 / (2.0 * r) + (g - 100.0 / r) * (c - 100.0);
    });
    const CliResult r = run_halftruck("limit --truck damped --road-file " + crest + " --follow-grade --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_GE(json_number(r.out, "limit_kmh"), 90.0) << r.out;
}

TEST(FollowGrade, NeedsARoadFile) {
    const CliResult r =
        run_halftruck("limit --truck damped --road half-sine:height=0.06,length=10 --follow-grade");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--follow-grade"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace halftruck
