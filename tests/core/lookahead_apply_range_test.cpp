// A window's limit counts until the end of where it applies, which may lie past
// the window's end (the run over it went over when the front axle had left the
// window: its rear axle was still on the cause). Before issue 17 the query
// dropped a window at its end.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include "halftruck/monitor/comfort_monitor.hpp"
#include "halftruck/monitor/lookahead_limits.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::hump;
using test_support::TestRoute;

TEST(LookaheadQuery, ALimitCountsToTheEndOfWhereItApplies) {
    int checked = 0;
    // Windows of 60 m every 55 m (5 m overlap); humps across window 0's end.
    MonitorCalibration cal;
    cal.window_hop_m = 55.0;
    cal.search_speed_band = false;  // every window's limit, whatever the truck's speed
    for (double hump_at_m : {50.0, 52.0, 54.0, 56.0}) {
        const TestRoute r(300.0, hump(0.06, 10.0, hump_at_m));
        const VehicleParams truck = damped_example_truck();
        auto ahead = std::make_unique<LookaheadLimits<double, kEcuRmsCapacity, kEcuWindowCapacity>>();
        ASSERT_TRUE(ahead->initialize(truck, ModelFeatures::nonlinear(), r.route, cal));
        // The ring holds every window of this short route: search them all.
        for (int i = 0; i < 100 && ahead->next_window() < ahead->window_count(); ++i)
            ahead->work(1000000, -10.0);
        ASSERT_EQ(ahead->next_window(), ahead->window_count());
        for (std::size_t k = 0; k < ahead->window_count(); ++k) {
            if (!(ahead->window_apply_to_m(k) > ahead->window_to_m(k) + 0.2)) continue;
            // Just before the end of where its limit applies (past the window's
            // end): where the other windows' limits may have ended already.
            const double x = ahead->window_apply_to_m(k) - 0.005;
            double expected = cal.sweep.v_hi_kmh;
            for (std::size_t j = 0; j < ahead->window_count(); ++j)
                if (ahead->window_apply_from_m(j) <= x + 0.001 && ahead->window_apply_to_m(j) >= x)
                    expected = std::min(expected, ahead->window_limit_kmh(j));
            const LimitAhead a = ahead->query(x, x + 0.001);
            EXPECT_LE(a.limit_kmh, ahead->window_limit_kmh(k)) << "hump at " << hump_at_m << ", window " << k;
            EXPECT_EQ(a.limit_kmh, expected) << "hump at " << hump_at_m << ", window " << k;
            ++checked;
        }
    }
    EXPECT_GT(checked, 0) << "no window's limit applies past its end: the test checks nothing";
}

}  // namespace
}  // namespace halftruck

namespace halftruck {
namespace {

// The route scans are in the step budget (issue 17, item 4: on a crest they ran
// outside it, up to 12 600 iterations in one tick, 4.8 M instructions on the
// M4F): every tick's scanned samples are paid for by its look-ahead steps, 16
// samples a step, on a crest, a rough road and a hump.
TEST(LookaheadBudget, ScansArePaidFromTheTicksBudget) {
    const auto crest = [](double x) { return 2.0 - (x - 150.0) * (x - 150.0) / 4000.0 - 0.5; };
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0.0, 0.002);
    std::vector<double> texture(6001);
    for (double& t : texture) t = n(rng);
    const TestRoute rounded(300.0, crest);
    const TestRoute rough(300.0, [&](double x) { return texture[static_cast<std::size_t>(x / 0.05 + 0.5)]; });
    const TestRoute bump(300.0, hump(0.06, 10.0, 150.0));
    for (const TestRoute* r : {&rounded, &rough, &bump}) {
        MonitorCalibration cal;
        cal.budget_steps_per_tick = 3;  // tight: the scans must wait for their budget
        auto m = test_support::monitor_on(*r, cal);
        ASSERT_TRUE(m->ready());
        std::uint64_t scanned = 0;
        for (std::uint64_t t = 0; t < 6000; ++t) {
            MonitorInputs in;
            in.time_us = t * 1000;
            in.speed_valid = true;
            in.speed_frame = static_cast<std::uint32_t>(t / 10);
            in.speed_kmh = 40.0;
            const MonitorOutputs& o = m->step(in);
            const std::uint64_t now = m->lookahead().samples_scanned();
            const std::uint64_t ahead_steps = o.steps_this_tick - o.twin_steps_this_tick;
            ASSERT_LE(o.steps_this_tick, 3u) << t;
            ASSERT_LE(now - scanned, 16u * ahead_steps) << "tick " << t;
            scanned = now;
        }
        EXPECT_GT(scanned, 0u);
    }
}

}  // namespace
}  // namespace halftruck
