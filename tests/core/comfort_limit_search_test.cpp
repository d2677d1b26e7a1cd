// ComfortLimitSearch on the real model: the answer does not depend on how the
// work is sliced, it is stable in dt, and it matches the definition.
#include "halftruck/limit/comfort_limit_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace halftruck {
namespace {

// Room for a 1 s window at 0.5 ms.
using Search = ComfortLimitSearch<double, 2048>;
// The searches keep the parameters by address: these outlive them.
const VehicleParams kDampedTruck = damped_example_truck();
const VehicleParams kPaperTruck = paper_truck();

struct Result {
    LimitStatus status;
    double limit_kmh;
    double first_over_kmh;
    std::uint64_t runs;
    std::uint64_t steps;
};

Result find(const VehicleParams& p, const RoadSource<double>& road, std::uint64_t slice,
            double dt_s = 0.001) {
    auto search = std::make_unique<Search>();
    LimitSearchConfig config;
    config.run.dt_s = dt_s;
    search->start(p, ModelFeatures::nonlinear(), road, config);
    std::uint64_t calls = 0;
    while (search->run(slice) == LimitStatus::running) ++calls;
    return {search->status(), search->limit_kmh(), search->first_over_kmh(), search->runs(), search->steps()};
}

// The gentle hump of the benchmarks: 0.06 m x 10 m.
const RoadSource<double> kHump = RoadSource<double>::half_sine(0.06, 10.0, 1.0);

TEST(ComfortLimitSearch, SameAnswerInOneSliceOrInMany) {
    const Result whole = find(damped_example_truck(), kHump, UINT64_MAX);
    ASSERT_EQ(whole.status, LimitStatus::found);
    for (std::uint64_t slice : {1ull, 7ull, 1000ull, 123457ull}) {
        const Result sliced = find(damped_example_truck(), kHump, slice);
        EXPECT_EQ(sliced.status, whole.status) << slice;
        EXPECT_EQ(sliced.limit_kmh, whole.limit_kmh) << slice;  // bit for bit: the same runs
        EXPECT_EQ(sliced.steps, whole.steps) << slice;
        EXPECT_EQ(sliced.runs, whole.runs) << slice;
    }
}

TEST(ComfortLimitSearch, NeverExceedsItsBudgetPerCall) {
    auto search = std::make_unique<Search>();
    search->start(kDampedTruck, ModelFeatures::nonlinear(), kHump, LimitSearchConfig{});
    std::uint64_t before = 0;
    while (search->status() == LimitStatus::running) {
        search->run(250);
        ASSERT_LE(search->steps() - before, 250u);
        before = search->steps();
    }
}

// A run's start charged as steps (an ECU's calibration): the same runs, steps
// and answer in any slicing; what a call spends, steps and starts, stays within
// its allowance; every start after the first costs its charge.
TEST(ComfortLimitSearch, ChargedRunStartsKeepTheAnswerAndTheAllowance) {
    const Result whole = find(damped_example_truck(), kHump, UINT64_MAX);
    for (const std::uint32_t charge : {1u, 3u, 8u}) {
        for (const std::uint64_t slice : {1ull, 2ull, 3ull, 8ull, 9ull, 250ull}) {
            auto search = std::make_unique<Search>();
            LimitSearchConfig config;
            config.run_start_steps = charge;
            search->start(kDampedTruck, ModelFeatures::nonlinear(), kHump, config);
            std::uint64_t spent = 0, calls = 0;
            while (search->status() == LimitStatus::running && calls < 100000000) {
                search->run(slice);
                ++calls;
                ASSERT_LE(search->spent() - spent, slice) << charge << " " << slice;
                ASSERT_GT(search->spent(), spent) << "no progress: " << charge << " " << slice;
                spent = search->spent();
            }
            EXPECT_EQ(search->status(), whole.status) << charge << " " << slice;
            EXPECT_EQ(search->limit_kmh(), whole.limit_kmh) << charge << " " << slice;
            EXPECT_EQ(search->steps(), whole.steps) << charge << " " << slice;
            EXPECT_EQ(search->runs(), whole.runs) << charge << " " << slice;
            // Each start after the first costs its charge, or all but a step of
            // an allowance too small for it.
            const std::uint64_t per_start = charge < slice ? charge : slice - 1;
            EXPECT_EQ(search->spent() - search->steps(), (whole.runs - 1) * per_start)
                << charge << " " << slice;
        }
    }
}

TEST(ComfortLimitSearch, LimitIsComfortableAndFirstOverIsNot) {
    const Result r = find(damped_example_truck(), kHump, UINT64_MAX);
    ASSERT_EQ(r.status, LimitStatus::found);
    EXPECT_LE(r.first_over_kmh - r.limit_kmh, 0.1);
    for (const auto& [speed, over] : {std::pair{r.limit_kmh, false}, std::pair{r.first_over_kmh, true}}) {
        auto run = std::make_unique<ComfortRun<double, 1024>>();
        ASSERT_EQ(
            run->start(damped_example_truck(), ModelFeatures::nonlinear(), kHump, speed, ComfortRunConfig{}),
            ComfortRunStatus::ok);
        run->advance(UINT64_MAX);
        EXPECT_EQ(run->peak_rcl_db() > kComfortLimitDb, over) << speed << " km/h: " << run->peak_rcl_db();
    }
}

TEST(ComfortLimitSearch, PaperCasesAreStableWhenDtIsHalved) {
    // The spec's section 12 obstacles with the paper's truck (all below range) and
    // the gentle hump with both trucks (found): halving dt moves none by 0.2 km/h.
    struct Case {
        VehicleParams truck;
        RoadSource<double> road;
    };
    const Case cases[] = {
        {paper_truck(), RoadSource<double>::trapezoid(0.1, 0.3, 0.1, 1.0)},
        {paper_truck(), RoadSource<double>::half_sine(0.1, 1.0, 1.0)},
        {paper_truck(), RoadSource<double>::half_sine(0.05, 1.0, 1.0)},
        {paper_truck(), kHump},
        {damped_example_truck(), kHump},
    };
    for (const Case& c : cases) {
        const Result coarse = find(c.truck, c.road, UINT64_MAX, 0.001);
        const Result fine = find(c.truck, c.road, UINT64_MAX, 0.0005);
        EXPECT_EQ(coarse.status, fine.status);
        EXPECT_LT(std::fabs(coarse.limit_kmh - fine.limit_kmh), 0.2)
            << coarse.limit_kmh << " vs " << fine.limit_kmh;
    }
}

TEST(ComfortLimitSearch, BadSetupIsInvalidNotACrash) {
    auto search = std::make_unique<Search>();
    VehicleParams bad = paper_truck();
    bad.sprung_mass_kg = -1.0;
    EXPECT_EQ(search->start(bad, ModelFeatures::nonlinear(), kHump, LimitSearchConfig{}),
              LimitStatus::invalid);
    EXPECT_EQ(search->run(1000), LimitStatus::invalid);
    EXPECT_EQ(search->run_status(), ComfortRunStatus::invalid_setup);
    LimitSearchConfig too_long_window;
    too_long_window.run.tau_s = 3.0;  // 3000 samples do not fit a capacity of 2048
    EXPECT_EQ(search->start(kPaperTruck, ModelFeatures::nonlinear(), kHump, too_long_window),
              LimitStatus::invalid);
    EXPECT_EQ(search->run_status(), ComfortRunStatus::window_not_fitting);
}

}  // namespace
}  // namespace halftruck
