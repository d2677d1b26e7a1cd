// Without damping the model is conservative: kinetic + spring + tire + gravity
// energy must stay constant along a free response on a flat road.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core_test_support.hpp"

namespace halftruck {
namespace {

// Potential of a spring law S(d) from its free length: 1/2 k d^2, plus k beta d^3 / 3
// in compression for the hardening law.
double spring_energy(double k, double beta, double d, bool nonlinear) {
    const double hardening = nonlinear && d > 0.0 ? k * beta * d * d * d / 3.0 : 0.0;
    return 0.5 * k * d * d + hardening;
}

// Total mechanical energy, with the gravity datum at the static equilibrium.
// Uses the spec's kinematics (section 3), large or small angle as the model does.
double mechanical_energy(const HalfTruckModel<double>& model, const VehicleParams& p,
                         const VehicleState<double>& y) {
    const ModelFeatures& f = model.features();
    const StaticEquilibrium& eq = model.equilibrium();
    const double s = f.large_angle ? std::sin(y.theta_rad) : y.theta_rad;
    const double c = f.large_angle ? std::cos(y.theta_rad) : 1.0;
    const double hf = f.large_angle ? p.front_mount_z_m : 0.0;
    const double hr = f.large_angle ? p.rear_mount_z_m : 0.0;
    const double uf = y.z_m + p.front_axle_x_m * s - hf * (1.0 - c);
    const double ur = y.z_m + p.rear_axle_x_m * s - hr * (1.0 - c);
    const double kinetic =
        0.5 *
        (p.sprung_mass_kg * y.vz_mps * y.vz_mps + p.pitch_inertia_kgm2 * y.vtheta_radps * y.vtheta_radps +
         p.front_unsprung_mass_kg * y.vzf_mps * y.vzf_mps + p.rear_unsprung_mass_kg * y.vzr_mps * y.vzr_mps);
    const double springs = spring_energy(p.front_stiffness_npm, p.spring_beta_per_m,
                                         eq.front.spring_compression_m + y.zf_m - uf, f.spring) +
                           spring_energy(p.rear_stiffness_npm, p.spring_beta_per_m,
                                         eq.rear.spring_compression_m + y.zr_m - ur, f.spring);
    const double ef = eq.front.tire_compression_m - y.zf_m, er = eq.rear.tire_compression_m - y.zr_m;
    const double tires =
        0.5 * p.front_tire_stiffness_npm * ef * ef + 0.5 * p.rear_tire_stiffness_npm * er * er;
    const double gravity = p.gravity_mps2 * (p.sprung_mass_kg * y.z_m + p.front_unsprung_mass_kg * y.zf_m +
                                             p.rear_unsprung_mass_kg * y.zr_m);
    return kinetic + springs + tires + gravity;
}

// Body displaced, each axle where its own forces balance for that body position
// (linearised: (k + k_t) z_i = k u_i): the state a truck has just after a slow
// bump. It rings mostly in the body modes.
VehicleState<double> displaced_body(const VehicleParams& p, double z, double theta) {
    VehicleState<double> y{};
    y.z_m = z;
    y.theta_rad = theta;
    y.zf_m = p.front_stiffness_npm * (z + p.front_axle_x_m * theta) /
             (p.front_stiffness_npm + p.front_tire_stiffness_npm);
    y.zr_m = p.rear_stiffness_npm * (z + p.rear_axle_x_m * theta) /
             (p.rear_stiffness_npm + p.rear_tire_stiffness_npm);
    return y;
}

// "Relative" must be relative to the oscillation's own energy, E0 - E_static. The
// total E holds the static spring and tire energy (~1 kJ) and a gravity term whose
// datum is arbitrary: relative to it, any drift could be made to look small.
double worst_relative_drift(const HalfTruckModel<double>& model, const VehicleParams& p,
                            VehicleState<double> y, double h, int steps) {
    const double e_static = mechanical_energy(model, p, VehicleState<double>{});
    const double e0 = mechanical_energy(model, p, y);
    const double excess = e0 - e_static;
    double worst = 0.0;
    for (int n = 0; n < steps; ++n) {
        y = test_support::rk4_flat_step(model, y, h);
        worst = std::fmax(worst, std::fabs(mechanical_energy(model, p, y) - e0) / excess);
    }
    return worst;
}

// RK4 is not symplectic: per step it removes (w h)^6 / 72 of a mode's energy. For the
// body modes (w ~ 14 rad/s) at 1 ms that is 1e-13 a step, 1e-9 over 10 s; for wheel hop
// (w ~ 77 rad/s) it would be 3e-9 a step, 3e-5 over 10 s. The displaced-body start keeps
// the wheel-hop share of the energy small (the axles start near their balance), so the
// expected drift is ~1e-8 and the 1e-6 holds with margin. A force that is not
// the gradient of this energy (a wrong sign, arm, static term or a left-in damping)
// changes the energy at first order in the amplitude and fails by orders of magnitude.
TEST(Energy, UndampedLinearModelConservesEnergy) {
    const VehicleParams p = test_support::undamped(paper_truck());
    HalfTruckModel<double> model;
    ASSERT_TRUE(model.initialize(p, ModelFeatures::linear()).ok());
    const VehicleState<double> y = displaced_body(p, 0.03, 0.01);
    const double drift = worst_relative_drift(model, p, y, 1e-3, 10000);
    std::printf("linear: worst relative energy drift over 10 s at 1 ms: %.3g\n", drift);
    EXPECT_LT(drift, 1e-6);
}

// The check can see a damper: the paper's own (light) dampings lose far more than 1e-6.
TEST(Energy, DampedModelLosesEnergy) {
    HalfTruckModel<double> model;
    ASSERT_TRUE(model.initialize(paper_truck(), ModelFeatures::linear()).ok());
    const double drift =
        worst_relative_drift(model, paper_truck(), displaced_body(paper_truck(), 0.03, 0.01), 1e-3, 1000);
    EXPECT_GT(drift, 1e-2);  // c/(2 sqrt(k m)) ~ 1 %: about a tenth of the energy goes in 1 s
}

// With large angle, offset mounts and the hardening spring the model stays conservative,
// because each strut's force acts along du_i with the arm rho_i = du_i/dtheta (section 3).
// A wrong arm or mount term breaks this even when the small-angle model is right.
TEST(Energy, LargeAngleAndHardeningSpringConserveEnergy) {
    VehicleParams p = test_support::undamped(paper_truck());
    p.front_mount_z_m = 0.5;
    p.rear_mount_z_m = -0.4;
    ModelFeatures f = ModelFeatures::linear();
    f.large_angle = true;
    f.spring = true;
    HalfTruckModel<double> model;
    ASSERT_TRUE(model.initialize(p, f).ok());
    const double drift = worst_relative_drift(model, p, displaced_body(p, 0.03, 0.02), 1e-3, 10000);
    std::printf("large angle + spring: worst relative energy drift: %.3g\n", drift);
    EXPECT_LT(drift, 1e-6);  // same RK4 budget as the linear case
}

}  // namespace
}  // namespace halftruck
