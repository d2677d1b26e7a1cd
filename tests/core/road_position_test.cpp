// The integer position of the float and fixed-point builds (road_position.hpp)
// and the route lookup done with it in the model's formats (route_lookup.hpp),
// against the double build's doubles.
#include "halftruck/scalar/road_position.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <vector>

#include "halftruck/road/road_source.hpp"
#include "halftruck/road/route_lookup.hpp"

namespace halftruck {
namespace {

using Fixed = FixedScalar<SaturateOnOverflow>;

TEST(RoadPosition, ConvertsFromAndToDoubleWithinHalfAUnit) {
    for (double x : {0.0, 1.0, -1.0, 0.05, 123.456789, -5000.25, 2e6}) {
        const RoadPosition p(x);
        EXPECT_NEAR(static_cast<double>(p), x, 0.5 / RoadPosition::kUnitsPerM) << x;
    }
    EXPECT_EQ(RoadPosition(1.0).units(), std::int64_t{1} << 32);
    EXPECT_EQ((RoadPosition(2.5) - RoadPosition(1.25)).units(), RoadPosition(1.25).units());
    EXPECT_TRUE(RoadPosition(1.0) < RoadPosition(1.0 + 1e-9));
}

TEST(RoadPosition, FineDistancesAddAndHalveExactly) {
    const FineDistance d = fine_distance(0.0083333333);
    EXPECT_NEAR(static_cast<double>(d.whole) + d.fraction / 4294967296.0 / RoadPosition::kUnitsPerM,
                0.0083333333, 1e-18);
    // A thousand steps end within a unit of a thousand times the step.
    RoadPosition x(100.0);
    std::uint32_t fraction = 0;
    for (int i = 0; i < 1000; ++i) x = advanced_by(x, fraction, d);
    EXPECT_NEAR(static_cast<double>(x - RoadPosition(100.0)), 8.3333333, 1.0 / RoadPosition::kUnitsPerM);
    const FineDistance h = half_of(d);
    std::uint32_t f2 = 0;
    RoadPosition twice = advanced_by(advanced_by(RoadPosition(), f2, h), f2, h);
    EXPECT_EQ(twice, d.whole);
    EXPECT_EQ(f2, d.fraction);
}

TEST(RoadPosition, NotFiniteStaysNotFinite) {
    EXPECT_TRUE(std::isnan(static_cast<double>(RoadPosition(std::nan("")))));
    EXPECT_TRUE(std::isinf(static_cast<double>(RoadPosition(1e300))));
    EXPECT_LT(static_cast<double>(RoadPosition(-HUGE_VAL)), 0.0);
    EXPECT_TRUE(std::isinf(static_cast<double>(RoadPosition(-HUGE_VAL))));
}

TEST(RoadPosition, StepDistanceInIntegersMatchesDouble) {
    const auto dt = duration_units(0.001);
    for (double v : {0.0, 0.3, 8.333333, 25.0, 40.0}) {
        const double expected = 0.001 * v;
        const auto fixed = step_distance(Quantities<Fixed>::velocity::from_double(v), dt);
        const auto single = step_distance(static_cast<float>(v), dt);
        const auto metres = [](const FineDistance& d) {
            return static_cast<double>(d.whole) + d.fraction / 4294967296.0 / RoadPosition::kUnitsPerM;
        };
        // Within the speed's rounding (Q25, float) times 1 ms.
        EXPECT_NEAR(metres(fixed), expected, 2e-11) << v;
        EXPECT_NEAR(metres(single), expected, 1e-9) << v;
    }
}

// A route of a given spacing, begin and grade, with a sine on it.
struct Route {
    std::vector<std::int16_t> counts;
    CompactRoute route{};
    Route(double spacing_m, double begin_m, std::size_t n, double quantum_m) {
        for (std::size_t i = 0; i < n; ++i) {
            const double x = spacing_m * static_cast<double>(i);
            counts.push_back(
                static_cast<std::int16_t>(std::lround((0.05 * std::sin(0.9 * x) + 0.002 * x) / quantum_m)));
        }
        route.counts = counts.data();
        route.count = n;
        route.spacing_m = spacing_m;
        route.quantum_m = quantum_m;
        route.begin_m = begin_m;
    }
};

template <typename S>
void expect_route_as_double(const Route& r, double from_m, double to_m, double height_tol, double slope_tol) {
    using P = Position<S>;
    const auto d = RoadSource<double>::route(&r.route, from_m, to_m);
    const auto s = RoadSource<S>::route(&r.route, P(from_m), P(to_m));
    ASSERT_EQ(s.check(), RoadStatus::ok);
    const double step = (to_m - from_m) / 3001.0;
    for (double x = from_m - 1.0; x < to_m + 1.0; x += step) {
        const RoadPoint<S> a = s.at(P(x));
        const RoadPoint<double> b = d.at(x);
        ASSERT_NEAR(as_double(a.elevation_m), b.elevation_m, height_tol) << x;
        // The slope is the segment's; within a nanometre of a sample (where the
        // positions' rounding, 2.3e-10 m, may put x on either side) either one's.
        const double u = (x - r.route.begin_m) / r.route.spacing_m;
        const double from_sample_m = std::fabs(u - std::round(u)) * r.route.spacing_m;
        if (from_sample_m > 1e-9) {
            ASSERT_NEAR(as_double(a.slope), b.slope, slope_tol) << x;
        }
    }
    // On the samples themselves, where a rounding of the index would show.
    for (std::size_t i = 0; i < r.route.count; ++i) {
        const double x = r.route.begin_m + r.route.spacing_m * static_cast<double>(i);
        if (x <= from_m || x >= to_m) continue;
        ASSERT_NEAR(as_double(s.at(P(x)).elevation_m), d.at(x).elevation_m, height_tol) << i;
    }
}

TEST(RouteLookup, FixedAndFloatReadTheDoubleHeights) {
    const Route five_cm(0.05, 0.0, 2001, 1e-4);
    expect_route_as_double<Fixed>(five_cm, 0.0, 100.0, 2e-8, 1e-6);
    expect_route_as_double<Fixed>(five_cm, 12.34, 56.7, 2e-8, 1e-6);
    expect_route_as_double<float>(five_cm, 12.34, 56.7, 2e-7, 1e-6);
    const Route odd(0.0137, -250.5, 3000, 2e-4);  // a spacing that is no binary fraction, a negative begin
    expect_route_as_double<Fixed>(odd, -250.5, -210.0, 2e-8, 1e-5);
    expect_route_as_double<float>(odd, -240.0, -211.0, 2e-7, 1e-5);
    const Route wide(0.75, 1000.0, 400, 5e-3);  // spacing beyond 0.5 m: coarser grid units
    expect_route_as_double<Fixed>(wide, 1000.0, 1290.0, 2e-8, 1e-6);
    expect_route_as_double<float>(wide, 1010.0, 1290.0, 1e-6, 1e-6);
}

// A route of 0.1 mm counts at 5 cm from -3 m: level to 30 m, then 4 % up to its
// end at 150 m (1.8 m above), with a 1 cm texture all along.
struct GradedRoute {
    std::vector<std::int16_t> counts;
    CompactRoute route{};
    GradedRoute() {
        for (std::size_t i = 0; i <= 3000; ++i) {
            const double x = 0.05 * static_cast<double>(i);
            const double z = -3.0 + (x > 30.0 ? 0.04 * (x - 30.0) : 0.0) + 0.01 * std::sin(1.3 * x);
            counts.push_back(static_cast<std::int16_t>(std::lround(z / 1e-4)));
        }
        route.counts = counts.data();
        route.count = counts.size();
        route.quantum_m = 1e-4;
    }
};

// The integer path's window against the double build's, from before its start
// to beyond its run-out (kRunOutM past its end, then level), with the
// tolerances of its formats:
// * fixed point, inside the window: the heights' Q20 counts (2^-21 counts each
//   for the point and the reference), the line within 2^-18 counts (route_lookup
//   .hpp), the quantum's scale in Q39 (relative 1e-8 of a height below 1 m) and
//   the rounding into Q27 (3.7e-9 m): 1.2e-8 m, tested at 2e-8; in the run-out
//   add the grade's Q30 (2^-31) times the distance past the end (7e-8 m at
//   150 m). Slopes: two Q22 roundings (the segment's and the grade's), 2.4e-7.
// * float: 24 bits of each term: the whole counts against the line (exact
//   integers) times 1/span, the fractions (below 40 counts, 2.4e-6 counts), the
//   quantum; in the run-out the end height, the grade and the distance: 2^-21
//   of the height's magnitude and of the climb past the end, plus 1e-9 m.
//   Slopes within 2^-22 of their magnitude: 1e-7.
template <typename S>
void expect_window_as_double(const CompactRoute& route, double from_m, double to_m) {
    using P = Position<S>;
    const bool fixed = !std::is_floating_point<typename Quantities<S>::length>::value;
    const auto d = RoadSource<double>::route(&route, from_m, to_m);
    const auto s = RoadSource<S>::route(&route, P(from_m), P(to_m));
    ASSERT_EQ(s.check(), RoadStatus::ok);
    const double run_out = RoadSource<double>::kRunOutM;
    for (double x = from_m - 1.0; x < to_m + run_out + 10.0; x += 0.0173) {
        const RoadPoint<S> a = s.at(P(x));
        const RoadPoint<double> b = d.at(x);
        const double past = x > to_m ? std::fmin(x - to_m, run_out) : 0.0;
        const double climb = std::fabs(b.elevation_m - d.at(to_m).elevation_m);
        const double height_tol = fixed ? 2e-8 + past * std::ldexp(1.0, -31)
                                        : std::ldexp(std::fabs(b.elevation_m) + climb, -21) + 1e-9;
        ASSERT_NEAR(as_double(a.elevation_m), b.elevation_m, height_tol) << x;
        const double u = (x - route.begin_m) / route.spacing_m;
        // Off a sample (on one, either segment's slope is right).
        if (std::fabs(u - std::round(u)) * route.spacing_m > 1e-9) {
            ASSERT_NEAR(as_double(a.slope), b.slope, fixed ? 2.5e-7 : 1e-7) << x;
        }
    }
    // The set-up range check sees what the lookup gives.
    EXPECT_NEAR(s.route_extent_m(), d.route_extent_m(), fixed ? 1e-7 : 1e-6);
}

TEST(RouteLookup, AWindowOnAGradeAndItsRunOutAsDouble) {
    const GradedRoute r;
    // Along the 4 % grade, on it from its run-up: its line taken out, no run-out grade.
    expect_window_as_double<Fixed>(r.route, 60.0, 110.0);
    expect_window_as_double<float>(r.route, 60.0, 110.0);
    // From level road onto the grade: the window ends 1.6 m up, and runs out on 4 %.
    expect_window_as_double<Fixed>(r.route, 10.0, 70.0);
    expect_window_as_double<float>(r.route, 10.0, 70.0);
    // On the grade to the route's end, where the grid holds its last sample.
    expect_window_as_double<Fixed>(r.route, 100.0, r.route.end_m());
    expect_window_as_double<float>(r.route, 100.0, r.route.end_m());
    // Off the grid's samples and units, crossing the grade's start.
    expect_window_as_double<Fixed>(r.route, 25.0123, 33.3377);
    expect_window_as_double<float>(r.route, 25.0123, 33.3377);
    // What the test looks for: the line and the run-out are there (4 % over 50 m, 150 m).
    const auto s = RoadSource<Fixed>::route(&r.route, RoadPosition(60.0), RoadPosition(110.0));
    EXPECT_NEAR(as_double(s.at(RoadPosition(109.0)).slope), 0.0, 0.02);
    const auto e = RoadSource<Fixed>::route(&r.route, RoadPosition(10.0), RoadPosition(70.0));
    EXPECT_NEAR(as_double(e.at(RoadPosition(70.0 + 100.0)).elevation_m) -
                    as_double(e.at(RoadPosition(70.0)).elevation_m),
                4.0, 0.2);  // the last 8 m's chord: 4 % and the texture's share
}

TEST(RouteLookup, CellIsTheSampleAtOrBefore) {
    const Route r(0.05, 3.0, 1001, 1e-4);
    const RouteGrid g = RouteGrid::of(r.route);
    ASSERT_TRUE(g.ok());
    for (std::size_t i = 0; i + 1 < r.route.count; ++i) {
        const double x = 3.0 + 0.05 * static_cast<double>(i);
        const RouteCell at = g.cell(RoadPosition(x) + RoadPosition::from_units(1));
        ASSERT_EQ(at.index, i) << x;
        const RouteCell mid = g.cell(RoadPosition(x + 0.025));
        ASSERT_EQ(mid.index, i) << x;
        ASSERT_NEAR(mid.fraction_q30 / 1073741824.0, 0.5, 1e-7) << x;
    }
    EXPECT_EQ(g.cell(RoadPosition(0.0)).index, 0u);
    EXPECT_EQ(g.cell(RoadPosition(1e4)).index, r.route.count - 2);
    EXPECT_EQ(g.cell(RoadPosition(1e4)).fraction_q30, 1 << 30);
}

}  // namespace
}  // namespace halftruck
