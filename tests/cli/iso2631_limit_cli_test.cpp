// `limit --metric iso2631`: the search's answer against an independent search
// made of `simulate` runs (a 1 km/h sweep up to the first speed whose MTVV is
// over the limit, then bisection to 0.05 km/h), and the options' errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

const std::string kRoad = "--truck damped --road half-sine:height=0.06,length=10";

double mtvv_at(double speed_kmh) {
    char speed[32];
    std::snprintf(speed, sizeof speed, "%.6f", speed_kmh);
    const CliResult r = run_halftruck("simulate " + kRoad + " --speed-kmh " + speed + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json_number(r.out.substr(r.out.find("\"iso2631\":")), "mtvv_mps2");
}

TEST(Iso2631LimitCli, LimitIsWithinHalfAKilometreAnHourOfAnIndependentSearch) {
    const double limit_mps2 = 0.315;
    double lo = 5.0;
    ASSERT_LE(mtvv_at(lo), limit_mps2) << "the road must be comfortable at walking pace";
    double hi = lo;
    while (hi < 150.0 && mtvv_at(hi) <= limit_mps2) lo = hi, hi += 1.0;
    ASSERT_LT(hi, 150.0) << "no speed over the limit";
    while (hi - lo > 0.05) {
        const double mid = 0.5 * (lo + hi);
        (mtvv_at(mid) <= limit_mps2 ? lo : hi) = mid;
    }
    const CliResult r = run_halftruck("limit " + kRoad + " --metric iso2631 --limit-mps2 0.315 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"status\": \"found\""), std::string::npos) << r.out;
    EXPECT_NEAR(json_number(r.out, "limit_kmh"), lo, 0.5) << r.out;  // the bar
    // The limit is comfortable and the first speed over is over, by simulate.
    EXPECT_LE(mtvv_at(json_number(r.out, "limit_kmh")), limit_mps2);
    EXPECT_GT(mtvv_at(json_number(r.out, "first_over_kmh")), limit_mps2);
    EXPECT_LE(json_number(r.out, "mtvv_at_limit_mps2"), limit_mps2);
    EXPECT_EQ(json_number(r.out, "limit_mps2"), limit_mps2);
}

TEST(Iso2631LimitCli, DefaultLimitIsTheAnnexsNotUncomfortableBound) {
    const CliResult a = run_halftruck("limit " + kRoad + " --metric iso2631 --json");
    const CliResult b = run_halftruck("limit " + kRoad + " --metric iso2631 --limit-mps2 0.315 --json");
    ASSERT_EQ(a.exit_code, 0) << a.err;
    EXPECT_EQ(json_number(a.out, "limit_mps2"), 0.315);
    EXPECT_EQ(json_number(a.out, "limit_kmh"), json_number(b.out, "limit_kmh"));
    // A looser limit allows a higher speed.
    const CliResult c = run_halftruck("limit " + kRoad + " --metric iso2631 --limit-mps2 0.63 --json");
    EXPECT_GT(json_number(c.out, "limit_kmh"), json_number(a.out, "limit_kmh"));
}

// Float and fixed point find the double's limit: a run judged by the MTVV
// compares its first sample with its own limit (it took the run before's, or
// none: a float search stopped after 1 step, 'below 5 km/h'). Within 0.2 km/h:
// two of the bisection's 0.1 km/h steps, room for the scalars' MTVV parity
// (3e-5 relative, `halftruck parity`) to tip a midpoint either way.
TEST(Iso2631LimitCli, FloatAndFixedFindTheDoublesLimit) {
    const CliResult wide = run_halftruck("limit " + kRoad + " --metric iso2631 --json");
    ASSERT_EQ(wide.exit_code, 0) << wide.err;
    for (const char* scalar : {"float", "fixed"}) {
        const CliResult r =
            run_halftruck("limit " + kRoad + " --metric iso2631 --scalar " + scalar + " --json");
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_NE(r.out.find("\"status\": \"found\""), std::string::npos) << scalar << ": " << r.out;
        EXPECT_NEAR(json_number(r.out, "limit_kmh"), json_number(wide.out, "limit_kmh"), 0.2) << scalar;
        EXPECT_GT(json_number(r.out, "runs"), 1.0) << scalar;
    }
}

// In SIMD lanes (the default in double and float) the search is the core's:
// the same answer, level at the limit, first speed over, runs and steps as
// `--scalar-search`, to the last digit printed; and it did run in lanes.
TEST(Iso2631LimitCli, InLanesTheAnswerIsTheCoresSearchs) {
    for (const char* scalar : {"double", "float"}) {
        for (const std::string& road :
             {kRoad, std::string("--truck paper --road half-sine:height=0.1,length=1 --to-kmh 40")}) {
            SCOPED_TRACE(std::string(scalar) + ", " + road);
            const std::string args = "limit " + road + " --metric iso2631 --scalar " + scalar + " --json";
            const CliResult lanes = run_halftruck(args);
            const CliResult core = run_halftruck(args + " --scalar-search");
            ASSERT_EQ(lanes.exit_code, 0) << lanes.err;
            ASSERT_EQ(core.exit_code, 0) << core.err;
            for (const char* key : {"limit_kmh", "mtvv_at_limit_mps2", "first_over_kmh", "runs", "steps"})
                EXPECT_EQ(json_number(lanes.out, key), json_number(core.out, key)) << key;
            EXPECT_EQ(json_string(lanes.out, "status"), json_string(core.out, "status"));
            // The batched search ran: in lanes, and (on two threads) the run it
            // waits on first by the core beside them; a search of one run may be that alone.
            EXPECT_GT(json_number(lanes.out, "lane_steps") + json_number(lanes.out, "core_steps"), 0.0)
                << lanes.out;
            if (json_number(lanes.out, "runs") > 1.0) {
                EXPECT_GT(json_number(lanes.out, "lane_steps"), 0.0);
            }
            EXPECT_EQ(json_number(core.out, "lane_steps"), 0.0) << core.out;
            EXPECT_EQ(json_number(core.out, "core_steps"), 0.0) << core.out;
        }
    }
}

TEST(Iso2631LimitCli, BadMetricOptionsAreOneClearLine) {
    for (const std::string& bad :
         {std::string("--metric iso"), std::string("--limit-mps2 0.5"),
          std::string("--metric iso2631 --limit-mps2 -1"), std::string("--metric iso2631 --dt 0.005")}) {
        const CliResult r = run_halftruck("limit " + kRoad + " " + bad);
        EXPECT_EQ(r.exit_code, 2) << bad;
        EXPECT_TRUE(r.out.empty()) << bad;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
    }
}

TEST(Iso2631LimitCli, SweepCarriesBothMeasuresAndJudgesByTheMetric) {
    const CliResult r =
        run_halftruck("sweep " + kRoad + " --from-kmh 10 --to-kmh 40 --step-kmh 10 --metric iso2631 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"metric\": \"iso2631\""), std::string::npos) << r.out;
    // Each point's MTVV is simulate's at that speed.
    const auto first = r.out.find("\"points\":");
    EXPECT_NEAR(json_number(r.out.substr(first), "mtvv_mps2"), mtvv_at(10.0), 1e-12);
}

}  // namespace
}  // namespace halftruck::test
