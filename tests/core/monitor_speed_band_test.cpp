// The look-ahead's speed band (issue 11, item 4): each window asked only about
// the sweep speeds around the truck's, the rest refined to the spec's search in
// the budget left over. At an ECU's budget it keeps up at highway speed where
// the whole sweep falls behind, and at the host's its warnings are the whole
// sweep's, tick for tick.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "halftruck/monitor/comfort_monitor.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::drive;
using test_support::hump;
using test_support::monitor_on;
using test_support::TestRoute;

// 1.5 km with humps of 2 to 6 cm every 200 m: limits from about 25 km/h to
// above the sweep's top, so that warnings start and end at every speed.
double humps(double x) {
    const double heights[] = {0.02, 0.06, 0.01, 0.04, 0.015, 0.03};
    double h = 0.0;
    for (int i = 0; i < 6; ++i) h += hump(heights[i], 10.0, 200.0 + 200.0 * i)(x);
    return h;
}

// Standing for stand_s, then 1.5 m/s^2 up to cruise_kmh, held.
double speed_kmh_at(double t_s, double stand_s, double cruise_kmh) {
    if (t_s < stand_s) return 0.0;
    return std::fmin(cruise_kmh, 3.6 * 1.5 * (t_s - stand_s));
}

struct BandRun {
    std::vector<MonitorOutputs> log;
    int not_ready_moving = 0;  // ticks with the limit not ready while the truck moves
    std::size_t resets = 0;
    std::size_t refinements = 0;
};

BandRun run(const TestRoute& r, bool band, std::uint32_t budget, double stand_s, double cruise_kmh,
            double seconds) {
    MonitorCalibration cal;
    cal.search_speed_band = band;
    cal.budget_steps_per_tick = budget;
    auto m = monitor_on(r, cal);
    BandRun out;
    out.log = drive(*m, seconds, [&](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = speed_kmh_at(static_cast<double>(t) * 1e-3, stand_s, cruise_kmh);
    });
    for (const MonitorOutputs& o : out.log)
        if (o.speed_kmh > 0.0 && o.limit_state == LimitState::not_ready) ++out.not_ready_moving;
    out.resets = m->lookahead().speed_resets();
    out.refinements = m->lookahead().refinements();
    return out;
}

TEST(MonitorSpeedBand, KeepsUpAtHighwaySpeedOnAnEcusBudgetWhereTheWholeSweepFallsBehind) {
    const TestRoute r(1500.0, humps);
    // 20 model steps a tick: what a Cortex-M4F gives the task (docs/ecu.md).
    const BandRun whole = run(r, false, 20, 30.0, 90.0, 85.0);
    const BandRun band = run(r, true, 20, 30.0, 90.0, 85.0);
    EXPECT_GT(whole.not_ready_moving, 1000) << "the test must load the search beyond the whole sweep's reach";
    EXPECT_EQ(band.not_ready_moving, 0) << "the band search fell behind at 90 km/h";
    // And it warned for each hump it had to, before the hump: at 90 km/h the 6 cm
    // and 4 cm humps (limits far below) are warned for at least 2 s ahead.
    for (double hump_m : {400.0, 800.0}) {
        bool warned = false;
        for (const MonitorOutputs& o : band.log)
            if (o.front_x_m > hump_m - 50.0 && o.front_x_m < hump_m) warned = warned || o.warning;
        EXPECT_TRUE(warned) << "no warning in the 50 m before the hump at " << hump_m << " m";
    }
}

TEST(MonitorSpeedBand, AtTheHostsBudgetItsWarningsAreTheWholeSweepsTickForTick) {
    const TestRoute r(1500.0, humps);
    for (double cruise : {30.0, 60.0, 90.0}) {
        const BandRun whole = run(r, false, 200, 20.0, cruise, 20.0 + 1400.0 / (cruise / 3.6));
        const BandRun band = run(r, true, 200, 20.0, cruise, 20.0 + 1400.0 / (cruise / 3.6));
        ASSERT_EQ(whole.log.size(), band.log.size());
        std::size_t differ = 0, first = 0;
        for (std::size_t i = 0; i < whole.log.size(); ++i)
            if (whole.log[i].warning != band.log[i].warning && differ++ == 0) first = i;
        EXPECT_EQ(differ, 0u) << "at " << cruise << " km/h the warnings differ first at tick " << first;
        int warned = 0;
        for (const MonitorOutputs& o : band.log) warned += o.warning;
        EXPECT_GT(warned, 0) << "nothing to compare at " << cruise << " km/h";
        EXPECT_GT(band.refinements, 0u);
    }
}

// A window answered for one speed band is not trusted at another: searched
// at 70 km/h and not yet refined, the windows of the 6 cm hump (over the limit
// at the band's lowest, 65 km/h) say nothing at 30 km/h, where the limit might
// lie above the truck's speed, until searched again; refined (the spec's whole
// sweep), they hold at every speed.
TEST(MonitorSpeedBand, AWindowAnsweredForOneSpeedIsSearchedAgainAtAnother) {
    const TestRoute r(1500.0, humps);
    const MonitorCalibration cal;
    auto ahead = std::make_unique<LookaheadLimits<double, kEcuRmsCapacity, kEcuWindowCapacity>>();
    // LookaheadLimits keeps the truck by address (the monitor passes its own copy):
    // a temporary here was read after its end (ASan: stack-use-after-scope).
    const VehicleParams truck = damped_example_truck();
    ASSERT_TRUE(ahead->initialize(truck, ModelFeatures::nonlinear(), r.route, cal));
    ahead->track_speed(70.0, 0.0);
    // Until the ring is full: new windows come before refinements.
    for (int i = 0; i < 100000 && ahead->next_window() < kEcuWindowCapacity; ++i) ahead->work(1000, 0.0);
    ASSERT_EQ(ahead->next_window(), kEcuWindowCapacity);
    EXPECT_EQ(ahead->refinements(), 0u);
    const LimitAhead at70 = ahead->query(360.0, 440.0);
    ASSERT_EQ(at70.state, LimitState::ready);
    EXPECT_TRUE(at70.below);          // below the band's lowest: not searched further
    EXPECT_EQ(at70.limit_kmh, 65.0);  // warned for at 70 km/h (65 - 2 km/h margin)
    ahead->track_speed(30.0, 0.0);
    EXPECT_GT(ahead->speed_resets(), 0u);
    EXPECT_EQ(ahead->query(360.0, 440.0).state, LimitState::not_ready);
    // Searched again, then refined: ready at 30, and later at every speed.
    for (int i = 0; i < 100000 && ahead->query(360.0, 440.0).state != LimitState::ready; ++i)
        ahead->work(1000, 0.0);
    const LimitAhead at30 = ahead->query(360.0, 440.0);
    EXPECT_EQ(at30.state, LimitState::ready);
    EXPECT_LT(at30.limit_kmh, 30.0);  // the hump's own limit, about 25 km/h
    EXPECT_FALSE(at30.below);
    for (int i = 0; i < 100000 && ahead->refinements() < 2 * kEcuWindowCapacity; ++i)
        ahead->work(100000, 0.0);
    for (std::size_t k = 0; k < kEcuWindowCapacity; ++k) EXPECT_TRUE(ahead->window_exact(k)) << k;
    const std::size_t resets = ahead->speed_resets();
    for (double v : {5.0, 50.0, 120.0}) {
        ahead->track_speed(v, 0.0);
        EXPECT_EQ(ahead->query(360.0, 440.0).state, LimitState::ready) << v;
    }
    EXPECT_EQ(ahead->speed_resets(), resets);
}

}  // namespace
}  // namespace halftruck
