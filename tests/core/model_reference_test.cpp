// The model against the spec written out directly (sections 3 to 6 and 10), in
// newtons and without the core's folding of masses, for all 32 combinations of the
// five switches and states that put every force law on each of its branches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "halftruck/model/half_truck_model.hpp"

namespace halftruck {
namespace {

struct Axle {
    double spring, damper, bump, strut, tire, e, travel, rho;
};

struct Reference {
    Axle front, rear;
    double zdd, thdd, zfdd, zrdd, comfort;
};

Axle reference_axle(const VehicleParams& p, const ModelFeatures& f, bool front, const VehicleState<double>& y,
                    const RoadPoint<double>& road, double v) {
    const StaticEquilibrium eq = static_equilibrium(p, f.spring);
    const AxleEquilibrium& q = front ? eq.front : eq.rear;
    const double a = front ? p.front_axle_x_m : p.rear_axle_x_m;
    const double h = f.large_angle ? (front ? p.front_mount_z_m : p.rear_mount_z_m) : 0.0;
    const double k = front ? p.front_stiffness_npm : p.rear_stiffness_npm;
    const double c = front ? p.front_damping_nspm : p.rear_damping_nspm;
    const double kb = front ? p.front_bump_stiffness() : p.rear_bump_stiffness();
    const double g = front ? p.front_bump_clearance_m : p.rear_bump_clearance_m;
    const double kt = front ? p.front_tire_stiffness_npm : p.rear_tire_stiffness_npm;
    const double ct = front ? p.front_tire_damping_nspm : p.rear_tire_damping_nspm;
    const double zi = front ? y.zf_m : y.zr_m, vzi = front ? y.vzf_mps : y.vzr_mps;
    const double s = f.large_angle ? std::sin(y.theta_rad) : y.theta_rad;
    const double co = f.large_angle ? std::cos(y.theta_rad) : 1.0;
    const double alpha = p.damper_alpha_s_per_m;

    Axle out{};
    out.rho = a * co - h * s;
    const double u = y.z_m + a * s - h * (1.0 - co);
    const double du = y.vz_mps + out.rho * y.vtheta_radps;
    const double d = q.spring_compression_m + zi - u, dd = vzi - du;
    out.travel = d - q.spring_compression_m;
    out.spring = f.spring ? k * d * (1.0 + p.spring_beta_per_m * std::max(d, 0.0)) : k * d;
    out.damper = !f.damper                   ? c * dd
                 : dd <= 1.0 / (2.0 * alpha) ? c * dd * (1.0 - alpha * dd)
                                             : c / (4.0 * alpha);
    out.bump = f.bump_stop ? kb * std::max(0.0, d - q.spring_compression_m - g) : 0.0;
    out.strut = out.spring + out.damper + out.bump;
    out.e = q.tire_compression_m + road.elevation_m - zi;
    const double de = v * road.slope - vzi;
    out.tire = kt * out.e + ct * de;
    if (f.tire_liftoff) out.tire = out.e > 0.0 ? std::max(0.0, out.tire) : 0.0;
    return out;
}

Reference reference(const VehicleParams& p, const ModelFeatures& f, const VehicleState<double>& y,
                    const RoadPoint<double>& rf, const RoadPoint<double>& rr, double v) {
    Reference r{};
    r.front = reference_axle(p, f, true, y, rf, v);
    r.rear = reference_axle(p, f, false, y, rr, v);
    const double g = p.gravity_mps2;
    r.zdd = (r.front.strut + r.rear.strut) / p.sprung_mass_kg - g;
    r.thdd = (r.front.strut * r.front.rho + r.rear.strut * r.rear.rho) / p.pitch_inertia_kgm2;
    r.zfdd = (r.front.tire - r.front.strut) / p.front_unsprung_mass_kg - g;
    r.zrdd = (r.rear.tire - r.rear.strut) / p.rear_unsprung_mass_kg - g;
    const double ap = p.comfort_point_x_m, hp = p.comfort_point_z_m, th = y.theta_rad;
    r.comfort = f.large_angle ? r.zdd + (ap * std::cos(th) - hp * std::sin(th)) * r.thdd -
                                    (ap * std::sin(th) + hp * std::cos(th)) * y.vtheta_radps * y.vtheta_radps
                              : r.zdd + ap * r.thdd;
    return r;
}

// Rounding of sums of O(1e5 N) terms divided by masses: ~1e-12 relative of the largest
// term. 1e-9 relative (with a floor of 1 m/s^2 or 1 m) is generous; any term of the
// spec left out or misapplied is orders of magnitude larger in one of these states.
void expect_close(double model, double spec, const char* what) {
    EXPECT_NEAR(model, spec, 1e-9 * std::max(1.0, std::fabs(spec))) << what;
}

void expect_axle(const AxleForces<double>& m, const Axle& r, double body, double wheel) {
    expect_close(m.spring * body, r.spring, "spring");
    expect_close(m.damper * body, r.damper, "damper");
    expect_close(m.bump_stop * body, r.bump, "bump stop");
    expect_close(m.suspension * body, r.strut, "strut");
    expect_close(m.tire * wheel, r.tire, "tire");
    expect_close(m.tire_compression_m, r.e, "tire compression");
    expect_close(m.suspension_travel_m, r.travel, "travel");
}

VehicleState<double> state(double z, double th, double zf, double zr, double vz, double vth, double vzf,
                           double vzr) {
    return {z, th, zf, zr, vz, vth, vzf, vzr};
}

TEST(ModelReference, EveryFeatureCombinationFollowsTheSpec) {
    VehicleParams p = paper_truck();
    p.front_mount_z_m = 0.5;
    p.rear_mount_z_m = -0.3;
    p.comfort_point_x_m = -1.0;
    p.comfort_point_z_m = 0.9;
    const RoadPoint<double> rf{0.04, 0.3}, rr{-0.02, -0.15};
    const double v = 12.0;
    const VehicleState<double> states[] = {
        state(0.01, 0.03, -0.02, 0.015, 0.2, -0.1, 0.5, -0.8),  // all laws on their middle branch
        state(-0.03, 0.12, 0.08, 0.13, 0.1, 0.6, 3.0, 1.0),     // front in the air, rear on the stop
        state(0.02, -0.2, 0.012, -0.03, -0.4, 0.2, 2.0, -2.5),  // blow-off front, hard rebound rear
        state(0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 40.0, 0.0),        // e > 0 yet the tire would pull
        state(0.1, 0.05, -0.08, -0.09, 0.0, 0.0, 0.0, 0.0),     // springs past their free length
    };
    for (int mask = 0; mask < 32; ++mask) {
        ModelFeatures f{};
        for (int i = 0; i < 5; ++i) f.*(kFeatureNames[i].member) = ((mask >> i) & 1) != 0;
        HalfTruckModel<double> model;
        ASSERT_TRUE(model.initialize(p, f).ok());
        for (int s = 0; s < 5; ++s) {
            SCOPED_TRACE(testing::Message() << "features mask " << mask << ", state " << s);
            const ModelEvaluation<double> m = model.evaluate(states[s], rf, rr, v);
            const Reference r = reference(p, f, states[s], rf, rr, v);
            expect_axle(m.front, r.front, p.sprung_mass_kg, p.front_unsprung_mass_kg);
            expect_axle(m.rear, r.rear, p.sprung_mass_kg, p.rear_unsprung_mass_kg);
            expect_close(m.rate.vz, r.zdd, "z''");
            expect_close(m.rate.vtheta, r.thdd, "theta''");
            expect_close(m.rate.vzf, r.zfdd, "z_f''");
            expect_close(m.rate.vzr, r.zrdd, "z_r''");
            expect_close(m.comfort_acc_mps2, r.comfort, "comfort");
        }
    }
}

// The two named variants are the rows of the spec's section 7 table.
TEST(ModelReference, NamedVariants) {
    const ModelFeatures lin = ModelFeatures::linear(), non = ModelFeatures::nonlinear();
    EXPECT_FALSE(lin.large_angle || lin.spring || lin.damper || lin.bump_stop || lin.tire_liftoff);
    EXPECT_TRUE(non.large_angle && non.spring && non.damper && non.bump_stop && non.tire_liftoff);
}

}  // namespace
}  // namespace halftruck
