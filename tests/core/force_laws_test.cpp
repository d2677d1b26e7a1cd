// Spec section 5, the strut's laws: non-linear damper (eq. 21 with blow-off) and
// hardening spring (eq. 20), at the force-law level and as the model applies them.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

#include "halftruck/model/half_truck_model.hpp"

namespace halftruck {
namespace {

constexpr double kC = 500.0;     // N s/m, the paper's damping
constexpr double kAlpha = 0.38;  // s/m
constexpr double kK = 450000.0;  // N/m
constexpr double kBeta = 0.3;    // 1/m

// Every law is a handful of multiplications; 1e-12 relative is some thousand ulps.
constexpr double kRel = 1e-12;

TEST(Damper, ReboundExceedsCompression) {
    const auto law = DamperLaw<double>::make(kC, kAlpha, true);
    for (double v : {0.01, 0.1, 0.5, 1.0, 1.3, 2.0, 5.0}) {
        const double compression = damper_force<double>(law, v);
        const double rebound = damper_force<double>(law, -v);
        EXPECT_GT(compression, 0.0) << v;
        EXPECT_LT(rebound, 0.0) << v;
        EXPECT_GT(std::fabs(rebound), std::fabs(compression)) << v;
        // Rebound follows c |v| (1 + alpha |v|) at every rate: no blow-off in rebound.
        EXPECT_NEAR(-rebound, kC * v * (1.0 + kAlpha * v), kRel * kC * v * (1.0 + kAlpha * v)) << v;
    }
    // The linear law is odd: no asymmetry when the switch is off.
    const auto linear = DamperLaw<double>::make(kC, kAlpha, false);
    EXPECT_EQ(damper_force<double>(linear, -0.7), -damper_force<double>(linear, 0.7));
    EXPECT_EQ(damper_force<double>(linear, 0.7), kC * 0.7);
}

TEST(Damper, BlowOffAboveHalfOverAlpha) {
    const auto law = DamperLaw<double>::make(kC, kAlpha, true);
    const double rate = 1.0 / (2.0 * kAlpha);
    const double plateau = kC / (4.0 * kAlpha);
    // Up to the blow-off rate, c v (1 - alpha v).
    for (double v : {0.2, 0.8, 1.2})
        EXPECT_NEAR(damper_force<double>(law, v), kC * v * (1.0 - kAlpha * v), kRel * kC);
    // Above it, constant c / (4 alpha): the force never falls as the rate grows.
    for (double v : {rate * (1.0 + 1e-9), 1.5, 3.0, 100.0})
        EXPECT_NEAR(damper_force<double>(law, v), plateau, kRel * plateau);
    // Continuous at the blow-off rate: the parabola's vertex meets the plateau. Just below
    // it the parabola is flat, so a 1e-6 step in rate changes the force by ~c alpha 1e-12.
    EXPECT_NEAR(damper_force<double>(law, rate), plateau, kRel * plateau);
    EXPECT_NEAR(damper_force<double>(law, rate * (1.0 - 1e-6)), plateau, 1e-9 * plateau);
    // Monotone non-decreasing in compression.
    double previous = damper_force<double>(law, -3.0);
    for (double v = -3.0; v <= 3.0; v += 0.01) {
        const double d = damper_force<double>(law, v);
        EXPECT_GE(d, previous) << v;
        previous = d;
    }
}

TEST(Spring, HardensInCompressionOnly) {
    for (double d : {1e-4, 0.01, 0.05, 0.2}) {
        EXPECT_GT(spring_force<double>(kK, kBeta, d, true), kK * d) << d;
        EXPECT_NEAR(spring_force<double>(kK, kBeta, d, true), kK * d * (1.0 + kBeta * d), kRel * kK * d) << d;
    }
    for (double d : {-1e-4, -0.01, -0.2}) EXPECT_EQ(spring_force<double>(kK, kBeta, d, true), kK * d) << d;
    EXPECT_EQ(spring_force<double>(kK, kBeta, 0.0, true), 0.0);
    EXPECT_EQ(spring_force<double>(kK, kBeta, 0.05, false), kK * 0.05);
}

TEST(Spring, SlopeIsContinuousThroughTheFreeLength) {
    // One-sided difference quotients at d = 0: k on the extension side, k (1 + beta eps)
    // on the compression side, so they differ by k beta eps = 1.35e-3 N/m at eps = 1e-8:
    // they agree to 1e-8 relative of k. (A kink as small as a 1e-6 change of slope fails.)
    const double eps = 1e-8;
    const double right =
        (spring_force<double>(kK, kBeta, eps, true) - spring_force<double>(kK, kBeta, 0.0, true)) / eps;
    const double left =
        (spring_force<double>(kK, kBeta, 0.0, true) - spring_force<double>(kK, kBeta, -eps, true)) / eps;
    EXPECT_NEAR(right, kK, 1e-7 * kK);  // rounding of a quotient over 1e-8: ~1e-8 relative
    EXPECT_NEAR(left, kK, 1e-7 * kK);
    EXPECT_NEAR(right - left, 0.0, 1e-7 * kK);
}

// The model applies the laws to the strut's compression and its rate: with only the
// damper switched on, a front axle moving up at v (body still) is a compression rate v.
TEST(Damper, ModelUsesTheNonlinearLawPerBodyMass) {
    ModelFeatures f = ModelFeatures::linear();
    f.damper = true;
    HalfTruckModel<double> model;
    ASSERT_TRUE(model.initialize(paper_truck(), f).ok());
    const RoadPoint<double> flat{0.0, 0.0};
    const double ms = paper_truck().sprung_mass_kg;
    for (double v : {0.5, -0.5, 2.0}) {
        VehicleState<double> y{};
        y.vzf_mps = v;
        const double expected = v > 1.0 / (2.0 * kAlpha) ? kC / (4.0 * kAlpha) : kC * v * (1.0 - kAlpha * v);
        EXPECT_NEAR(model.evaluate(y, flat, flat, 0.0).front.damper * ms, expected, kRel * kC) << v;
    }
}

// With only the spring switched on, a compression d0 + 0.05 m gives k d (1 + beta d).
TEST(Spring, ModelUsesTheHardeningLawAboutItsOwnStaticCompression) {
    ModelFeatures f = ModelFeatures::linear();
    f.spring = true;
    HalfTruckModel<double> model;
    ASSERT_TRUE(model.initialize(paper_truck(), f).ok());
    const double d0 = model.equilibrium().front.spring_compression_m;
    VehicleState<double> y{};
    y.zf_m = 0.05;
    const RoadPoint<double> flat{0.0, 0.0};
    const double d = d0 + 0.05;
    const double s = model.evaluate(y, flat, flat, 0.0).front.spring * paper_truck().sprung_mass_kg;
    EXPECT_NEAR(s, kK * d * (1.0 + kBeta * d), kRel * kK * d);
}

}  // namespace
}  // namespace halftruck
