// The compact route seen through a window is the profile file cut to that
// stretch, as `halftruck limit` runs it: relative to the window's first sample,
// flat before it and flat at its last height after it.
#include "halftruck/road/compact_route.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "halftruck/limit/comfort_limit_search.hpp"
#include "halftruck/road/road_source.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::TestRoute;

// A window is the profile cut to that stretch, seen on the grade of its run-up:
// the chord of the 8 m before it is taken out, and beyond its end the road
// continues the grade of its last 8 m (issue 17: grades must not invent bumps).
TEST(CompactRoute, WindowIsTheCutProfileOnItsRunUpGrade) {
    const TestRoute r(100.0, [](double x) { return 0.02 * std::sin(0.7 * x) + 0.001 * x; });
    // Samples 400..1000 (20 m to 50 m) as a profile of their own.
    std::vector<double> d, z;
    for (std::size_t i = 400; i <= 1000; ++i) {
        d.push_back(r.route.begin_m + 0.05 * static_cast<double>(i));
        z.push_back(r.route.elevation_m(i));
    }
    const auto chord = [&](std::size_t a, std::size_t b) {
        return (r.route.elevation_m(b) - r.route.elevation_m(a)) / (0.05 * static_cast<double>(b - a));
    };
    const double run_up = chord(240, 400), run_out = chord(840, 1000) - run_up;
    const auto cut = RoadSource<double>::profile({d.data(), d.size()}, {z.data(), z.size()});
    const auto window = RoadSource<double>::route(&r.route, d.front(), d.back());
    ASSERT_EQ(window.check(), RoadStatus::ok);
    EXPECT_EQ(window.begin_m(), cut.begin_m());
    EXPECT_NEAR(window.end_m(), cut.end_m(), 1e-12);
    for (double x = 20.0137; x < 50.0; x += 0.0137) {
        const RoadPoint<double> a = window.at(x), b = cut.at(x);
        EXPECT_NEAR(a.elevation_m, b.elevation_m - run_up * (x - 20.0), 1e-12) << x;
        EXPECT_NEAR(a.slope, b.slope - run_up, 1e-9) << x;
    }
    EXPECT_EQ(window.at(15.0).elevation_m, 0.0);
    EXPECT_EQ(window.at(15.0).slope, 0.0);
    const double end_height = z.back() - z.front() - run_up * 30.0;
    EXPECT_NEAR(window.at(70.0).elevation_m, end_height + run_out * 20.0, 1e-12);
    EXPECT_NEAR(window.at(70.0).slope, run_out, 1e-12);
    // The run-out grade ends kRunOutM beyond the end: level from there.
    const double far = 50.0 + RoadSource<double>::kRunOutM + 10.0;
    EXPECT_NEAR(window.at(far).elevation_m, end_height + run_out * RoadSource<double>::kRunOutM, 1e-12);
    EXPECT_EQ(window.at(far).slope, 0.0);
}

TEST(CompactRoute, SameLimitAsTheCutProfile) {
    const TestRoute r(80.0, test_support::hump(0.06, 10.0, 30.0));
    std::vector<double> d, z;
    for (std::size_t i = 200; i <= 1400; ++i) {
        d.push_back(0.05 * static_cast<double>(i));
        z.push_back(r.route.elevation_m(i));
    }
    LimitSearchConfig config;
    config.sweep = {10.0, 60.0, 10.0, 0.5};
    const VehicleParams truck = damped_example_truck();  // the search keeps it by address
    const auto limit_of = [&](const RoadSource<double>& road) {
        auto s = std::make_unique<ComfortLimitSearch<double, 1000>>();
        s->start(truck, ModelFeatures::nonlinear(), road, config);
        while (s->run(100000) == LimitStatus::running) {
        }
        return s->limit_kmh();
    };
    const double cut = limit_of(RoadSource<double>::profile({d.data(), d.size()}, {z.data(), z.size()}));
    const double window = limit_of(RoadSource<double>::route(&r.route, d.front(), d.back()));
    EXPECT_EQ(window, cut);
    EXPECT_GT(cut, 20.0);
    EXPECT_LT(cut, 30.0);
}

TEST(CompactRoute, ChecksHeaderAndWindow) {
    const TestRoute r(10.0, [](double) { return 0.0; });
    CompactRoute bad = r.route;
    bad.count = 1;
    EXPECT_EQ(check_route(bad), RouteStatus::no_samples);
    bad = r.route;
    bad.counts = nullptr;
    EXPECT_EQ(check_route(bad), RouteStatus::no_samples);
    bad = r.route;
    bad.spacing_m = 0.0;
    EXPECT_EQ(check_route(bad), RouteStatus::spacing_not_positive);
    bad = r.route;
    bad.quantum_m = -1e-4;
    EXPECT_EQ(check_route(bad), RouteStatus::quantum_not_positive);
    bad = r.route;
    bad.base_elevation_m = std::nan("");
    EXPECT_EQ(check_route(bad), RouteStatus::origin_not_finite);
    EXPECT_EQ(RoadSource<double>::route(&bad, 0.0, 5.0).check(), RoadStatus::route_invalid);
    EXPECT_EQ(RoadSource<double>::route(nullptr, 0.0, 5.0).check(), RoadStatus::route_invalid);
    EXPECT_EQ(RoadSource<double>::route(&r.route, -1.0, 5.0).check(), RoadStatus::route_window_out_of_range);
    EXPECT_EQ(RoadSource<double>::route(&r.route, 2.0, 11.0).check(), RoadStatus::route_window_out_of_range);
    EXPECT_EQ(RoadSource<double>::route(&r.route, 5.0, 5.0).check(), RoadStatus::route_window_out_of_range);
    EXPECT_EQ(RoadSource<double>::route(&r.route, 0.0, 10.0).check(), RoadStatus::ok);
}

TEST(CompactRoute, FloatBuildReadsTheSameHeights) {
    const TestRoute r(50.0, [](double x) { return 0.05 * std::sin(x); });
    const auto d = RoadSource<double>::route(&r.route, 5.0, 45.0);
    const auto f = RoadSource<float>::route(&r.route, RoadPosition(5.0), RoadPosition(45.0));
    for (double x = 0.0; x < 50.0; x += 0.31)
        EXPECT_NEAR(f.at(RoadPosition(x)).elevation_m, d.at(x).elevation_m, 1e-7) << x;
}

}  // namespace
}  // namespace halftruck
