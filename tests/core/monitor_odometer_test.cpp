// Odometer jumps and coarse odometers (issue 17, item 3). Before the fix the
// windows behind the rear axle were dropped for good: after a jump from 400 m
// back to 260 m the hump at 300 m was reported "ready" at the sweep's top; and
// a 5 m odometer swung the twin's speed from 0 to its maximum within a tick.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "halftruck/monitor/comfort_monitor.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::drive;
using test_support::hump;
using test_support::monitor_on;
using test_support::TestRoute;

constexpr double kHumpM = 300.0;  // a 6 cm hump 10 m long: limit about 25 km/h

const TestRoute& route() {
    static const TestRoute r(500.0, hump(0.06, 10.0, kHumpM));
    return r;
}

// Whether a tick says the road over the hump is comfortable at a speed above
// its limit. The limit applies from the hump's onset (where it rises 2 mm, some
// 0.1 m in: 0.5 m leaves room) to where the run over it went over (the front axle on its top).
bool hides_the_hump(const MonitorOutputs& o) {
    const bool hump_ahead = o.front_x_m <= kHumpM + 4.0 && o.front_x_m + o.lookahead_m >= kHumpM + 0.5;
    return hump_ahead && o.limit_state == LimitState::ready && o.limit_ahead_kmh > 27.0;
}

TEST(MonitorOdometer, AJumpBackSearchesTheWindowsAgain) {
    auto m = monitor_on(route(), kDefaultMonitorCalibration);
    ASSERT_TRUE(m->ready());
    // 15 km/h with the odometer from 380 m; at 6 s it jumps back to 260 m.
    const double mps = 15.0 / 3.6;
    const auto log = drive(*m, 20.0, [&](std::uint64_t t, MonitorInputs& in) {
        const double s = static_cast<double>(t) * 1e-3;
        in.speed_kmh = 15.0;
        in.odometer_valid = true;
        in.odometer_m = s < 6.0 ? 380.0 + mps * s : 260.0 + mps * (s - 6.0);
    });
    EXPECT_EQ(m->odometer_jumps(), 1u);
    EXPECT_GE(m->lookahead().reseeds(), 1u);
    double lowest = 1e9;
    for (std::size_t i = 6000; i < log.size(); ++i) {
        ASSERT_FALSE(hides_the_hump(log[i])) << "tick " << i << " at " << log[i].front_x_m << " m: ready at "
                                             << log[i].limit_ahead_kmh << " km/h";
        if (log[i].limit_known && log[i].front_x_m + log[i].lookahead_m >= kHumpM)
            lowest = std::min(lowest, log[i].limit_ahead_kmh);
    }
    // Searched again: the hump's limit is back before the truck reaches it.
    EXPECT_NEAR(lowest, 25.3, 0.8);
}

TEST(MonitorOdometer, AJumpForwardPastTheRingIsNotReadyTillSearched) {
    auto m = monitor_on(route(), kDefaultMonitorCalibration);
    const double mps = 15.0 / 3.6;
    const auto log = drive(*m, 12.0, [&](std::uint64_t t, MonitorInputs& in) {
        const double s = static_cast<double>(t) * 1e-3;
        in.speed_kmh = 15.0;
        in.odometer_valid = true;
        in.odometer_m = s < 3.0 ? 20.0 + mps * s : 270.0 + mps * (s - 3.0);
    });
    EXPECT_EQ(m->odometer_jumps(), 1u);
    for (std::size_t i = 3000; i < log.size(); ++i) ASSERT_FALSE(hides_the_hump(log[i])) << "tick " << i;
    EXPECT_NEAR(log[3000].front_x_m, 270.0, 0.01);
}

// Predicted RCL over the hump at 30 km/h, the position from an odometer of the
// given resolution (0: exact), truncated as a bus signal is.
double peak_predicted_rcl(double resolution_m) {
    auto m = monitor_on(route(), kDefaultMonitorCalibration);
    const double mps = 30.0 / 3.6;
    const auto log = drive(*m, 45.0, [&](std::uint64_t t, MonitorInputs& in) {
        const double x = 10.0 + mps * static_cast<double>(t) * 1e-3;
        in.speed_kmh = 30.0;
        in.odometer_valid = true;
        in.odometer_m = resolution_m > 0.0 ? resolution_m * std::floor(x / resolution_m) : x;
    });
    double peak = -1e9;
    for (const auto& o : log) peak = std::max(peak, o.predicted_rcl_db);
    return peak;
}

TEST(MonitorOdometer, ACoarseOdometerMovesTheTwinSmoothly) {
    const double exact = peak_predicted_rcl(0.0);
    EXPECT_GT(exact, 113.0);  // the hump at 30 km/h is uncomfortable
    // The twin's RCL with a 1 m and a 5 m odometer within 1 dB of the exact one
    // (was 6 dB high: the twin's speed swung to its maximum at each step).
    EXPECT_NEAR(peak_predicted_rcl(1.0), exact, 1.0);
    EXPECT_NEAR(peak_predicted_rcl(5.0), exact, 1.0);
}

}  // namespace
}  // namespace halftruck
