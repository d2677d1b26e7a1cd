// Fault injection: each bad input gives its own fault reason on the tick it
// arrives, and the fault clears by itself once good inputs have been back for
// the recovery time. Run under UBSan: NaN, infinities and huge values reach no
// undefined behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "halftruck/monitor/comfort_monitor.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::drive;
using test_support::monitor_on;
using test_support::TestRoute;

const TestRoute& flat_route_100m() {
    static const TestRoute r(100.0, [](double) { return 0.0; });
    return r;
}

// Cheap searches: the faults do not need the look-ahead.
MonitorCalibration calibration(bool accelerometer, bool load_sensor = false) {
    MonitorCalibration c;
    c.sweep = {10.0, 30.0, 10.0, 0.5};
    c.has_accelerometer = accelerometer;
    c.has_load_sensor = load_sensor;
    return c;
}

struct Seen {
    std::int64_t first_tick = -1;  // the fault first reported
    std::int64_t last_tick = -1;   // and last
};

Seen seen(const std::vector<MonitorOutputs>& log, FaultReason r) {
    Seen s;
    for (std::size_t i = 0; i < log.size(); ++i) {
        if (!(log[i].fault_bits & fault_bit(r))) continue;
        if (s.first_tick < 0) s.first_tick = static_cast<std::int64_t>(i);
        s.last_tick = static_cast<std::int64_t>(i);
    }
    return s;
}

// A fault injected on ticks [1000, 1200): reported from tick 1000, cleared one
// recovery time (1 s) after the last bad tick; nothing else faulted.
void expect_fault_and_recovery(FaultReason reason, bool accelerometer,
                               const std::function<void(MonitorInputs&)>& inject,
                               std::int64_t settle_ticks = 0, bool load_sensor = false) {
    const MonitorCalibration cal = calibration(accelerometer, load_sensor);
    auto m = monitor_on(flat_route_100m(), cal);
    ASSERT_TRUE(m->ready());
    const auto log = drive(*m, 3.0, [&](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = 20.0;
        in.acc_valid = true;
        in.acc_mps2 = 0.1 * std::sin(static_cast<double>(t) * 0.01);
        in.load_valid = true;
        in.sprung_mass_kg = 7000.0;
        if (t >= 1000 && t < 1200) inject(in);
    });
    const Seen s = seen(log, reason);
    EXPECT_EQ(s.first_tick, 1000) << fault_reason_name(reason);
    EXPECT_GE(s.last_tick, 1199 + 1000 - 1) << fault_reason_name(reason);  // clear at 1199 + 1000
    EXPECT_LE(s.last_tick, 1199 + 1000 - 1 + settle_ticks) << fault_reason_name(reason);
    EXPECT_EQ(log[1000].fault_reason, reason);
    EXPECT_TRUE(log[1500].fault);
    EXPECT_FALSE(log.back().fault) << fault_reason_name(log.back().fault_reason);
    for (std::size_t i = 0; i < 1000; ++i) ASSERT_FALSE(log[i].fault) << i;
    for (const auto& o : log) {
        ASSERT_TRUE(std::isfinite(o.front_x_m));
        ASSERT_TRUE(std::isfinite(o.speed_kmh));
        ASSERT_TRUE(std::isfinite(o.predicted_acc_mps2));
    }
}

TEST(MonitorFaults, SpeedNotValid) {
    expect_fault_and_recovery(FaultReason::speed_invalid, false,
                              [](MonitorInputs& in) { in.speed_valid = false; });
}
TEST(MonitorFaults, SpeedNaN) {
    expect_fault_and_recovery(FaultReason::speed_not_finite, false,
                              [](MonitorInputs& in) { in.speed_kmh = std::nan(""); });
}
TEST(MonitorFaults, SpeedInfinite) {
    expect_fault_and_recovery(FaultReason::speed_not_finite, false, [](MonitorInputs& in) {
        in.speed_kmh = -std::numeric_limits<double>::infinity();
    });
}
TEST(MonitorFaults, SpeedNegative) {
    expect_fault_and_recovery(FaultReason::speed_negative, false,
                              [](MonitorInputs& in) { in.speed_kmh = -3.0; });
}
TEST(MonitorFaults, SpeedHuge) {
    expect_fault_and_recovery(FaultReason::speed_implausible, false,
                              [](MonitorInputs& in) { in.speed_kmh = 1e300; });
}
TEST(MonitorFaults, SpeedJumps) {
    // 20 -> 90 km/h from one 10 ms frame to the next: 1900 m/s^2.
    // The speed used follows at the truck's best rate meanwhile, so coming back
    // down is a jump too for a few frames.
    expect_fault_and_recovery(
        FaultReason::speed_jump, false, [](MonitorInputs& in) { in.speed_kmh = 90.0; }, 100);
}
TEST(MonitorFaults, AccelerometerMissing) {
    expect_fault_and_recovery(FaultReason::acc_missing, true,
                              [](MonitorInputs& in) { in.acc_valid = false; });
}
TEST(MonitorFaults, AccelerometerNaN) {
    expect_fault_and_recovery(FaultReason::acc_not_finite, true,
                              [](MonitorInputs& in) { in.acc_mps2 = std::nan(""); });
}
TEST(MonitorFaults, AccelerometerHuge) {
    expect_fault_and_recovery(FaultReason::acc_implausible, true,
                              [](MonitorInputs& in) { in.acc_mps2 = -1e200; });
}

// The bus's reasons (J1939, docs/can.md): each its own fault, not speed_invalid
// as well (which would come first by priority).
TEST(MonitorFaults, SpeedErrorIndicator) {
    expect_fault_and_recovery(FaultReason::speed_error, false, [](MonitorInputs& in) {
        in.speed_valid = false;
        in.speed_error = true;
    });
}
TEST(MonitorFaults, SpeedMessageTimedOut) {
    expect_fault_and_recovery(FaultReason::speed_timeout, false, [](MonitorInputs& in) {
        in.speed_valid = false;
        in.speed_timeout = true;
    });
}
TEST(MonitorFaults, LoadNotAvailable) {
    expect_fault_and_recovery(
        FaultReason::load_missing, false, [](MonitorInputs& in) { in.load_valid = false; }, 0, true);
}
TEST(MonitorFaults, LoadErrorIndicator) {
    expect_fault_and_recovery(
        FaultReason::load_error, false,
        [](MonitorInputs& in) {
            in.load_valid = false;
            in.load_error = true;
        },
        0, true);
}
TEST(MonitorFaults, LoadMessageTimedOut) {
    expect_fault_and_recovery(
        FaultReason::load_timeout, false,
        [](MonitorInputs& in) {
            in.load_valid = false;
            in.load_timeout = true;
        },
        0, true);
}

// Without a load sensor the load's state is no fault: the map reads the calibrated mass.
TEST(MonitorFaults, NoLoadSensorNoLoadFault) {
    const MonitorCalibration cal = calibration(false, false);
    auto m = monitor_on(flat_route_100m(), cal);
    const auto log = drive(*m, 1.0, [](std::uint64_t, MonitorInputs& in) {
        in.speed_kmh = 20.0;
        in.load_valid = false;
        in.load_timeout = true;
    });
    EXPECT_FALSE(log.back().fault) << fault_reason_name(log.back().fault_reason);
}

TEST(MonitorFaults, NoAccelerometerNoAccFault) {
    const MonitorCalibration cal = calibration(false);
    auto m = monitor_on(flat_route_100m(), cal);
    const auto log = drive(*m, 1.0, [](std::uint64_t, MonitorInputs& in) {
        in.speed_kmh = 20.0;
        in.acc_valid = false;
    });
    EXPECT_FALSE(log.back().fault);
    EXPECT_FALSE(log.back().measured_rcl_valid);
}

TEST(MonitorFaults, SpeedStuck) {
    // The frame counter stops at tick 1000 for 3 s: stale after the 2 s timeout.
    const MonitorCalibration cal = calibration(false);
    auto m = monitor_on(flat_route_100m(), cal);
    const auto log = drive(*m, 6.0, [](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = 20.0;
        if (t >= 1000 && t < 4000) in.speed_frame = 100;
    });
    const Seen s = seen(log, FaultReason::speed_stale);
    EXPECT_EQ(s.first_tick, 3001);  // more than 2 s after the frame of tick 1000
    EXPECT_EQ(s.last_tick, 3999 + 1000 - 1);
    EXPECT_FALSE(log.back().fault);
    // Position went on with the last good speed meanwhile.
    EXPECT_NEAR(log.back().front_x_m, 20.0 / 3.6 * 6.0, 0.05);
}

TEST(MonitorFaults, LateTickAndClockBackwards) {
    const MonitorCalibration cal = calibration(false);
    auto m = monitor_on(flat_route_100m(), cal);
    std::vector<MonitorOutputs> log;
    std::uint64_t t_us = 0;
    for (int i = 0; i < 4000; ++i) {
        t_us += i == 1000 ? 5000 : 1000;  // one tick 4 ms late
        MonitorInputs in;
        in.time_us = i == 2500 ? t_us - 3000 : t_us;  // and one clock reading 3 ms back
        in.speed_kmh = 30.0;
        in.speed_valid = true;
        in.speed_frame = static_cast<std::uint32_t>(i / 10);
        log.push_back(m->step(in));
        ASSERT_LE(log.back().steps_this_tick, kDefaultMonitorCalibration.budget_steps_per_tick);
    }
    EXPECT_EQ(log[1000].fault_reason, FaultReason::tick_late);
    EXPECT_EQ(log[1000].twin_steps_this_tick, 5u);  // the twin catches the time up
    EXPECT_FALSE(log[999].fault);
    EXPECT_FALSE(log[2200].fault);
    // The reading 3 ms back is a clock that jumped, not a late tick; the tick
    // after it, 4 ms on from that reading, is late.
    EXPECT_EQ(log[2500].fault_reason, FaultReason::clock_jump);
    EXPECT_EQ(log[2500].fault_bits & fault_bit(FaultReason::tick_late), 0u);
    EXPECT_NE(log[2501].fault_bits & fault_bit(FaultReason::tick_late), 0u);
    EXPECT_FALSE(log.back().fault);
    // A late tick is a report, not a speed fault: the warning logic runs on.
    EXPECT_EQ(log[1000].fault_bits & kSpeedFaultBits, 0u);
}

TEST(MonitorFaults, WarningHeldWhileSpeedIsUnknown) {
    static const TestRoute r(160.0, test_support::hump(0.06, 10.0, 100.0));
    auto m = monitor_on(r, kDefaultMonitorCalibration);
    // Too fast for the hump: warned; then the speed goes invalid before the hump.
    const auto log = drive(*m, 14.0, [](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = 32.0;
        if (t >= 9000 && t < 10000) in.speed_valid = false;
    });
    ASSERT_TRUE(log[8999].warning);
    for (std::size_t i = 9000; i < 10500; ++i) ASSERT_TRUE(log[i].warning) << i;  // held, not dropped
}

}  // namespace
}  // namespace halftruck
