// The limit search's logic on synthetic RCL(v) curves (spec section 11).
#include "halftruck/limit/speed_limit_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace halftruck {
namespace {

struct SweepOutcome {
    LimitStatus status;
    double limit_kmh;
    double first_over_kmh;
    int runs;
};

SweepOutcome search(const std::function<double(double)>& rcl_db, SweepConfig config = {}) {
    SpeedLimitSweep sweep;
    int runs = 0;
    sweep.start(config);
    while (sweep.status() == LimitStatus::running && runs < 10000) {
        const double v = sweep.next_speed_kmh();
        const double level = rcl_db(v);
        ++runs;
        sweep.report(level > 113.0, level);
    }
    return {sweep.status(), sweep.limit_kmh(), sweep.first_over_kmh(), runs};
}

TEST(SpeedLimitSweep, MonotonicCurveFindsTheCrossingToATenthOfAKmh) {
    // RCL rises 0.4 dB per km/h and crosses 113 dB at 63.37 km/h.
    const double crossing = 63.37;
    const SweepOutcome r = search([&](double v) { return 113.0 + 0.4 * (v - crossing); });
    ASSERT_EQ(r.status, LimitStatus::found);
    EXPECT_LE(r.limit_kmh, crossing);
    EXPECT_GT(r.first_over_kmh, crossing);
    EXPECT_LE(crossing - r.limit_kmh, 0.1);
    EXPECT_LE(r.first_over_kmh - r.limit_kmh, 0.1);
}

TEST(SpeedLimitSweep, ResonanceBumpBelowTheTrueCrossingIsFound) {
    // A monotonic rise crossing at 90 km/h, plus a resonance near 41.5 km/h that
    // pokes over the limit for about a km/h: the first crossing is near 40.9 km/h.
    const auto curve = [](double v) {
        const double base = 100.0 + (v - 90.0) * 0.3 + 13.0;
        const double resonance = 30.0 * std::exp(-std::pow((v - 41.5) / 0.8, 2));
        return std::max(base, 95.0 + resonance);
    };
    // The resonance is over 113 dB where 30 exp(-((v-41.5)/0.8)^2) > 18: |v - 41.5| < 0.57.
    const double first_crossing = 41.5 - 0.8 * std::sqrt(std::log(30.0 / 18.0));
    const SweepOutcome r = search(curve);
    ASSERT_EQ(r.status, LimitStatus::found);
    EXPECT_NEAR(r.limit_kmh, first_crossing, 0.1);
    EXPECT_LE(r.limit_kmh, first_crossing);
    // Bisection alone over [5, 150] would have gone for the crossing at 90 km/h.
}

TEST(SpeedLimitSweep, NonMonotonicCurveThatDipsBackBelowStillStopsAtFirstCrossing) {
    // Over the limit from 20.3 to 35.6 km/h, comfortable again above: the limit is 20.3.
    const SweepOutcome r = search([](double v) { return (v > 20.3 && v < 35.6) ? 120.0 : 100.0; });
    ASSERT_EQ(r.status, LimitStatus::found);
    EXPECT_GT(r.limit_kmh, 20.2);
    EXPECT_LE(r.limit_kmh, 20.3);
}

TEST(SpeedLimitSweep, AboveAndBelowRange) {
    const SweepOutcome above = search([](double) { return 90.0; });
    EXPECT_EQ(above.status, LimitStatus::above_range);
    EXPECT_DOUBLE_EQ(above.limit_kmh, 150.0);
    EXPECT_EQ(above.runs, 146);  // 5, 6, ..., 150
    const SweepOutcome below = search([](double) { return 130.0; });
    EXPECT_EQ(below.status, LimitStatus::below_range);
    EXPECT_DOUBLE_EQ(below.limit_kmh, 5.0);
    EXPECT_EQ(below.runs, 1);
    // Exactly at the limit is comfortable ("RCL <= 113 dB").
    EXPECT_EQ(search([](double) { return 113.0; }).status, LimitStatus::above_range);
}

TEST(SpeedLimitSweep, InvalidConfigurationsAreRefused) {
    SpeedLimitSweep sweep;
    EXPECT_EQ(sweep.start({0.0, 150.0, 1.0, 0.1}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start({50.0, 40.0, 1.0, 0.1}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start({5.0, 150.0, 0.0, 0.1}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start({5.0, 150.0, 1.0, 0.0}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start({5.0, NAN, 1.0, 0.1}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start({5.0, 1e9, 1e-6, 0.1}), LimitStatus::invalid);  // unbounded work
    EXPECT_EQ(sweep.report(true, 120.0), LimitStatus::invalid);           // and stays so
}

}  // namespace
}  // namespace halftruck
