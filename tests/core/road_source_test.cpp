// Spec section 8: road elevation and slope of each road kind at known points.
#include "halftruck/road/road_source.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <vector>

namespace halftruck {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Closed-form values against a few flops of the same formula: 1e-14 m is ~100 ulps of 0.1 m.
constexpr double kRoadTol = 1e-14;

TEST(RoadSource, FlatIsZeroEverywhere) {
    const auto road = RoadSource<double>::flat();
    for (double x : {-100.0, 0.0, 3.0, 1e6}) {
        EXPECT_EQ(road.at(x).elevation_m, 0.0);
        EXPECT_EQ(road.at(x).slope, 0.0);
    }
}

TEST(RoadSource, HalfSine) {
    const double h = 0.1, l = 2.0, x0 = 1.0;
    const auto road = RoadSource<double>::half_sine(h, l, x0);
    const double k = kPi / l;
    // Outside: flat.
    for (double x : {-5.0, 0.999, 3.001, 50.0}) {
        EXPECT_EQ(road.at(x).elevation_m, 0.0) << x;
        EXPECT_EQ(road.at(x).slope, 0.0) << x;
    }
    // Start: zero height, full slope H pi / L (the kink).
    EXPECT_NEAR(road.at(x0).elevation_m, 0.0, kRoadTol);
    EXPECT_NEAR(road.at(x0).slope, h * k, kRoadTol);
    // Quarter and middle.
    EXPECT_NEAR(road.at(x0 + l / 4).elevation_m, h * std::sqrt(0.5), kRoadTol);
    EXPECT_NEAR(road.at(x0 + l / 4).slope, h * k * std::sqrt(0.5), kRoadTol);
    EXPECT_NEAR(road.at(x0 + l / 2).elevation_m, h, kRoadTol);
    EXPECT_NEAR(road.at(x0 + l / 2).slope, 0.0, kRoadTol);
    // End: back to zero, slope -H pi / L.
    EXPECT_NEAR(road.at(x0 + l).elevation_m, 0.0, kRoadTol);
    EXPECT_NEAR(road.at(x0 + l).slope, -h * k, kRoadTol);
    EXPECT_EQ(road.begin_m(), x0);
    EXPECT_EQ(road.end_m(), x0 + l);
}

TEST(RoadSource, Trapezoid) {
    const double h = 0.1, l = 3.0, r = 1.0, x0 = 2.0;
    const auto road = RoadSource<double>::trapezoid(h, l, r, x0);
    for (double x : {0.0, 1.999, 5.001, 9.0}) {
        EXPECT_EQ(road.at(x).elevation_m, 0.0) << x;
        EXPECT_EQ(road.at(x).slope, 0.0) << x;
    }
    EXPECT_NEAR(road.at(x0).elevation_m, 0.0, kRoadTol);
    EXPECT_NEAR(road.at(x0 + 0.5).elevation_m, 0.05, kRoadTol);  // rising ramp
    EXPECT_NEAR(road.at(x0 + 0.5).slope, h / r, kRoadTol);
    EXPECT_NEAR(road.at(x0 + 1.5).elevation_m, h, kRoadTol);  // plateau
    EXPECT_EQ(road.at(x0 + 1.5).slope, 0.0);
    EXPECT_NEAR(road.at(x0 + 2.5).elevation_m, 0.05, kRoadTol);  // falling ramp
    EXPECT_NEAR(road.at(x0 + 2.5).slope, -h / r, kRoadTol);
    EXPECT_NEAR(road.at(x0 + l).elevation_m, 0.0, kRoadTol);
    // A zero ramp is a rectangular block of height H.
    const auto block = RoadSource<double>::trapezoid(h, l, 0.0, x0);
    EXPECT_EQ(block.at(x0 + 0.01).elevation_m, h);
    EXPECT_EQ(block.at(x0 + l - 0.01).elevation_m, h);
    EXPECT_EQ(block.at(x0 + 1.0).slope, 0.0);
}

TEST(RoadSource, ProfileInterpolatesRelativeToTheFirstSample) {
    static const double x[] = {10.0, 12.0, 15.0, 20.0};
    static const double r[] = {0.5, 0.7, 0.4, 0.6};
    const auto road = RoadSource<double>::profile(x, r);
    ASSERT_EQ(road.check(), RoadStatus::ok);
    // Before the first sample: flat at the first elevation, which is the zero.
    EXPECT_EQ(road.at(-3.0).elevation_m, 0.0);
    EXPECT_EQ(road.at(-3.0).slope, 0.0);
    EXPECT_NEAR(road.at(10.0).elevation_m, 0.0, kRoadTol);
    // Between samples, piecewise linear: at 11, half-way up 0.5 -> 0.7.
    EXPECT_NEAR(road.at(11.0).elevation_m, 0.1, kRoadTol);
    EXPECT_NEAR(road.at(11.0).slope, 0.1, kRoadTol);
    EXPECT_NEAR(road.at(12.0).elevation_m, 0.2, kRoadTol);   // on a sample
    EXPECT_NEAR(road.at(13.5).elevation_m, 0.05, kRoadTol);  // 0.7 - 0.1 * 1.5, minus 0.5
    EXPECT_NEAR(road.at(13.5).slope, -0.1, kRoadTol);
    EXPECT_NEAR(road.at(17.5).elevation_m, 0.0, kRoadTol);  // 0.5 - 0.5
    EXPECT_NEAR(road.at(17.5).slope, 0.04, kRoadTol);
    // After the last sample: flat at the last elevation.
    for (double xx : {20.0, 20.5, 1e4}) {
        EXPECT_NEAR(road.at(xx).elevation_m, 0.1, kRoadTol) << xx;
        EXPECT_EQ(road.at(xx).slope, 0.0) << xx;
    }
    EXPECT_EQ(road.begin_m(), 10.0);
    EXPECT_EQ(road.end_m(), 20.0);
}

// Reference interpolation by a plain linear search: the last sample at or before x.
RoadPoint<double> interpolate(const std::vector<double>& x, const std::vector<double>& r, double at) {
    if (!(at > x.front())) return {0.0, 0.0};
    if (!(at < x.back())) return {r.back() - r.front(), 0.0};
    std::size_t lo = 0;
    while (x[lo + 1] <= at) ++lo;
    // The core's arithmetic: the rise times the fraction of the segment covered.
    const double dx = x[lo + 1] - x[lo];
    const double rise = r[lo + 1] - r[lo];
    return {r[lo] - r.front() + rise * ((at - x[lo]) / dx), rise / dx};
}

// Evenly spaced samples (found by index), nearly even ones (within the core's 1e-9 of
// the spacing) and uneven ones (binary search) must all pick the segment that holds x.
TEST(RoadSource, ProfileFindsTheRightSegmentForAnySpacing) {
    const int n = 1001;
    for (int kind = 0; kind < 3; ++kind) {
        SCOPED_TRACE(kind == 0 ? "even" : kind == 1 ? "nearly even" : "uneven");
        std::vector<double> x(n), r(n);
        for (int i = 0; i < n; ++i) {
            // 5 + 0.1 i is not exact in binary: the spacing itself carries rounding.
            const double jitter = kind == 1   ? 1e-12 * ((i * 7919) % 13 - 6)
                                  : kind == 2 ? 0.03 * (i % 3)
                                              : 0.0;
            x[i] = 5.0 + 0.1 * i + jitter;
            r[i] = 0.01 * std::sin(0.37 * i) + 0.002 * (i % 5);
        }
        const auto road = RoadSource<double>::profile(Span<const double>(x.data(), x.size()),
                                                      Span<const double>(r.data(), r.size()));
        ASSERT_EQ(road.check(), RoadStatus::ok);
        for (int i = 0; i < n; ++i) {
            // On each sample and a hair on either side of it, and mid-segment.
            const double points[] = {x[i], std::nextafter(x[i], 0.0), std::nextafter(x[i], 1e9), x[i] + 0.05};
            for (double at : points) {
                const RoadPoint<double> got = road.at(at), want = interpolate(x, r, at);
                // The same segment gives the same arithmetic: exact. A neighbouring segment
                // gives another slope (samples differ by ~1e-3 over 0.1 m) and fails.
                EXPECT_EQ(got.slope, want.slope) << "x = " << at;
                EXPECT_EQ(got.elevation_m, want.elevation_m) << "x = " << at;
            }
        }
    }
}

// The slope is the derivative of the elevation: central differences, away from kinks.
// With step d = 1e-6 the quotient errs by r''' d^2 / 6 (H k^3 d^2 / 6 ~ 1e-13 for the
// half-sine, 0 on a straight piece) plus rounding, ~1e-17 / d ~ 1e-11: 1e-7 covers both,
// while a slope off by a factor (a missing k, a wrong sign) is off by ~0.1.
TEST(RoadSource, SlopeIsTheDerivativeOfTheElevation) {
    static const double x[] = {0.0, 1.0, 2.5, 4.0};
    static const double r[] = {0.2, 0.25, 0.1, 0.3};
    const RoadSource<double> roads[] = {
        RoadSource<double>::half_sine(0.1, 2.0, 1.0),
        RoadSource<double>::trapezoid(0.08, 3.0, 0.9, 0.5),
        RoadSource<double>::profile(x, r),
    };
    const double d = 1e-6;
    for (const auto& road : roads) {
        for (double xx = 0.013; xx < 4.5; xx += 0.0973) {
            const double fd = (road.at(xx + d).elevation_m - road.at(xx - d).elevation_m) / (2 * d);
            EXPECT_NEAR(road.at(xx).slope, fd, 1e-7)
                << "kind " << static_cast<int>(road.kind()) << " x " << xx;
        }
    }
}

}  // namespace
}  // namespace halftruck
