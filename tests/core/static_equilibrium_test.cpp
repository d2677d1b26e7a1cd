// Spec section 4: the static equilibrium on a level road.
#include "halftruck/model/static_equilibrium.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

namespace halftruck {
namespace {

TEST(StaticEquilibrium, PaperTruckFiguresOfTheSpec) {
    const StaticEquilibrium eq = static_equilibrium(paper_truck(), false);
    // The spec prints loads to the newton and compressions to 0.1 mm: half a unit of the
    // last printed digit is the tolerance.
    EXPECT_NEAR(eq.front.load_n, 24721.0, 0.5);
    EXPECT_NEAR(eq.rear.load_n, 43949.0, 0.5);
    EXPECT_NEAR(eq.front.tire_compression_m, 10.2e-3, 0.05e-3);
    EXPECT_NEAR(eq.rear.tire_compression_m, 17.6e-3, 0.05e-3);
    // The exact lever rule: W_f = M g (-a_r) / b, W_r = M g a_f / b (a few ulps).
    EXPECT_NEAR(eq.front.load_n, 7000.0 * 9.81 * 1.8 / 5.0, 1e-12 * eq.front.load_n);
    EXPECT_NEAR(eq.rear.load_n, 7000.0 * 9.81 * 3.2 / 5.0, 1e-12 * eq.rear.load_n);
    // The loads carry the whole body; the tire also carries the axle.
    EXPECT_NEAR(eq.front.load_n + eq.rear.load_n, 7000.0 * 9.81, 1e-12 * 7000.0 * 9.81);
    EXPECT_NEAR(eq.front.tire_compression_m, (eq.front.load_n + 600.0 * 9.81) / 3e6, 1e-15);
    // Linear spring: d0 = W / k.
    EXPECT_NEAR(eq.front.spring_compression_m, eq.front.load_n / 450000.0, 1e-15);
    EXPECT_NEAR(eq.rear.spring_compression_m, eq.rear.load_n / 700000.0, 1e-15);
}

TEST(StaticEquilibrium, HardeningSpringSolvesItsOwnLaw) {
    const VehicleParams p = paper_truck();
    const StaticEquilibrium lin = static_equilibrium(p, false);
    const StaticEquilibrium eq = static_equilibrium(p, true);
    const struct {
        double k, load, d0, linear_d0;
    } axles[] = {
        {p.front_stiffness_npm, eq.front.load_n, eq.front.spring_compression_m,
         lin.front.spring_compression_m},
        {p.rear_stiffness_npm, eq.rear.load_n, eq.rear.spring_compression_m, lin.rear.spring_compression_m}};
    for (const auto& a : axles) {
        // k d0 (1 + beta d0) = W: the Newton-polished root is good to the last bits, so
        // 1e-12 relative (the figure) is some thousand ulps.
        EXPECT_NEAR(a.k * a.d0 * (1.0 + p.spring_beta_per_m * a.d0), a.load, 1e-12 * a.load);
        EXPECT_GT(a.d0, 0.0);                 // the positive root
        EXPECT_LT(a.d0, a.linear_d0);         // a hardening spring compresses less
        EXPECT_GT(a.d0, 0.95 * a.linear_d0);  // but only by beta d0 ~ 2 %
    }
    // The tire does not care about the spring law.
    EXPECT_EQ(eq.front.tire_compression_m, lin.front.tire_compression_m);
    EXPECT_EQ(eq.rear.tire_compression_m, lin.rear.tire_compression_m);
}

// A stiff law near the linear limit (tiny beta) and a soft one (big beta) still solve.
TEST(StaticEquilibrium, RootIsAccurateForAnyBeta) {
    for (double beta : {1e-9, 0.3, 10.0, 1e4}) {
        const double d0 = static_spring_compression(450000.0, beta, 24721.2, true);
        EXPECT_NEAR(450000.0 * d0 * (1.0 + beta * d0), 24721.2, 1e-12 * 24721.2) << beta;
    }
    // beta = 0 is the linear law.
    EXPECT_EQ(static_spring_compression(450000.0, 0.0, 24721.2, true), 24721.2 / 450000.0);
}

}  // namespace
}  // namespace halftruck
