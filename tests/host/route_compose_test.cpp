// `road compose` specs and the compact route table built from a profile.
#include "road/route_compose.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "input_error_message.hpp"
#include "road/route_table.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;

TEST(RouteCompose, SegmentsEndToEndContinuingTheirHeight) {
    const ComposedRoute r = compose_route(
        "spacing 0.1\nflat 10  # level\nbump 0.06 10\ntrapezoid 0.05 4 1\npothole 0.04 2 0.5\n", "r.spec");
    ASSERT_EQ(r.stretches.size(), 4u);
    EXPECT_EQ(r.stretches[1].kind, "bump");
    EXPECT_DOUBLE_EQ(r.stretches[1].from_m, 10.0);
    EXPECT_DOUBLE_EQ(r.stretches[1].to_m, 20.0);
    EXPECT_EQ(r.stretches[0].text, "flat 10");
    const auto& x = r.profile.distance_m;
    const auto& z = r.profile.elevation_m;
    ASSERT_EQ(x.size(), 261u);
    EXPECT_NEAR(x.back(), 26.0, 1e-9);
    EXPECT_NEAR(z[150], 0.06, 1e-12);   // the hump's top at 15 m
    EXPECT_NEAR(z[220], 0.05, 1e-12);   // the plateau
    EXPECT_NEAR(z[250], -0.04, 1e-12);  // the pothole's floor
    EXPECT_NEAR(z.back(), 0.0, 1e-12);
}

TEST(RouteCompose, Iso8608AndFiles) {
    const std::string data = HALFTRUCK_TEST_DATA_DIR;
    const ComposedRoute r = compose_route(
        "iso8608 B 20 3\nfile " + data + "/opencrg/handmade_straight.crg track-v=0\n", "r.spec");
    ASSERT_EQ(r.stretches.size(), 2u);
    EXPECT_DOUBLE_EQ(r.stretches[0].to_m, 20.0);
    EXPECT_GT(r.stretches[1].to_m, r.stretches[1].from_m);
}

TEST(RouteCompose, ErrorsNameTheSpecAndLine) {
    const auto msg = [](const std::string& text) {
        return input_error_message([&] { compose_route(text, "r.spec"); });
    };
    EXPECT_THAT(msg(""), HasSubstr("r.spec: no segments"));
    EXPECT_THAT(msg("flat 10\nhill 3\n"), HasSubstr("r.spec:2: unknown segment 'hill'"));
    EXPECT_THAT(msg("bump 0.1\n"), HasSubstr("r.spec:1: expected 'bump H L', got 1 values"));
    EXPECT_THAT(msg("flat x\n"), HasSubstr("r.spec:1: length 'x' is not a number"));
    EXPECT_THAT(msg("flat -1\n"), HasSubstr("r.spec:1: length -1"));
    EXPECT_THAT(msg("trapezoid 0.1 2 1.5\n"), HasSubstr("r.spec:1: ramp 1.5: must satisfy 0 <= R <= L/2"));
    // A negative depth built a 5 cm plateau without a word (issue 18).
    EXPECT_THAT(
        msg("flat 10\npothole -0.05 1.2 0.3\n"),
        HasSubstr("r.spec:2: pothole depth -0.05: must be greater than zero (a depth is measured down; "
                  "a raised plateau is 'trapezoid 0.05 1.2 0.3')"));
    EXPECT_THAT(msg("pothole 0 1.2 0.3\n"),
                HasSubstr("r.spec:1: pothole depth 0: must be greater than zero"));
    EXPECT_THAT(msg("flat 1\nspacing 0.1\n"),
                HasSubstr("r.spec:2: 'spacing' must come before the first segment"));
    EXPECT_THAT(msg("iso8608 Z 10 1\n"), HasSubstr("r.spec:1: "));
    EXPECT_THAT(msg("iso8608 A 10 -1\n"), HasSubstr("r.spec:1: iso8608 seed '-1'"));
    EXPECT_THAT(msg("file nowhere.csv\n"), HasSubstr("r.spec:1: cannot open 'nowhere.csv'"));
    EXPECT_THAT(msg("file x.csv colour=red\n"), HasSubstr("r.spec:1: file option 'colour=red'"));
}

TEST(RouteTable, SmallestQuantumThatHoldsTheRange) {
    RoadProfile p;
    for (int i = 0; i <= 100; ++i) {
        p.distance_m.push_back(0.05 * i);
        p.elevation_m.push_back(200.0 + 0.01 * std::sin(i));
    }
    const RouteTable fine = RouteTable::from_profile(p, "p.csv");
    EXPECT_EQ(fine.route().quantum_m, 1e-4);
    EXPECT_LE(fine.max_error_m(), 0.5e-4 + 1e-12);
    EXPECT_EQ(fine.bytes(), 202u);
    EXPECT_NEAR(fine.route().elevation_m(7), p.elevation_m[7], 0.5e-4 + 1e-12);
    p.elevation_m[50] = 210.0;  // a 10 m range: 0.2 mm counts hold +-6.5 m
    EXPECT_EQ(RouteTable::from_profile(p, "p.csv").route().quantum_m, 2e-4);
    p.elevation_m[50] = 600.0;
    EXPECT_THAT(input_error_message([&] { RouteTable::from_profile(p, "p.csv"); }),
                HasSubstr("p.csv: elevations from"));
}

TEST(RouteTable, UnevenProfilesAreResampled) {
    RoadProfile p;
    p.distance_m = {0.0, 0.3, 1.0, 2.0};
    p.elevation_m = {0.0, 0.03, 0.1, 0.0};
    const RouteTable t = RouteTable::from_profile(p, "p.csv", 0.1);
    EXPECT_EQ(t.route().count, 21u);
    EXPECT_NEAR(t.route().elevation_m(10), 0.1, 1e-4);
    EXPECT_NEAR(t.route().elevation_m(15), 0.05, 1e-4);
    const RouteTable copy = t;  // a copy points at its own table
    EXPECT_NE(copy.route().counts, t.route().counts);
    EXPECT_EQ(copy.route().elevation_m(15), t.route().elevation_m(15));
}

}  // namespace
}  // namespace halftruck::host
