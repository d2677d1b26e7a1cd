// Spec section 6: at rest on a level road every acceleration is zero, by the
// construction of d_i0 and e_i0 (section 4). 10 s at 1 ms, both variants, both trucks.
#include <gtest/gtest.h>

#include <cmath>

#include "halftruck/model/ride_simulation.hpp"

namespace halftruck {
namespace {

struct RestCase {
    const char* name;
    VehicleParams params;
    ModelFeatures features;
};

// The static balance is computed in double from O(10 m/s^2) terms (g, k_i d_i0 / M_s,
// k_ti e_i0 / m_i), so the residual accelerations are rounding (5e-14 m/s^2 measured); the
// 1e-9 bound of the issue leaves a 10^4-fold margin for its growth over 10k steps, yet a
// static compression off by a micrometre (k/M_s * 1e-6 ~ 6e-5 m/s^2) would fail it.
constexpr double kRestTolerance = 1e-9;

void expect_at_rest(const RestCase& c) {
    SCOPED_TRACE(c.name);
    RideSimulation<double> sim;
    // A moving truck on a flat road: the speed must not matter either.
    const SimSetup setup = sim.initialize(c.params, c.features, RoadSource<double>::flat(), 20.0, 1e-3, 0.0);
    ASSERT_TRUE(setup.ok());
    double worst = 0.0;
    for (int i = 0; i <= 10000; ++i) {
        const ModelEvaluation<double>& e = sim.current();
        const double accs[] = {e.rate.vz, e.rate.vtheta, e.rate.vzf, e.rate.vzr, e.comfort_acc_mps2};
        for (double a : accs) worst = std::fmax(worst, std::fabs(a));
        if (i < 10000) sim.step();
    }
    EXPECT_EQ(sim.steps(), 10000u);
    EXPECT_LT(worst, kRestTolerance);
    // The displacements stay at the equilibrium too (they are integrals of the above).
    EXPECT_LT(std::fabs(sim.state().z_m), kRestTolerance);
    EXPECT_LT(std::fabs(sim.state().theta_rad), kRestTolerance);
}

TEST(Rest, AllAccelerationsVanishOnAFlatRoad) {
    const RestCase cases[] = {
        {"paper truck, linear", paper_truck(), ModelFeatures::linear()},
        {"paper truck, nonlinear", paper_truck(), ModelFeatures::nonlinear()},
        {"damped truck, linear", damped_example_truck(), ModelFeatures::linear()},
        {"damped truck, nonlinear", damped_example_truck(), ModelFeatures::nonlinear()},
    };
    for (const RestCase& c : cases) expect_at_rest(c);
}

// The same with mount heights and a comfort point off the CG: the large-angle terms
// must vanish at theta = 0 as well.
TEST(Rest, OffsetMountsAndComfortPointStayAtRest) {
    VehicleParams p = paper_truck();
    p.front_mount_z_m = 0.4;
    p.rear_mount_z_m = -0.3;
    p.comfort_point_x_m = 1.5;
    p.comfort_point_z_m = 0.8;
    expect_at_rest({"offset mounts, nonlinear", p, ModelFeatures::nonlinear()});
    expect_at_rest({"offset mounts, linear", p, ModelFeatures::linear()});
}

}  // namespace
}  // namespace halftruck
