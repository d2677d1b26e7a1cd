// The road under W wheels at once (host-sim/src/lanes/lane_road_lookup.hpp)
// against the core's RoadSource::at() for each wheel, the reference, on every
// kind of road the lanes take together, at positions before, on, between and
// beyond the features (every branch of at()).
//
// Tolerances: the lookup does at()'s operations in at()'s order, so profiles
// and trapezoids are equal bit for bit in double and float, and so is a float
// half-sine (the core's own sine polynomial). A double half-sine takes its
// sine and cosine from Cephes' polynomials rather than libm: within 2 ulp of
// the height and the slope scale (each polynomial within an ulp of the true
// value, libm's within half an ulp; an elevation of 6 cm gets 2e-17 m).
#include "lanes/lane_road_lookup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "road/iso8608_road.hpp"

namespace halftruck::host {
namespace {

constexpr int kW = 8;

template <typename S>
void expect_as_core(const RoadSource<S>& road, const std::vector<double>& places_m, double ulps,
                    const std::string& name) {
    using P = Position<S>;
    LaneRoadLookup<S, kW> lookup;
    lookup.setup(road);
    ASSERT_TRUE(lookup.together()) << name;
    typename LaneRoadLookup<S, kW>::Cells cells;  // kept from one lookup to the next, as a wheel's
    const double height = std::fabs(as_double(road.height_m()));
    // Forward as a truck drives, then backward (each wheel's cell is stale).
    const std::vector<double> backward(places_m.rbegin(), places_m.rend());
    for (const std::vector<double>* pass : {&places_m, &backward}) {
        const std::vector<double>& places = *pass;
        for (std::size_t first = 0; first < places.size(); first += kW) {
            P x[kW];
            S elevation[kW], slope[kW];
            for (int l = 0; l < kW; ++l) {
                const std::size_t i = first + static_cast<std::size_t>(l);
                x[l] = P(i < places.size() ? places[i] : places.back());
            }
            lookup.at(x, elevation, slope, cells);
            for (int l = 0; l < kW; ++l) {
                const RoadPoint<S> core = road.at(x[l]);
                SCOPED_TRACE(name + " at " + std::to_string(static_cast<double>(x[l])) + " m");
                if (ulps == 0.0) {
                    EXPECT_EQ(elevation[l], core.elevation_m);
                    EXPECT_EQ(slope[l], core.slope);
                } else {
                    const double slope_scale = height * M_PI / static_cast<double>(road.length_m());
                    EXPECT_NEAR(elevation[l], core.elevation_m, ulps * 2.2e-16 * height);
                    EXPECT_NEAR(slope[l], core.slope, ulps * 2.2e-16 * slope_scale);
                }
            }
        }
    }
}

// Every millimetre from `from` to `to`, and the ends exactly.
std::vector<double> places(double from_m, double to_m, double step_m = 0.001) {
    std::vector<double> x;
    for (double m = from_m; m <= to_m; m += step_m) x.push_back(m);
    x.push_back(to_m);
    return x;
}

template <typename S>
void expect_every_road_as_core(double sine_ulps) {
    using L = typename Quantities<S>::length;
    // Obstacles short enough for the model's own formats and longer ones.
    expect_as_core(RoadSource<S>::half_sine(lit<L>(0.1), 1.0, 1.0), places(0.0, 2.5), sine_ulps,
                   "half-sine 1 m");
    expect_as_core(RoadSource<S>::half_sine(lit<L>(0.06), 10.0, 1.0), places(0.0, 12.0, 0.0037), sine_ulps,
                   "half-sine 10 m");
    expect_as_core(RoadSource<S>::half_sine(lit<L>(-0.04), 3.0, 2.0), places(1.0, 6.0), sine_ulps, "a dip");
    expect_as_core(RoadSource<S>::trapezoid(lit<L>(0.1), 0.3, 0.1, 1.0), places(0.5, 1.5), 0.0, "trapezoid");
    expect_as_core(RoadSource<S>::trapezoid(lit<L>(0.05), 20.0, 9.0, 1.0), places(0.0, 22.0, 0.0071), 0.0,
                   "trapezoid with 9 m ramps");
    expect_as_core(RoadSource<S>::trapezoid(lit<L>(0.1), 1.0, 0.0, 1.0), places(0.5, 2.5), 0.0, "a step");
    expect_as_core(RoadSource<S>::flat(), places(0.0, 1.0), 0.0, "flat");

    // Evenly spaced profiles: ISO 8608 at 5 cm, level beyond or on a run-out
    // grade, and samples 10 m apart (beyond the model's 8 m formats).
    const RoadProfile iso = iso8608_profile('B', 30.0, 0.05, 3);
    const std::vector<L> heights(iso.elevation_m.begin(), iso.elevation_m.end());
    const Span<const double> d{iso.distance_m.data(), iso.distance_m.size()};
    const Span<const L> e{heights.data(), heights.size()};
    expect_as_core(RoadSource<S>::profile(d, e), places(-1.0, 31.0), 0.0, "ISO 8608 class B");
    expect_as_core(RoadSource<S>::profile(d, e).with_run_out_grade(0.03),
                   places(25.0, 30.0 + RoadSource<S>::kRunOutM + 5.0, 0.013), 0.0, "with a run-out grade");
    const std::vector<double> wide_d = {0.0, 10.0, 20.0, 30.0};
    const std::vector<L> wide_e = {lit<L>(0.2), lit<L>(0.3), lit<L>(0.1), lit<L>(0.25)};
    expect_as_core(RoadSource<S>::profile({wide_d.data(), wide_d.size()}, {wide_e.data(), wide_e.size()}),
                   places(-1.0, 31.0, 0.0093), 0.0, "samples 10 m apart");
}

TEST(LaneRoadLookup, DoubleWheelsSeeTheCoresRoad) {
    expect_every_road_as_core<double>(2.0);
}

TEST(LaneRoadLookup, FloatWheelsSeeTheCoresRoadBitForBit) {
    expect_every_road_as_core<float>(0.0);
}

TEST(LaneRoadLookup, RoutesAndUnevenProfilesAreLeftToEachLane) {
    const std::vector<double> d = {0.0, 0.05, 0.2, 0.3};
    const std::vector<double> e = {0.0, 0.01, 0.02, 0.0};
    LaneRoadLookup<double, kW> lookup;
    lookup.setup(RoadSource<double>::profile({d.data(), d.size()}, {e.data(), e.size()}));
    EXPECT_FALSE(lookup.together());
    lookup.setup(RoadSource<double>::route(nullptr, 0.0, 1.0));
    EXPECT_FALSE(lookup.together());
}

}  // namespace
}  // namespace halftruck::host
