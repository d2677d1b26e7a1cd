// `halftruck road info`'s elevation std is computed stably: a fine texture on
// a high road (a survey's absolute elevation) is not cancelled to zero.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

TEST(RoadInfoStd, FineTextureAtHighElevationKeepsItsSpread) {
    // 0.2 mm sine texture (std 0.2 mm / sqrt 2 = 1.414e-4 m) at 2 500 m, 100 whole periods.
    const double pi = std::acos(-1.0);
    const double amplitude_m = 0.0002;
    std::string csv = "distance_m,elevation_m\n";
    char row[80];
    for (int i = 0; i < 10000; ++i) {
        const double x = 0.01 * i;
        std::snprintf(row, sizeof row, "%.2f,%.10f\n", x, 2500.0 + amplitude_m * std::sin(2.0 * pi * x));
        csv += row;
    }
    const std::string path = scratch_dir() + "/high_texture.csv";
    write_text(path, csv);
    const CliResult r = run_halftruck("road info " + path + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const double true_std_m = amplitude_m / std::sqrt(2.0);
    // 0.1 %: the sampled sine's own std differs from A/sqrt 2 by far less; the
    // cancelling formula is off by 100 % (prints 0) or more.
    EXPECT_NEAR(json_number(r.out, "std_m"), true_std_m, 1e-3 * true_std_m) << r.out;
    // The text says it in digits that are not all zeros.
    const CliResult text = run_halftruck("road info " + path);
    ASSERT_EQ(text.exit_code, 0) << text.err;
    EXPECT_NE(text.out.find("std 0.000141"), std::string::npos) << text.out;
}

}  // namespace
}  // namespace halftruck::test
