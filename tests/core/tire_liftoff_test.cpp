// Spec sections 5 and 7, switch tire_liftoff alone: the tire pushes, never pulls.
// The paper's bump (half-sine 0.2 m x 1 m at 30 km/h) throws the wheels off the road.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <initializer_list>

#include "halftruck/model/ride_simulation.hpp"
#include "halftruck/model/run_length.hpp"

namespace halftruck {
namespace {

struct TireTrace {
    double min_tire = 0.0;       // smallest tire force seen, either axle (per wheel mass)
    int zero_steps = 0;          // steps with a tire force of exactly zero
    int airborne_steps = 0;      // steps with e <= 0
    bool pulled_in_air = false;  // a non-zero force while e <= 0
};

TireTrace ride_over_paper_bump(const ModelFeatures& f) {
    const auto road = RoadSource<double>::half_sine(0.2, 1.0, kObstacleLeadM);
    const double speed = 30.0 / 3.6;
    RideSimulation<double> sim;
    EXPECT_TRUE(sim.initialize(paper_truck(), f, road, speed, 1e-3, 0.0).ok());
    const double duration = default_duration_s(road, paper_truck().wheelbase_m(), speed, 0.0);
    TireTrace t;
    t.min_tire = sim.current().front.tire;
    while (sim.time_s() < duration) {
        sim.step();
        for (const AxleForces<double>* a : {&sim.current().front, &sim.current().rear}) {
            t.min_tire = std::min(t.min_tire, a->tire);
            if (a->tire == 0.0) ++t.zero_steps;
            if (a->tire_compression_m <= 0.0) {
                ++t.airborne_steps;
                if (a->tire != 0.0) t.pulled_in_air = true;
            }
        }
    }
    return t;
}

ModelFeatures only_liftoff() {
    ModelFeatures f = ModelFeatures::linear();
    f.tire_liftoff = true;
    return f;
}

TEST(TireLiftoff, WheelLeavesTheRoadAndTheTireNeverPulls) {
    const TireTrace t = ride_over_paper_bump(only_liftoff());
    std::printf("liftoff on: %d zero-force axle-steps, %d airborne axle-steps\n", t.zero_steps,
                t.airborne_steps);
    // Exact comparisons: the law is max(0, .) and an explicit 0 off the road, so the force
    // is never negative, not even by rounding, and exactly zero in the air.
    EXPECT_GE(t.min_tire, 0.0);
    EXPECT_GT(t.airborne_steps, 0);  // e <= 0: a wheel really left the road
    EXPECT_FALSE(t.pulled_in_air);
    EXPECT_GE(t.zero_steps, t.airborne_steps);  // zero in the air, and maybe also on landing
}

TEST(TireLiftoff, BilateralTirePullsOnTheSameBump) {
    const TireTrace t = ride_over_paper_bump(ModelFeatures::linear());
    std::printf("liftoff off: smallest tire force %.3f m/s^2 (per wheel mass)\n", t.min_tire);
    // The bilateral tire pulls the wheel down hard (many m/s^2 of pull), not by rounding.
    EXPECT_LT(t.min_tire, -1.0);
    EXPECT_GT(t.airborne_steps, 0);
    EXPECT_EQ(t.zero_steps, 0);
}

// Force-law level (tire_contact.hpp): in contact the unilateral law is the bilateral
// one clipped at zero; out of contact it is zero whatever the rate.
TEST(TireLiftoff, ForceLaw) {
    EXPECT_EQ(tire_force<double>(3e6, 1e3, 0.01, 0.5, true), tire_force<double>(3e6, 1e3, 0.01, 0.5, false));
    EXPECT_EQ(tire_force<double>(3e6, 1e3, 0.001, -10.0, true), 0.0);  // unloading faster than it can push
    EXPECT_LT(tire_force<double>(3e6, 1e3, 0.001, -10.0, false), 0.0);
    EXPECT_EQ(tire_force<double>(3e6, 1e3, 0.0, 5.0, true), 0.0);  // e = 0: off the road even if approaching
    EXPECT_EQ(tire_force<double>(3e6, 1e3, -0.01, 50.0, true), 0.0);
    EXPECT_LT(tire_force<double>(3e6, 1e3, -0.01, 0.0, false), 0.0);
}

}  // namespace
}  // namespace halftruck
