// A speed fault does not silence the accelerometer: the measured-RCL warning
// needs no speed and keeps working; a speed warning held through a speed fault
// ends after speed_fault_hold_s (issue 17, item 2).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "halftruck/monitor/comfort_monitor.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::drive;
using test_support::hump;
using test_support::monitor_on;
using test_support::TestRoute;

constexpr double kNaNSpeed = std::numeric_limits<double>::quiet_NaN();
// A sine of this amplitude has an RMS of 1.496 m/s^2: 123.5 dB.
const double kLoudAmplitudeMps2 = 1e-6 * std::pow(10.0, 123.5 / 20.0) * std::sqrt(2.0);

const TestRoute& flat_route_200m() {
    static const TestRoute r(200.0, [](double) { return 0.0; });
    return r;
}

MonitorCalibration with_accelerometer() {
    MonitorCalibration c;
    c.sweep = {10.0, 30.0, 10.0, 0.5};  // cheap searches: a flat road
    c.has_accelerometer = true;
    return c;
}

double loud(std::uint64_t tick) {
    return kLoudAmplitudeMps2 * std::sin(2.0 * 3.14159265358979 * 4.0 * static_cast<double>(tick) * 1e-3);
}

TEST(MonitorSpeedFault, MeasuredRclWarnsWithoutASpeed) {
    const MonitorCalibration cal = with_accelerometer();
    auto m = monitor_on(flat_route_200m(), cal);
    ASSERT_TRUE(m->ready());
    // The speed goes NaN at 2 s; the body shakes at 123.5 dB from 3 s.
    const auto log = drive(*m, 8.0, [](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = t < 2000 ? 20.0 : kNaNSpeed;
        in.acc_valid = true;
        in.acc_mps2 = t < 3000 ? 0.0 : loud(t);
    });
    for (std::size_t i = 0; i < 3000; ++i) ASSERT_FALSE(log[i].warning) << i;
    ASSERT_TRUE(log[7000].fault) << "the speed fault stays";
    // A whole 1 s window of shaking, then on: by 4.1 s, for the measured RCL.
    EXPECT_TRUE(log[4100].warning);
    EXPECT_EQ(log[4100].warning_reason, WarningReason::measured_rcl);
    EXPECT_NEAR(log[7000].measured_rcl_db, 123.5, 0.2);
    EXPECT_TRUE(log.back().warning);
}

TEST(MonitorSpeedFault, MeasuredWarningEndsWhenTheShakingStops) {
    const MonitorCalibration cal = with_accelerometer();
    auto m = monitor_on(flat_route_200m(), cal);
    // Shaking until 3 s, the speed NaN from 2 s: the warning was on when the
    // speed failed, and the vibration stops at 3 s.
    const auto log = drive(*m, 20.0, [](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = t < 2000 ? 20.0 : kNaNSpeed;
        in.acc_valid = true;
        in.acc_mps2 = t < 3000 ? loud(t) : 0.0;
    });
    ASSERT_TRUE(log[1999].warning);
    // The window empties within 1 s of the stop; the minimum on-time (2 s) has
    // passed long before: off by 4.1 s, and it stays off.
    for (std::size_t i = 4100; i < log.size(); ++i) ASSERT_FALSE(log[i].warning) << i;
}

TEST(MonitorSpeedFault, HeldSpeedWarningEndsAfterTheHoldTime) {
    static const TestRoute r(260.0, hump(0.06, 10.0, 200.0));  // limit about 25 km/h
    const MonitorCalibration& cal = kDefaultMonitorCalibration;
    auto m = monitor_on(r, cal);
    ASSERT_TRUE(m->ready());
    // 32 km/h: the warning comes on before the hump; find when, then make the
    // speed NaN from one second after that for the rest of the drive.
    const auto fine = drive(*m, 30.0, [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 32.0; });
    std::size_t on = 0;
    while (on < fine.size() && !fine[on].warning) ++on;
    ASSERT_LT(on, fine.size()) << "no warning at 32 km/h before a 25 km/h hump";
    const std::size_t fault_at = on + 1000;

    auto m2 = monitor_on(r, cal);
    const auto log = drive(*m2, 30.0, [&](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = t < fault_at ? 32.0 : kNaNSpeed;
    });
    const auto hold_ticks = static_cast<std::size_t>(cal.speed_fault_hold_s * 1000.0);
    // Held: a warning does not drop because the bus went quiet...
    EXPECT_TRUE(log[fault_at + hold_ticks - 100].warning);
    // ...but not for ever: off once the hold time is over, and off to the end.
    for (std::size_t i = fault_at + hold_ticks + 10; i < log.size(); ++i) ASSERT_FALSE(log[i].warning) << i;
}

}  // namespace
}  // namespace halftruck

namespace halftruck {
namespace {

// The monitor's set-up refuses, naming the field, the calibrations issue 17
// showed could not work: a sweep top the fixed-point velocity cannot hold
// (windows' limits came out 0: 14.8 s of false warning over a 3 mm bump), a
// bisection that never ends, windows that do not overlap (a 9 m look-ahead
// under min_lookahead_m), a minimum look-ahead the ring cannot serve.
TEST(MonitorSetup, RefusesCalibrationsThatCannotWork) {
    const test_support::TestRoute r(200.0, [](double) { return 0.0; });
    const auto field_of = [&](const MonitorCalibration& c, bool fixed) -> std::string {
        MonitorSetup s;
        if (fixed) {
            auto m = std::make_unique<ComfortMonitor<FixedScalar<SaturateOnOverflow>>>();
            s = m->initialize(damped_example_truck(), ModelFeatures::nonlinear(), r.route, c);
        } else {
            auto m = std::make_unique<ComfortMonitor<double>>();
            s = m->initialize(damped_example_truck(), ModelFeatures::nonlinear(), r.route, c);
        }
        if (s.ok()) return "ok";
        EXPECT_EQ(s.status, MonitorStatus::invalid_calibration);
        return s.calibration_field != nullptr ? s.calibration_field : "?";
    };
    MonitorCalibration fast;
    fast.sweep.v_hi_kmh = 300.0;
    fast.max_speed_kmh = 150.0;
    EXPECT_EQ(field_of(fast, true), "sweep.v_hi_kmh");
    EXPECT_EQ(field_of(fast, false), "ok");  // double holds it
    MonitorCalibration fine;
    fine.sweep.resolution_kmh = 2e-15;
    EXPECT_EQ(field_of(fine, false), "sweep.resolution_kmh");
    MonitorCalibration apart;
    apart.window_hop_m = apart.window_length_m;
    EXPECT_EQ(field_of(apart, false), "window_hop_m");
    MonitorCalibration far;
    far.min_lookahead_m = 500.0;  // 14 windows of 30 m less a wheelbase: 415 m at most
    EXPECT_EQ(field_of(far, false), "min_lookahead_m");
    EXPECT_EQ(field_of(kDefaultMonitorCalibration, true), "ok");
}

}  // namespace
}  // namespace halftruck
