// `road compose` shapes start and end at the level they say, or are refused
// with the reason: ramps of 0 (a vertical step cannot be sampled), lengths and
// ramps that are not a whole number of spacings (the shape would be cut off
// its level), bumps too short for the spacing to draw, and file segments so
// short they would vanish.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "input_error_message.hpp"
#include "road/route_compose.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;

std::string refusal(const std::string& spec) {
    return input_error_message([&] { compose_route(spec, "r.spec"); });
}

TEST(RouteComposeLevels, EveryAcceptedShapeEndsWhereItStarted) {
    for (const char* shape : {"pothole 0.05 1.2 0.3", "trapezoid 0.1 1 0.05", "bump 0.08 3.5", "bump 0.1 0.2",
                              "trapezoid -0.07 4 2", "pothole 0.05 0.1 0.05"}) {
        const ComposedRoute r = compose_route(std::string("flat 5\n") + shape + "\nflat 5\n", "r.spec");
        // Exactly: the last sample of a shape is its end, at its level 0.
        EXPECT_EQ(r.profile.elevation_m.back(), 0.0) << shape;
        ASSERT_EQ(r.stretches.size(), 3u);
        const auto end = static_cast<std::size_t>(r.stretches[1].to_m / 0.05 + 0.5);
        EXPECT_EQ(r.profile.elevation_m[end], 0.0) << shape;
    }
}

TEST(RouteComposeLevels, ARampOfZeroIsRefused) {
    EXPECT_THAT(refusal("flat 5\npothole 0.05 1.2 0\nflat 5\n"),
                HasSubstr("r.spec:2: ramp 0: a vertical step cannot be sampled"));
    EXPECT_THAT(refusal("trapezoid 0.1 4 0\n"), HasSubstr("r.spec:1: ramp 0:"));
}

TEST(RouteComposeLevels, LengthsAndRampsOffTheSpacingAreRefused) {
    EXPECT_THAT(refusal("flat 5\nbump 0.08 3.52\nflat 5\n"),
                HasSubstr("r.spec:2: length 3.52: not a whole number of spacings (0.05 m): 3.5 or 3.55"));
    EXPECT_THAT(refusal("trapezoid 0.1 1.02 0.01\n"), HasSubstr("r.spec:1: length 1.02: not a whole number"));
    EXPECT_THAT(refusal("trapezoid 0.1 1 0.075\n"),
                HasSubstr("r.spec:1: ramp 0.075: not a whole number of spacings (0.05 m)"));
    EXPECT_THAT(refusal("spacing 0.1\nflat 10.05\n"),
                HasSubstr("r.spec:2: length 10.05: not a whole number"));
}

TEST(RouteComposeLevels, ABumpTheSpacingCannotDrawIsRefused) {
    EXPECT_THAT(refusal("bump 0.1 0.07\n"), HasSubstr("r.spec:1: length 0.07: not a whole number"));
    EXPECT_THAT(refusal("bump 0.1 0.15\n"),
                HasSubstr("r.spec:1: bump 0.1 0.15: 3 spacings; a half-sine needs at least 4"));
    EXPECT_THAT(refusal("bump 0.1 0.05\n"), HasSubstr("a half-sine needs at least 4"));
}

TEST(RouteComposeLevels, AFileShorterThanHalfASpacingIsRefused) {
    const std::string path = ::testing::TempDir() + "route_compose_levels_short.csv";
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("distance_m,elevation_m\n0,0\n0.01,0.002\n0.02,0.001\n", f);
    std::fclose(f);
    EXPECT_THAT(
        refusal("flat 5\nfile " + path + "\nflat 5\n"),
        HasSubstr("r.spec:2: file '" + path + "' is 0.02 m long, less than half the spacing (0.05 m)"));
}

}  // namespace
}  // namespace halftruck::host
