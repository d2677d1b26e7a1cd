// The band search's logic on synthetic RCL(v) curves: only the grid speeds
// around the truck's, the spec's answer wherever nothing below the band is over.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "halftruck/speed_limit_sweep.hpp"

namespace halftruck {
namespace {

struct Outcome {
    LimitStatus status;
    double limit_kmh;
    double first_over_kmh;
    double lowest_tried_kmh;
    int runs;
    bool reached_top;
};

// The monitor's coarse sweep: 5, 15, ..., 125 km/h, then bisection to 0.5.
constexpr SweepConfig kCoarse{5.0, 125.0, 10.0, 0.5};

Outcome search(const std::function<double(double)>& rcl_db, SpeedBand band, SweepConfig config = kCoarse) {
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
    const Outcome whole = search(kRising, SpeedBand{});
    const Outcome band = search(kRising, {50.0, 70.0});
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
    const Outcome r = search(kRising, {80.0, 95.0});
    EXPECT_EQ(r.status, LimitStatus::over_band);
    EXPECT_EQ(r.runs, 1);  // 75 km/h only: the limit lies below it
    EXPECT_EQ(r.first_over_kmh, 75.0);
    EXPECT_EQ(r.limit_kmh, 75.0);
    // At v_lo it is the spec's below_range.
    EXPECT_EQ(search([](double) { return 120.0; }, {0.0, 20.0}).status, LimitStatus::below_range);
}

TEST(SpeedBandSweep, AComfortableBandEndsAtItsTopNotTheSweeps) {
    const Outcome r = search(kRising, {10.0, 30.0});
    EXPECT_EQ(r.status, LimitStatus::above_range);
    EXPECT_EQ(r.limit_kmh, 35.0);  // the grid speed at or above the band's end
    EXPECT_FALSE(r.reached_top);   // says nothing above 35 km/h
    EXPECT_EQ(r.runs, 4);          // 5, 15, 25, 35
    // A band reaching the sweep's top is the spec's above_range.
    const Outcome top = search([](double) { return 100.0; }, {100.0, 500.0});
    EXPECT_EQ(top.status, LimitStatus::above_range);
    EXPECT_EQ(top.limit_kmh, 125.0);
    EXPECT_TRUE(top.reached_top);
}

TEST(SpeedBandSweep, AResonanceBelowTheBandIsNotSeenThatIsWhatTheBandMeans) {
    // Over from 18 to 22 km/h only, and above 63 km/h.
    const auto resonance = [](double v) { return (v > 18.0 && v < 22.0) || v > 63.37 ? 114.0 : 110.0; };
    const Outcome coarse = search(resonance, SpeedBand{});
    EXPECT_NEAR(coarse.limit_kmh, 63.3, 0.5);  // the 10 km/h grid misses a 4 km/h resonance
    const Outcome fine = search(resonance, SpeedBand{}, {5.0, 125.0, 1.0, 0.1});
    EXPECT_LT(fine.limit_kmh, 19.0);
    const Outcome band = search(resonance, {50.0, 70.0}, {5.0, 125.0, 1.0, 0.1});
    EXPECT_EQ(band.status, LimitStatus::found);
    EXPECT_NEAR(band.limit_kmh, 63.3, 0.1);  // the band's own crossing
    EXPECT_EQ(band.lowest_tried_kmh, 50.0);  // the answer holds for speeds from 50 km/h
}

TEST(SpeedBandSweep, BandsOutsideTheGridClampToItAndBadBandsAreRefused) {
    EXPECT_EQ(search(kRising, {-50.0, -10.0}).lowest_tried_kmh, 5.0);
    const Outcome high = search(kRising, {900.0, 990.0});
    EXPECT_EQ(high.status, LimitStatus::over_band);
    EXPECT_EQ(high.first_over_kmh, 125.0);
    SpeedLimitSweep sweep;
    EXPECT_EQ(sweep.start(kCoarse, {std::nan(""), 10.0}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start(kCoarse, {20.0, 10.0}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start(kCoarse, {10.0, HUGE_VAL}), LimitStatus::invalid);
}

// Down from the top (the monitor's band): the upward sweep's answer, bit for
// bit, where comfort falls with speed; one run where the top is comfortable.
SpeedBand from_top(double from_kmh, double to_kmh) {
    SpeedBand b{from_kmh, to_kmh};
    b.from_top = true;
    return b;
}

TEST(SpeedBandSweep, DownFromTheTopFindsTheUpwardSweepsLimitBitForBit) {
    for (const SpeedBand up : {SpeedBand{50.0, 70.0}, SpeedBand{20.0, 100.0}, SpeedBand{60.0, 64.0}}) {
        const Outcome a = search(kRising, up);
        const Outcome b = search(kRising, from_top(up.from_kmh, up.to_kmh));
        ASSERT_EQ(a.status, LimitStatus::found) << up.from_kmh;
        EXPECT_EQ(b.status, a.status) << up.from_kmh;
        EXPECT_EQ(b.limit_kmh, a.limit_kmh) << up.from_kmh;
        EXPECT_EQ(b.first_over_kmh, a.first_over_kmh) << up.from_kmh;
        EXPECT_EQ(b.reached_top, a.reached_top) << up.from_kmh;
    }
    // Down to the first comfortable grid speed (55) and no lower: the slow runs are not asked.
    EXPECT_EQ(search(kRising, from_top(20.0, 70.0)).lowest_tried_kmh, 55.0);
    EXPECT_EQ(search(kRising, from_top(20.0, 100.0)).lowest_tried_kmh, 55.0);
    EXPECT_EQ(search(kRising, SpeedBand{20.0, 100.0}).lowest_tried_kmh, 15.0);
}

TEST(SpeedBandSweep, DownFromTheTopAComfortableTopIsTheAnswerInOneRun) {
    const Outcome up = search(kRising, {20.0, 45.0});
    const Outcome down = search(kRising, from_top(20.0, 45.0));
    ASSERT_EQ(up.status, LimitStatus::above_range);
    EXPECT_EQ(down.status, LimitStatus::above_range);
    EXPECT_EQ(down.limit_kmh, up.limit_kmh);  // 45 km/h: the band's top, comfortable
    EXPECT_EQ(down.runs, 1);
    EXPECT_EQ(up.runs, 4);  // 15, 25, 35, 45
}

TEST(SpeedBandSweep, DownFromTheTopEveryBandSpeedOverIsOverBand) {
    const Outcome down = search(kRising, from_top(80.0, 95.0));
    EXPECT_EQ(down.status, LimitStatus::over_band);
    EXPECT_EQ(down.limit_kmh, 75.0);  // the band's lowest, over: the limit lies below it
    EXPECT_EQ(down.first_over_kmh, 75.0);
    EXPECT_EQ(down.runs, 3);  // 95, 85, 75 (the grid speeds at the band's ends): each over
    // From the sweep's bottom: below_range, as upward.
    EXPECT_EQ(search([](double) { return 120.0; }, from_top(0.0, 30.0)).status, LimitStatus::below_range);
}

}  // namespace
}  // namespace halftruck
