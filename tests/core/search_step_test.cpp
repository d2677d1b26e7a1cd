// The look-ahead search's own step (MonitorCalibration::search_dt_s, issue 11):
// a longer step searches a window in a fifth of the steps and keeps its limits
// and the warnings, which is what lets an ECU's budget keep up at highway speed.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "halftruck/fixed_point/fixed_point.hpp"
#include "halftruck/monitor/comfort_monitor.hpp"
#include "halftruck/monitor/monitor_calibration.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::drive;
using test_support::hump;
using test_support::monitor_on;
using test_support::TestRoute;

MonitorCalibration with_search_step(double dt_s) {
    MonitorCalibration c = kDefaultMonitorCalibration;
    c.search_dt_s = dt_s;
    return c;
}

TEST(SearchStep, ALongerStepMustDivideTheTwinsBlock) {
    // The twin's block is 10 steps of 1 ms: 10 ms.
    for (double dt : {0.001, 0.002, 0.0025, 0.005, 0.01}) {
        const MonitorCalibration c = with_search_step(dt);
        EXPECT_TRUE(check_calibration(c).ok()) << dt;
        EXPECT_EQ(search_block_samples(c), static_cast<std::uint32_t>(0.01 / dt + 0.5)) << dt;
    }
    for (double dt : {0.003, 0.004, 0.02, 0.0, -0.005, 1e300}) {
        const MonitorCalibration c = with_search_step(dt);
        EXPECT_STREQ(check_calibration(c).field, "search_dt_s") << dt;
    }
    MonitorCalibration nan = with_search_step(0.0);
    nan.search_dt_s = std::numeric_limits<double>::quiet_NaN();
    EXPECT_STREQ(check_calibration(nan).field, "search_dt_s");
    // A block of 4 ms (rms_block_samples 4) takes 2 ms but not 5.
    MonitorCalibration four = with_search_step(0.002);
    four.rms_block_samples = 4;
    EXPECT_TRUE(check_calibration(four).ok());
    four.search_dt_s = 0.005;
    EXPECT_STREQ(check_calibration(four).field, "search_dt_s");
}

TEST(SearchStep, IsoWeightingNeedsTheSearchStepBelowFiveMilliseconds) {
    // The Wk filter's 100 Hz band edge must lie below the search's Nyquist frequency too.
    MonitorCalibration c = with_search_step(0.005);
    c.metric = ComfortMetric::iso2631;
    EXPECT_STREQ(check_calibration(c).field, "metric");
    c.search_dt_s = 0.0025;
    EXPECT_TRUE(check_calibration(c).ok());
}

// A test route with what the bundled route has: a gentle hump, a speed bump,
// a plateau and level road between.
double features(double x) {
    const double gentle = hump(0.06, 10.0, 80.0)(x);
    const double bump = hump(0.08, 3.5, 200.0)(x);
    double plateau = 0.0;
    if (x >= 300.0 && x < 301.5) plateau = 0.05 * (x - 300.0) / 1.5;
    if (x >= 301.5 && x < 304.5) plateau = 0.05;
    if (x >= 304.5 && x < 306.0) plateau = 0.05 * (306.0 - x) / 1.5;
    return gentle + bump + plateau;
}

struct Windows {
    std::vector<WindowLimit> limits;
    std::uint64_t steps = 0;
};

template <typename T>
Windows windows_of(const TestRoute& r, const MonitorCalibration& cal) {
    auto m = monitor_on<ComfortMonitor<T>>(r, cal);
    EXPECT_TRUE(m->ready());
    const auto& ahead = m->lookahead();
    auto search = std::make_unique<ComfortLimitSearch<T, kEcuRmsCapacity>>();
    Windows w;
    for (std::size_t k = 0; k < ahead.window_count(); ++k) {
        w.limits.push_back(ahead.search_alone(k, ahead.search_config(), *search));
        w.steps += w.limits.back().steps;
    }
    return w;
}

template <typename T>
class SearchStepLimits : public ::testing::Test {};
using Scalars = ::testing::Types<double, float, FixedScalar<>>;
TYPED_TEST_SUITE(SearchStepLimits, Scalars);

// Every window of the features' route searched alone with the search at
// 1 ms and at `dt_s`, judged by `metric`: the same status and the limit within
// the last halving of the calibration's bisection (10 km/h over 5 halvings:
// 0.3125 km/h), since near the limit a run's level moves by a few thousandths
// of a dB, and every run 1 ms / dt_s of the steps (each rounded up to a whole step).
template <typename T>
void expect_same_windows_in_fewer_steps(double dt_s, ComfortMetric metric) {
    const TestRoute r(400.0, features);
    MonitorCalibration fine_cal = with_search_step(0.001), coarse_cal = with_search_step(dt_s);
    fine_cal.metric = coarse_cal.metric = metric;
    const Windows fine = windows_of<T>(r, fine_cal);
    const Windows coarse = windows_of<T>(r, coarse_cal);
    ASSERT_EQ(fine.limits.size(), coarse.limits.size());
    int found = 0;
    for (std::size_t k = 0; k < fine.limits.size(); ++k) {
        EXPECT_EQ(fine.limits[k].status, coarse.limits[k].status) << "window " << k;
        EXPECT_NEAR(fine.limits[k].limit_kmh, coarse.limits[k].limit_kmh, 0.3125 + 1e-9) << "window " << k;
        if (fine.limits[k].status == LimitStatus::found) ++found;
    }
    EXPECT_GE(found, 6) << "the hump, the bump and the plateau, two windows each";
    const auto share = static_cast<std::uint64_t>(static_cast<double>(fine.steps) * 0.001 / dt_s);
    EXPECT_LT(coarse.steps, share + fine.steps / 100) << fine.steps << " at 1 ms";
}

TYPED_TEST(SearchStepLimits, FiveMillisecondsKeepEveryWindowsLimitInAFifthOfTheSteps) {
    expect_same_windows_in_fewer_steps<TypeParam>(0.005, ComfortMetric::rcl);
}

TYPED_TEST(SearchStepLimits, JudgedByIso2631TwoAndAHalfMillisecondsKeepEveryWindowsLimit) {
    // The Wk filter runs at the search's step: 2.5 ms (400 Hz) is the longest
    // that divides the 10 ms block below 5 ms.
    expect_same_windows_in_fewer_steps<TypeParam>(0.0025, ComfortMetric::iso2631);
}

// The ticks where the warning comes on and goes off.
std::vector<std::size_t> warning_edges(const std::vector<MonitorOutputs>& log) {
    std::vector<std::size_t> edges;
    for (std::size_t i = 1; i < log.size(); ++i)
        if (log[i].warning != log[i - 1].warning) edges.push_back(i);
    return edges;
}

TEST(SearchStep, OnAnEcusBudgetTheHumpIsWarnedForAsTheHostWarns) {
    // 30 km/h over the gentle hump (limit 25.3 km/h): the host's default (200
    // steps a tick, the search at 1 ms) against an ECU's 8 steps a tick, a run's
    // start charged 3, with the search at 5 ms. (With the search at 1 ms those 8
    // steps are not ready for the hump in time, and it is not warned for.)
    const TestRoute r(400.0, features);
    MonitorCalibration ecu = with_search_step(0.005);
    ecu.budget_steps_per_tick = 8;
    ecu.refine_steps_per_tick = 0;
    ecu.search_run_start_steps = 3;
    const auto cruise = [](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = t < 4000 ? 0.0 : 30.0;  // 4 s standing: the first windows searched
        in.odometer_m = t < 4000 ? 0.0 : (static_cast<double>(t) - 4000.0) * 1e-3 * 30.0 / 3.6;
        in.odometer_valid = true;
    };
    auto host = monitor_on<ComfortMonitor<FixedScalar<>>>(r, kDefaultMonitorCalibration);
    auto part = monitor_on<ComfortMonitor<FixedScalar<>>>(r, ecu);
    ASSERT_TRUE(host->ready());
    ASSERT_TRUE(part->ready());
    // 20 s: past the hump (80 to 90 m), before the speed bump's warning at 24 s.
    const auto a = drive(*host, 20.0, cruise);
    const auto b = drive(*part, 20.0, cruise);
    for (std::size_t i = 4000; i < b.size(); ++i)
        ASSERT_NE(b[i].limit_state, LimitState::not_ready) << "not ready while moving, tick " << i;
    const std::vector<std::size_t> on_off = warning_edges(a);
    const std::vector<std::size_t> part_on_off = warning_edges(b);
    ASSERT_EQ(on_off.size(), 2U) << "the host warns once for the hump";
    ASSERT_EQ(part_on_off.size(), 2U);
    EXPECT_LT(static_cast<double>(on_off[0] - 4000) * 1e-3 * 30.0 / 3.6, 80.0) << "warned before the hump";
    EXPECT_EQ(part_on_off[0], on_off[0]) << "the warning comes on at the same tick";
    // It goes off where the run's RMS fell back below the limit past the hump,
    // which the longer step places within a few centimetres (10 ticks: 8 cm).
    EXPECT_NEAR(static_cast<double>(part_on_off[1]), static_cast<double>(on_off[1]), 10.0);
}

}  // namespace
}  // namespace halftruck
