// Grades and crests (issue 17, item 1): a constant grade is a rigid rotation of
// the truck's world, so a road's comfort must not depend on it, and a gentle
// vertical curve must not look like an obstacle. Before the fix every window
// on a grade began with a kink the truck never meets: a smooth road with a 2 %
// grade gave limits of 25 km/h, and a 3 % climb into a 2 000 m crest 16.6 km/h.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "halftruck/monitor/comfort_monitor.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::drive;
using test_support::monitor_on;
using test_support::TestRoute;

// A smooth random road: ISO 8608 class A at a quarter of its amplitude
// (G_d(n0) = 16e-6 m^3 / 16), a sum of sinusoids over 0.011..2.83 cycles/m.
std::function<double(double)> smooth_road(double grade) {
    auto lines = std::make_shared<std::vector<std::array<double, 3>>>();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * 3.14159265358979);
    const double n0 = 0.1, g0 = 16e-6 / 16.0;
    const int count = 200;
    const double lo = std::log(0.011), hi = std::log(2.83);
    for (int i = 0; i < count; ++i) {
        const double n = std::exp(lo + (hi - lo) * (i + 0.5) / count);
        const double dn = n * (hi - lo) / count;
        const double amplitude = std::sqrt(2.0 * g0 * std::pow(n / n0, -2.0) * dn);
        lines->push_back({n, amplitude, phase(rng)});
    }
    return [lines, grade](double x) {
        double z = grade * x;
        for (const auto& l : *lines) z += l[1] * std::sin(2.0 * 3.14159265358979 * l[0] * x + l[2]);
        return z;
    };
}

struct WindowLimits {
    std::vector<LimitStatus> status;
    std::vector<double> limit_kmh;
};

// Every window of the route searched alone, with the monitor's calibration.
WindowLimits window_limits(const TestRoute& r, const MonitorCalibration& cal) {
    auto m = monitor_on(r, cal);
    EXPECT_TRUE(m->ready());
    const auto& ahead = m->lookahead();
    const LimitSearchConfig& config = ahead.search_config();
    auto search = std::make_unique<ComfortLimitSearch<double, kEcuRmsCapacity>>();
    WindowLimits w;
    for (std::size_t k = 0; k < ahead.window_count(); ++k) {
        const WindowLimit l = ahead.search_alone(k, config, *search);
        w.status.push_back(l.status);
        w.limit_kmh.push_back(l.limit_kmh);
    }
    return w;
}

TEST(MonitorGrade, AGradeChangesNoWindowsLimit) {
    const TestRoute level(300.0, smooth_road(0.0));
    const WindowLimits base = window_limits(level, kDefaultMonitorCalibration);
    for (LimitStatus s : base.status) ASSERT_EQ(s, LimitStatus::above_range) << "the level road has a limit";
    for (double grade : {0.01, 0.02}) {
        // 0.1 mm counts hold +-3.2 m: 300 m at 2 % climbs from -3 m to +3 m.
        const auto road = smooth_road(grade);
        const TestRoute graded(300.0, [&](double x) { return road(x) - 3.0; });
        const WindowLimits w = window_limits(graded, kDefaultMonitorCalibration);
        ASSERT_EQ(w.status.size(), base.status.size());
        for (std::size_t k = 0; k < w.status.size(); ++k)
            EXPECT_EQ(w.status[k], LimitStatus::above_range)
                << "window " << k << " on a " << grade * 100 << " % grade: " << w.limit_kmh[k] << " km/h";
    }
}

TEST(MonitorGrade, NoWarningOnASmoothGradedRoad) {
    const auto road = smooth_road(0.02);
    const TestRoute graded(300.0, [&](double x) { return road(x) - 3.0; });
    auto m = monitor_on(graded, kDefaultMonitorCalibration);
    ASSERT_TRUE(m->ready());
    const auto log = drive(*m, 30.0, [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 30.0; });
    for (std::size_t i = 0; i < log.size(); ++i) ASSERT_FALSE(log[i].warning) << "tick " << i;
}

// 3 % up for 40 m, a 2 000 m crest (the grade falls to -3 % over 120 m), 3 %
// down for 60 m (heights within the 0.1 mm counts' +-3.2 m). Its vertical
// acceleration v^2 / R reaches 0.447 m/s^2 (113 dB) only near 108 km/h: no
// driver feels it at 30.
double crest(double x) {
    const double radius_m = 2000.0, g = 0.03, base = -1.5;
    if (x < 40.0) return base + g * x;
    const double c = x - 40.0;
    if (c < 120.0) return base + g * 40.0 + g * c - c * c / (2.0 * radius_m);
    return base + g * 40.0 + g * 120.0 - 120.0 * 120.0 / (2.0 * radius_m) - g * (c - 120.0);
}

TEST(MonitorGrade, ACrestIsNoObstacle) {
    const TestRoute r(220.0, crest);
    const WindowLimits w = window_limits(r, kDefaultMonitorCalibration);
    for (std::size_t k = 0; k < w.status.size(); ++k) {
        if (w.status[k] == LimitStatus::above_range) continue;
        EXPECT_EQ(w.status[k], LimitStatus::found) << k;
        EXPECT_GE(w.limit_kmh[k], 90.0) << "window " << k;
    }
    auto m = monitor_on(r, kDefaultMonitorCalibration);
    const auto log = drive(*m, 25.0, [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 30.0; });
    for (std::size_t i = 0; i < log.size(); ++i) ASSERT_FALSE(log[i].warning) << "tick " << i;
}

}  // namespace
}  // namespace halftruck

namespace halftruck {
namespace {

// A fixed-point monitor refuses a route its formats cannot hold (issue 17,
// item 5: it accepted them, and saturated 343 k times). 12 m of climb at 4 %,
// then level: each window is within range on its own grade, but the twin's
// whole route, on its first grade, leaves +-8 m.
TEST(MonitorGrade, FixedPointRefusesARouteOutOfItsRange) {
    std::vector<std::int16_t> counts;
    for (std::size_t i = 0; i <= 12000; ++i) {
        const double x = 0.05 * static_cast<double>(i);
        const double climb = x < 300.0 ? 0.04 * x : 12.0;
        counts.push_back(static_cast<std::int16_t>(std::lround(climb / 1e-3)));
    }
    CompactRoute r;
    r.counts = counts.data();
    r.count = counts.size();
    r.quantum_m = 1e-3;
    ComfortMonitor<double> wide;
    EXPECT_TRUE(
        wide.initialize(damped_example_truck(), ModelFeatures::nonlinear(), r, kDefaultMonitorCalibration)
            .ok());
    auto fixed = std::make_unique<ComfortMonitor<FixedScalar<SaturateOnOverflow>>>();
    const MonitorSetup s =
        fixed->initialize(damped_example_truck(), ModelFeatures::nonlinear(), r, kDefaultMonitorCalibration);
    EXPECT_EQ(s.status, MonitorStatus::invalid_route);
    EXPECT_EQ(s.road, RoadStatus::height_out_of_range);
    EXPECT_FALSE(fixed->ready());
}

}  // namespace
}  // namespace halftruck
