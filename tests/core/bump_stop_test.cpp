// Spec sections 5 and 7, switch bump_stop alone: B = k_b max(0, d - d0 - g) acts
// only once the suspension has closed its clearance g (0.08 m) from the static position.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "halftruck/model/ride_simulation.hpp"
#include "halftruck/model/run_length.hpp"

namespace halftruck {
namespace {

struct BumpStopTrace {
    double max_travel = 0.0;
    int acting_steps = 0;
    bool law_broken = false;
};

BumpStopTrace ride(double height_m, const ModelFeatures& f) {
    const VehicleParams p = paper_truck();
    const auto road = RoadSource<double>::half_sine(height_m, 1.0, kObstacleLeadM);
    const double speed = 30.0 / 3.6;
    RideSimulation<double> sim;
    EXPECT_TRUE(sim.initialize(p, f, road, speed, 1e-3, 0.0).ok());
    const double duration = default_duration_s(road, p.wheelbase_m(), speed, 0.0);
    const double k_b[] = {p.front_bump_stiffness() / p.sprung_mass_kg,
                          p.rear_bump_stiffness() / p.sprung_mass_kg};
    const double g[] = {p.front_bump_clearance_m, p.rear_bump_clearance_m};
    BumpStopTrace t;
    while (sim.time_s() < duration) {
        sim.step();
        const AxleForces<double>* axles[] = {&sim.current().front, &sim.current().rear};
        for (int i = 0; i < 2; ++i) {
            const AxleForces<double>& a = *axles[i];
            t.max_travel = std::max(t.max_travel, a.suspension_travel_m);
            if (a.bump_stop != 0.0) ++t.acting_steps;
            if (a.suspension_travel_m <= g[i]) {
                t.law_broken = t.law_broken || a.bump_stop != 0.0;  // exactly zero inside the clearance
            } else {
                // Beyond it, positive and k_b (travel - g): the same product the law forms,
                // so agreement to a few ulps (1e-12 relative is generous).
                const double expected = k_b[i] * (a.suspension_travel_m - g[i]);
                t.law_broken = t.law_broken || !(a.bump_stop > 0.0) ||
                               std::fabs(a.bump_stop - expected) > 1e-12 * expected;
            }
            // The strut force includes it.
            t.law_broken = t.law_broken || a.suspension != a.spring + a.damper + a.bump_stop;
        }
    }
    return t;
}

ModelFeatures only_bump_stop() {
    ModelFeatures f = ModelFeatures::linear();
    f.bump_stop = true;
    return f;
}

TEST(BumpStop, ActsBeyondTheClearanceOnTheBigBump) {
    const BumpStopTrace t = ride(0.2, only_bump_stop());
    std::printf("bump stop, 0.2 m bump: max travel %.4f m, %d acting axle-steps\n", t.max_travel,
                t.acting_steps);
    EXPECT_GT(t.max_travel, 0.08);
    EXPECT_GT(t.acting_steps, 0);
    EXPECT_FALSE(t.law_broken);
}

TEST(BumpStop, NeverActsOnASmallBump) {
    const BumpStopTrace t = ride(0.02, only_bump_stop());
    EXPECT_LT(t.max_travel, 0.08);
    EXPECT_EQ(t.acting_steps, 0);
    EXPECT_FALSE(t.law_broken);
}

// With the switch off the model has no bump stop however far the strut travels.
TEST(BumpStop, SwitchedOffItNeverActs) {
    const BumpStopTrace t = ride(0.2, ModelFeatures::linear());
    EXPECT_GT(t.max_travel, 0.08);
    EXPECT_EQ(t.acting_steps, 0);
}

// Force-law level (suspension_force.hpp).
TEST(BumpStop, ForceLaw) {
    EXPECT_EQ(bump_stop_force<double>(1e6, 0.08, 0.0), 0.0);
    EXPECT_EQ(bump_stop_force<double>(1e6, 0.08, 0.08), 0.0);
    EXPECT_EQ(bump_stop_force<double>(1e6, 0.08, -0.2), 0.0);  // rebound: never pulls
    // 1e6 * 0.02 = 2e4; the subtraction 0.1 - 0.08 carries a few ulps of 0.1: 1e-9 relative.
    EXPECT_NEAR(bump_stop_force<double>(1e6, 0.08, 0.1), 2e4, 2e4 * 1e-9);
}

}  // namespace
}  // namespace halftruck
