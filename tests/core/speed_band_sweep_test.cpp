// The band search's logic on synthetic RCL(v) curves: only the grid speeds
// around the truck's, the spec's answer wherever nothing below the band is over.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "halftruck/limit/speed_limit_sweep.hpp"

namespace halftruck {
namespace {

struct BandOutcome {
    LimitStatus status;
    double limit_kmh;
    double first_over_kmh;
    double lowest_tried_kmh;
    int runs;
    bool reached_top;
};

// The monitor's coarse sweep: 5, 15, ..., 125 km/h, then bisection to 0.5.
constexpr SweepConfig kCoarse{5.0, 125.0, 10.0, 0.5};

BandOutcome search(const std::function<double(double)>& rcl_db, SpeedBand band,
                   SweepConfig config = kCoarse) {
    SpeedLimitSweep sweep;
    int runs = 0;
    double lowest = 1e9;
    sweep.start(config, band);
    while (sweep.status() == LimitStatus::running && runs < 10000) {
        const double v = sweep.next_speed_kmh();
        lowest = std::fmin(lowest, v);
        const double level = rcl_db(v);
        ++runs;
        sweep.report(level > 113.0, level);
    }
    return {sweep.status(), sweep.limit_kmh(), sweep.first_over_kmh(), lowest, runs, sweep.reached_top()};
}

const auto kRising = [](double v) { return 113.0 + 0.4 * (v - 63.37); };  // crosses at 63.37 km/h

TEST(SpeedBandSweep, ABandAroundTheCrossingFindsTheSpecsLimitWithFewerRuns) {
    const BandOutcome whole = search(kRising, SpeedBand{});
    const BandOutcome band = search(kRising, {50.0, 70.0});
    ASSERT_EQ(whole.status, LimitStatus::found);
    ASSERT_EQ(band.status, LimitStatus::found);
    // The same bisection between the same grid speeds: the same answer, bit for bit.
    EXPECT_EQ(band.limit_kmh, whole.limit_kmh);
    EXPECT_EQ(band.first_over_kmh, whole.first_over_kmh);
    // 45, 55, 65 and the bisection instead of 5 ... 65 and the bisection.
    EXPECT_EQ(whole.runs - band.runs, 4) << whole.runs << " vs " << band.runs;
    EXPECT_EQ(band.lowest_tried_kmh, 45.0);  // the grid speed at or below the band's start
}

TEST(SpeedBandSweep, TheBandsLowestOverIsOverBandAndNothingBelowIsRun) {
    const BandOutcome r = search(kRising, {80.0, 95.0});
    EXPECT_EQ(r.status, LimitStatus::over_band);
    EXPECT_EQ(r.runs, 1);  // 75 km/h only: the limit lies below it
    EXPECT_EQ(r.first_over_kmh, 75.0);
    EXPECT_EQ(r.limit_kmh, 75.0);
    // At v_lo it is the spec's below_range.
    EXPECT_EQ(search([](double) { return 120.0; }, {0.0, 20.0}).status, LimitStatus::below_range);
}

TEST(SpeedBandSweep, AComfortableBandEndsAtItsTopNotTheSweeps) {
    const BandOutcome r = search(kRising, {10.0, 30.0});
    EXPECT_EQ(r.status, LimitStatus::above_range);
    EXPECT_EQ(r.limit_kmh, 35.0);  // the grid speed at or above the band's end
    EXPECT_FALSE(r.reached_top);   // says nothing above 35 km/h
    EXPECT_EQ(r.runs, 4);          // 5, 15, 25, 35
    // A band reaching the sweep's top is the spec's above_range.
    const BandOutcome top = search([](double) { return 100.0; }, {100.0, 500.0});
    EXPECT_EQ(top.status, LimitStatus::above_range);
    EXPECT_EQ(top.limit_kmh, 125.0);
    EXPECT_TRUE(top.reached_top);
}

TEST(SpeedBandSweep, AResonanceBelowTheBandIsNotSeenThatIsWhatTheBandMeans) {
    // Over from 18 to 22 km/h only, and above 63 km/h.
    const auto resonance = [](double v) { return (v > 18.0 && v < 22.0) || v > 63.37 ? 114.0 : 110.0; };
    const BandOutcome coarse = search(resonance, SpeedBand{});
    EXPECT_NEAR(coarse.limit_kmh, 63.3, 0.5);  // the 10 km/h grid misses a 4 km/h resonance
    const BandOutcome fine = search(resonance, SpeedBand{}, {5.0, 125.0, 1.0, 0.1});
    EXPECT_LT(fine.limit_kmh, 19.0);
    const BandOutcome band = search(resonance, {50.0, 70.0}, {5.0, 125.0, 1.0, 0.1});
    EXPECT_EQ(band.status, LimitStatus::found);
    EXPECT_NEAR(band.limit_kmh, 63.3, 0.1);  // the band's own crossing
    EXPECT_EQ(band.lowest_tried_kmh, 50.0);  // the answer holds for speeds from 50 km/h
}

TEST(SpeedBandSweep, BandsOutsideTheGridClampToItAndBadBandsAreRefused) {
    EXPECT_EQ(search(kRising, {-50.0, -10.0}).lowest_tried_kmh, 5.0);
    const BandOutcome high = search(kRising, {900.0, 990.0});
    EXPECT_EQ(high.status, LimitStatus::over_band);
    EXPECT_EQ(high.first_over_kmh, 125.0);
    SpeedLimitSweep sweep;
    EXPECT_EQ(sweep.start(kCoarse, {std::nan(""), 10.0}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start(kCoarse, {20.0, 10.0}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start(kCoarse, {10.0, HUGE_VAL}), LimitStatus::invalid);
}

}  // namespace
}  // namespace halftruck
