// Calibrations and search configurations that cannot work are refused, naming
// the field (issue 17): a bisection finer than the arithmetic (it never ended),
// a sweep top or a speed limit beyond the scalar's velocity range (fixed point's
// window limits became 0), windows that do not overlap, and a look-ahead the
// ring of windows cannot serve.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "halftruck/limit/comfort_limit_search.hpp"
#include "halftruck/limit/speed_limit_sweep.hpp"
#include "halftruck/monitor/calibration_range.hpp"
#include "halftruck/monitor/lookahead_fit.hpp"
#include "halftruck/monitor/lookahead_limits.hpp"
#include "halftruck/monitor/monitor_calibration.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::TestRoute;

TEST(CalibrationRefusal, SweepFinerThanTheFloorIsRefused) {
    SpeedLimitSweep sweep;
    // 2e-15 km/h is below the spacing of doubles at 150 km/h: bisection never got there.
    EXPECT_EQ(sweep.start({5.0, 150.0, 1.0, 2e-15}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start({5.0, 150.0, 1.0, 0.999e-3}), LimitStatus::invalid);
    EXPECT_EQ(sweep.start({5.0, 150.0, 1.0, kMinResolutionKmh}), LimitStatus::running);
    EXPECT_EQ(check_sweep({5.0, 150.0, 1.0, 2e-15}), SweepField::resolution_kmh);
    EXPECT_STREQ(sweep_field_name(check_sweep({5.0, 150.0, 1.0, 2e-15})), "resolution_kmh");
}

TEST(CalibrationRefusal, SweepTopAboveTheBoundIsRefused) {
    SpeedLimitSweep sweep;
    EXPECT_EQ(sweep.start({5.0, 1000.0, 1.0, 0.1}), LimitStatus::running);
    EXPECT_EQ(sweep.start({5.0, 1000.5, 1.0, 0.1}), LimitStatus::invalid);
    EXPECT_EQ(check_sweep({5.0, 1e6, 100.0, 0.1}), SweepField::v_hi_kmh);
}

TEST(CalibrationRefusal, BisectionAtTheFinestResolutionOverTheWidestStepEndsWithinTwentyHalvings) {
    // One step of 999 km/h from 0.5 to 999.5, the limit at an irrational speed.
    const double limit = 100.0 * std::sqrt(2.0);
    SpeedLimitSweep sweep;
    ASSERT_EQ(sweep.start({0.5, 999.5, 999.0, kMinResolutionKmh}), LimitStatus::running);
    int reports = 0;
    while (sweep.status() == LimitStatus::running && reports < 1000) {
        sweep.report(sweep.next_speed_kmh() > limit, 0.0);
        ++reports;
    }
    EXPECT_EQ(sweep.status(), LimitStatus::found);
    EXPECT_LE(sweep.halvings(), 20);
    EXPECT_LE(sweep.halvings(), kMaxBisectionHalvings);
    EXPECT_LE(sweep.first_over_kmh() - sweep.limit_kmh(), kMinResolutionKmh);
    EXPECT_LE(sweep.limit_kmh(), limit);
    EXPECT_GT(sweep.first_over_kmh(), limit);
}

TEST(CalibrationRefusal, CheckCalibrationNamesTheSweepFieldThatCannotWork) {
    MonitorCalibration c;
    c.sweep.resolution_kmh = 2e-15;
    EXPECT_STREQ(check_calibration(c).field, "sweep.resolution_kmh");
    c.sweep.resolution_kmh = 1e-3;
    EXPECT_TRUE(check_calibration(c).ok());
    c.sweep = {5.0, 2000.0, 10.0, 0.5};
    EXPECT_STREQ(check_calibration(c).field, "sweep.v_hi_kmh");
    c.sweep = {5.0, 125.0, 0.1, 0.5};  // 1200 sweep speeds: more than a window may take
    EXPECT_STREQ(check_calibration(c).field, "sweep.sweep_step_kmh");
}

TEST(CalibrationRefusal, WindowsThatDoNotOverlapAreRefused) {
    MonitorCalibration c;
    c.window_hop_m = c.window_length_m;  // no run-up before an obstacle at a window's start
    EXPECT_STREQ(check_calibration(c).field, "window_hop_m");
    c.window_hop_m = 0.99 * c.window_length_m;
    EXPECT_TRUE(check_calibration(c).ok());
}

TEST(CalibrationRefusal, SpeedsBeyondTheFixedPointVelocityRangeAreRefusedForFixedPointOnly) {
    using FixedFamily = FixedScalar<>;
    EXPECT_TRUE(check_calibration_for<FixedFamily>(kDefaultMonitorCalibration).ok());
    MonitorCalibration c;
    c.sweep = {5.0, 240.0, 10.0, 0.5};  // sweep speeds up to 235 km/h: fixed point holds 230.4
    EXPECT_TRUE(check_calibration(c).ok());
    EXPECT_STREQ(check_calibration_for<FixedFamily>(c).field, "sweep.v_hi_kmh");
    EXPECT_TRUE(check_calibration_for<double>(c).ok());
    EXPECT_TRUE(check_calibration_for<float>(c).ok());
    c.sweep = {5.0, 230.0, 10.0, 0.5};
    EXPECT_TRUE(check_calibration_for<FixedFamily>(c).ok());
    c.max_speed_kmh = 240.0;  // the twin would run at speeds its format cannot hold
    EXPECT_STREQ(check_calibration_for<FixedFamily>(c).field, "max_speed_kmh");
    EXPECT_TRUE(check_calibration_for<double>(c).ok());
    c.max_speed_kmh = 230.0;
    EXPECT_TRUE(check_calibration_for<FixedFamily>(c).ok());
    // The scalar-free checks come first.
    c.warning_margin_kmh = -1.0;
    EXPECT_STREQ(check_calibration_for<FixedFamily>(c).field, "warning_margin_kmh");
}

TEST(CalibrationRefusal, TheSweepCheckIsWhereAFixedPointSearchFails) {
    // A 3 mm bump: comfortable at every speed. A sweep the check refuses fails in
    // fixed point at its first run beyond 230.4 km/h; one it accepts ends.
    const TestRoute r(40.0, test_support::hump(0.003, 2.0, 20.0));
    const auto road = RoadSource<FixedScalar<>>::route(&r.route, RoadPosition(r.route.begin_m),
                                                       RoadPosition(r.route.end_m()));
    const VehicleParams truck = damped_example_truck();  // the search keeps it by address
    const auto search_with = [&](const SweepConfig& sweep) {
        LimitSearchConfig config;
        config.sweep = sweep;
        auto s = std::make_unique<ComfortLimitSearch<FixedScalar<>, 1000>>();
        s->start(truck, ModelFeatures::nonlinear(), road, config);
        while (s->run(1000000) == LimitStatus::running) {
        }
        return s->status();
    };
    const SweepConfig refused{5.0, 260.0, 25.0, 0.5};   // runs 255 km/h
    const SweepConfig accepted{5.0, 230.0, 25.0, 0.5};  // runs 230 km/h at most
    EXPECT_FALSE(sweep_fits<FixedScalar<>>(refused));
    EXPECT_EQ(search_with(refused), LimitStatus::invalid);
    EXPECT_TRUE(sweep_fits<FixedScalar<>>(accepted));
    EXPECT_NE(search_with(accepted), LimitStatus::invalid);
}

TEST(CalibrationRefusal, LookaheadTheRingCannotServeIsRefused) {
    MonitorCalibration c;                                             // min_lookahead_m 20
    const double wheelbase_m = damped_example_truck().wheelbase_m();  // 5 m
    EXPECT_TRUE(check_lookahead_fits(c, 16, wheelbase_m).ok());
    EXPECT_TRUE(check_lookahead_fits(c, 3, wheelbase_m).ok());  // 30 - 5 = 25 m
    c.window_length_m = c.window_hop_m = 14.0;                  // 9 m served, 20 m asked
    EXPECT_STREQ(check_lookahead_fits(c, 3, wheelbase_m).field, "min_lookahead_m");
    c.window_length_m = 28.0;
    c.window_hop_m = 25.0;  // 20 m exactly
    EXPECT_TRUE(check_lookahead_fits(c, 3, wheelbase_m).ok());
    c.min_lookahead_m = 20.01;
    EXPECT_STREQ(check_lookahead_fits(c, 3, wheelbase_m).field, "min_lookahead_m");
    EXPECT_STREQ(check_lookahead_fits(c, 2, wheelbase_m).field, "min_lookahead_m");
    EXPECT_STREQ(check_lookahead_fits(c, 16, std::nan("")).field, "min_lookahead_m");
}

// The check says what the ring itself serves (hops on the route's grid).
template <std::size_t Capacity>
void expect_check_matches_the_ring(double hop_m, double length_m, double min_lookahead_m) {
    const TestRoute r(2000.0, [](double) { return 0.0; });
    MonitorCalibration c;
    c.window_hop_m = hop_m;
    c.window_length_m = length_m;
    c.min_lookahead_m = min_lookahead_m;
    const VehicleParams truck = damped_example_truck();
    auto ahead = std::make_unique<LookaheadLimits<double, 100, Capacity>>();
    ASSERT_TRUE(ahead->initialize(truck, ModelFeatures::nonlinear(), r.route, c));
    const bool served = min_lookahead_m <= ahead->max_lookahead_m(truck.wheelbase_m());
    EXPECT_EQ(check_lookahead_fits(c, Capacity, truck.wheelbase_m()).ok(), served)
        << Capacity << " windows, hop " << hop_m << ", min look-ahead " << min_lookahead_m;
}

TEST(CalibrationRefusal, LookaheadCheckAgreesWithTheRing) {
    expect_check_matches_the_ring<3>(14.0, 14.0, 20.0);  // the 9 m
    expect_check_matches_the_ring<3>(14.0, 28.0, 9.0);
    expect_check_matches_the_ring<3>(14.0, 28.0, 9.05);
    expect_check_matches_the_ring<3>(30.0, 60.0, 20.0);
    expect_check_matches_the_ring<4>(10.0, 20.0, 15.0);
    expect_check_matches_the_ring<4>(10.0, 20.0, 15.05);
    expect_check_matches_the_ring<16>(30.0, 60.0, 20.0);
    expect_check_matches_the_ring<16>(30.0, 60.0, 415.0);
    expect_check_matches_the_ring<16>(30.0, 60.0, 415.5);
}

}  // namespace
}  // namespace halftruck
