// Spec sections 3 and 7, switch large_angle alone: exact pitch kinematics, which
// agree with the small-angle half car for small theta and depart from it for large.
#include <gtest/gtest.h>

#include <cmath>

#include "halftruck/model/half_truck_model.hpp"

namespace halftruck {
namespace {

ModelFeatures only_large_angle() {
    ModelFeatures f = ModelFeatures::linear();
    f.large_angle = true;
    return f;
}

StateRate<double> rate_at_pitch(const ModelFeatures& f, double theta, double vtheta) {
    HalfTruckModel<double> model;
    EXPECT_TRUE(model.initialize(paper_truck(), f).ok());
    VehicleState<double> y{};
    y.theta_rad = theta;
    y.vtheta_radps = vtheta;
    const RoadPoint<double> flat{0.0, 0.0};
    return model.evaluate(y, flat, flat, 0.0).rate;
}

// The largest relative difference of the four accelerations, each against its own size
// (a norm would be ruled by the wheels' large accelerations and hide the pitch).
double relative_difference(double theta) {
    const StateRate<double> big = rate_at_pitch(only_large_angle(), theta, 0.1);
    const StateRate<double> small = rate_at_pitch(ModelFeatures::linear(), theta, 0.1);
    const double b[] = {big.vz, big.vtheta, big.vzf, big.vzr};
    const double s[] = {small.vz, small.vtheta, small.vzf, small.vzr};
    double worst = 0.0;
    for (int i = 0; i < 4; ++i) worst = std::fmax(worst, std::fabs(b[i] - s[i]) / std::fabs(s[i]));
    return worst;
}

TEST(LargeAngle, AgreesWithSmallAngleForTinyPitch) {
    // With h_f = h_r = 0 (the defaults) the variants differ by sin th vs th (th^3/6) in the
    // mount displacement and by cos th vs 1 (th^2/2 = 5e-9, twice over in the damper's
    // moment) in the arm and mount rate: ~1e-8 relative at 1e-4 rad (8e-9 measured). 1e-6
    // leaves a 100-fold margin, while a first-order mistake (a wrong arm, a missing term)
    // would show at ~1e-4 or more.
    EXPECT_LT(relative_difference(1e-4), 1e-6);
}

TEST(LargeAngle, DepartsFromSmallAngleForLargePitch) {
    // At 0.2 rad the pitch stiffness moment goes as sin th cos th instead of th: 2.6 % less
    // (the bounce and wheel forces go as sin th: 0.7 %).
    const double diff = relative_difference(0.2);
    EXPECT_GT(diff, 0.01);
    EXPECT_LT(diff, 0.05);  // and not some unrelated blow-up
}

// The large-angle evaluation against the spec's formulas worked out by hand, with mount
// heights and a comfort point off the CG so that every term of section 3 and 10 counts.
TEST(LargeAngle, MatchesTheSpecFormulasTermByTerm) {
    VehicleParams p = paper_truck();
    p.front_mount_z_m = 0.6;
    p.rear_mount_z_m = -0.4;
    p.comfort_point_x_m = 1.2;
    p.comfort_point_z_m = 0.7;
    HalfTruckModel<double> model;
    ASSERT_TRUE(model.initialize(p, only_large_angle()).ok());
    VehicleState<double> y{};
    y.z_m = 0.02;
    y.theta_rad = 0.2;
    y.zf_m = 0.01;
    y.zr_m = -0.005;
    y.vz_mps = 0.3;
    y.vtheta_radps = -0.4;
    y.vzf_mps = 0.2;
    y.vzr_mps = 0.1;
    const RoadPoint<double> front_road{0.03, 0.2}, rear_road{-0.01, -0.1};
    const double v = 10.0;
    const ModelEvaluation<double> e = model.evaluate(y, front_road, rear_road, v);

    const StaticEquilibrium eq = static_equilibrium(p, false);
    const double s = std::sin(y.theta_rad), c = std::cos(y.theta_rad);
    auto strut = [&](double a, double h, double k, double cd, double d0, double zi, double vzi, double* rho) {
        const double u = y.z_m + a * s - h * (1.0 - c);
        const double du = y.vz_mps + (a * c - h * s) * y.vtheta_radps;
        *rho = a * c - h * s;
        return k * (d0 + zi - u) + cd * (vzi - du);
    };
    double rho_f = 0.0, rho_r = 0.0;
    const double pf = strut(p.front_axle_x_m, p.front_mount_z_m, p.front_stiffness_npm, p.front_damping_nspm,
                            eq.front.spring_compression_m, y.zf_m, y.vzf_mps, &rho_f);
    const double pr = strut(p.rear_axle_x_m, p.rear_mount_z_m, p.rear_stiffness_npm, p.rear_damping_nspm,
                            eq.rear.spring_compression_m, y.zr_m, y.vzr_mps, &rho_r);
    const double tf =
        p.front_tire_stiffness_npm * (eq.front.tire_compression_m + front_road.elevation_m - y.zf_m) +
        p.front_tire_damping_nspm * (v * front_road.slope - y.vzf_mps);
    const double tr =
        p.rear_tire_stiffness_npm * (eq.rear.tire_compression_m + rear_road.elevation_m - y.zr_m) +
        p.rear_tire_damping_nspm * (v * rear_road.slope - y.vzr_mps);
    const double g = p.gravity_mps2;
    const double zdd = (pf + pr) / p.sprung_mass_kg - g;
    const double thdd = (pf * rho_f + pr * rho_r) / p.pitch_inertia_kgm2;
    const double comfort =
        zdd + (p.comfort_point_x_m * c - p.comfort_point_z_m * s) * thdd -
        (p.comfort_point_x_m * s + p.comfort_point_z_m * c) * y.vtheta_radps * y.vtheta_radps;
    // Accelerations of O(10-100 m/s^2) formed from forces of O(1e5 N) that cancel against
    // gravity: rounding ~1e-13 m/s^2 absolute; 1e-9 is generous, and a missing term is
    // at least ~1e-3 m/s^2 here.
    constexpr double kAbs = 1e-9;
    EXPECT_NEAR(e.rate.vz, zdd, kAbs);
    EXPECT_NEAR(e.rate.vtheta, thdd, kAbs);
    EXPECT_NEAR(e.rate.vzf, (tf - pf) / p.front_unsprung_mass_kg - g, kAbs);
    EXPECT_NEAR(e.rate.vzr, (tr - pr) / p.rear_unsprung_mass_kg - g, kAbs);
    EXPECT_NEAR(e.comfort_acc_mps2, comfort, kAbs);
    EXPECT_EQ(e.rate.z, y.vz_mps);
    EXPECT_EQ(e.rate.theta, y.vtheta_radps);
}

}  // namespace
}  // namespace halftruck
