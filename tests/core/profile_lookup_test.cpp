// A recorded profile's lookup, by index (even spacing) or by binary search,
// against a plain linear scan: the same segment, the same value, everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "halftruck/road/road_source.hpp"

namespace halftruck {
namespace {

RoadPoint<double> scan(const std::vector<double>& x, const std::vector<double>& r, double at) {
    if (!(at > x.front())) return {0.0, 0.0};
    if (!(at < x.back())) return {r.back() - r.front(), 0.0};
    std::size_t k = 0;
    while (!(at < x[k + 1])) ++k;
    const double slope = (r[k + 1] - r[k]) / (x[k + 1] - x[k]);
    return {r[k] - r.front() + slope * (at - x[k]), slope};
}

void expect_same_everywhere(const std::vector<double>& x, const std::vector<double>& r) {
    const auto road = RoadSource<double>::profile({x.data(), x.size()}, {r.data(), r.size()});
    ASSERT_EQ(road.check(), RoadStatus::ok);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> where(x.front() - 1.0, x.back() + 1.0);
    std::vector<double> probes(x.begin(), x.end());  // exactly on every sample
    for (int i = 0; i < 20000; ++i) probes.push_back(where(rng));
    for (double at : probes) {
        const RoadPoint<double> got = road.at(at);
        const RoadPoint<double> want = scan(x, r, at);
        // The same segment and formula: equal to rounding of one interpolation.
        ASSERT_NEAR(got.elevation_m, want.elevation_m, 1e-15) << at;
        ASSERT_EQ(got.slope, want.slope) << at;
    }
}

TEST(ProfileLookup, EvenlySpacedProfileByIndexMatchesAScan) {
    std::vector<double> x, r;
    for (int i = 0; i <= 2000; ++i) {
        x.push_back(12.5 + 0.05 * i);  // 0.05 m spacing, as the ISO roads and the CRG scans
        r.push_back(0.01 * std::sin(0.37 * i) + 0.002 * std::cos(1.9 * i));
    }
    expect_same_everywhere(x, r);
}

TEST(ProfileLookup, UnevenProfileByBinarySearchMatchesAScan) {
    std::vector<double> x{0.0}, r{0.0};
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> gap(0.001, 0.5), height(-0.02, 0.02);
    for (int i = 0; i < 3000; ++i) {
        x.push_back(x.back() + gap(rng));
        r.push_back(height(rng));
    }
    expect_same_everywhere(x, r);
}

TEST(ProfileLookup, TwoSampleProfileAndTheFlatExtensions) {
    const std::vector<double> x{2.0, 4.0}, r{1.0, 1.5};
    expect_same_everywhere(x, r);
    const auto road = RoadSource<double>::profile({x.data(), 2}, {r.data(), 2});
    EXPECT_EQ(road.at(0.0).elevation_m, 0.0);  // before: the first elevation, relative
    EXPECT_EQ(road.at(9.0).elevation_m, 0.5);  // after: the last one
    EXPECT_EQ(road.at(3.0).slope, 0.25);
}

}  // namespace
}  // namespace halftruck
