// Labels are for people: a road's description, a route's stretches and the
// summaries show the value meant, not the last bits of the arithmetic that made
// it (issue 18: `ramp=0.09999999999999999 m` for L/3 of 0.3 m, a composed route
// `from 0 m to 2630.7000000000003 m` for 52614 spacings of 0.05 m).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// 17 significant digits of a value near a short decimal: float noise.
const ::testing::Matcher<const std::string&> kNoNoise =
    Not(::testing::ContainsRegex("[0-9]\\.[0-9]*(0000000|9999999)[0-9]"));

TEST(Labels, ADefaultRampIsPrintedAsTheValueMeant) {
    const std::string road = "--road trapezoid:height=0.1,length=0.3 --speed-kmh 30";
    const CliResult text = run_halftruck("simulate " + road);
    ASSERT_EQ(text.exit_code, 0) << text.err;
    EXPECT_THAT(text.out, HasSubstr("trapezoid height=0.1 m length=0.3 m ramp=0.1 m start=1 m"));
    EXPECT_THAT(text.out, kNoNoise);
    const CliResult json = run_halftruck("simulate " + road + " --json");
    ASSERT_EQ(json.exit_code, 0) << json.err;
    EXPECT_THAT(json.out, HasSubstr("ramp=0.1 m"));
}

TEST(Labels, AComposedRoutesStretchesAndLengthAreShort) {
    const std::string dir = scratch_dir() + "/labels";
    std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
    write_text(dir + "/route.spec", "flat 2424.7\ntrapezoid 0.05 6 1.5\nflat 200\n");
    const CliResult composed =
        run_halftruck("road compose " + dir + "/route.spec --out " + dir + "/route.csv");
    ASSERT_EQ(composed.exit_code, 0) << composed.err;
    const std::string csv = read_text(dir + "/route.csv");
    EXPECT_THAT(csv, HasSubstr("# 2424.7 2430.7: trapezoid 0.05 6 1.5\n# 2430.7 2630.7: flat 200\n"));
    EXPECT_THAT(csv.substr(0, csv.find("distance_m")), kNoNoise);

    const CliResult info = run_halftruck("simulate --truck damped --road-file " + dir +
                                         "/route.csv --speed-kmh 80 --duration 0.01");
    ASSERT_EQ(info.exit_code, 0) << info.err;
    EXPECT_THAT(info.out, HasSubstr("52615 samples from 0 m to 2630.7 m"));
    EXPECT_THAT(info.out, kNoNoise);
    const CliResult json = run_halftruck("simulate --truck damped --road-file " + dir +
                                         "/route.csv --speed-kmh 80 --duration 0.01 --json");
    ASSERT_EQ(json.exit_code, 0) << json.err;
    EXPECT_THAT(json.out, HasSubstr("from 0 m to 2630.7 m"));
}

}  // namespace
}  // namespace halftruck::test
