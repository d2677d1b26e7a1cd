// Spec section 9: RideSimulation::step is the classic 4th-order Runge-Kutta step, so
// halving the step on a smooth problem divides the error by 2^4 = 16.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "halftruck/model/ride_simulation.hpp"

namespace halftruck {
namespace {

// A long, low half-sine (1 cm over 40 m) with the truck starting on it, front axle at
// 10 m and rear at 5 m, at 10 m/s for 1 s: neither wheel reaches an end of the bump,
// so the road is smooth (C-infinity) under both wheels for the whole run. Starting on
// the bump is still a start in the flat-road equilibrium (spec section 8), so the tires
// see a sudden extra compression of a few mm and the wheels ring: a lively, but
// smooth, free-plus-forced response. The slope kinks at the ends of a half-sine would
// lower the order (see KinkInsideAStepLowersTheOrder).
constexpr double kBumpHeightM = 0.01;
constexpr double kBumpLengthM = 40.0;
constexpr double kSpeedMps = 10.0;
constexpr double kDurationS = 1.0;

struct Run {
    VehicleState<double> end;
    bool smooth = true;  // no force law reached a kink
};

Run run(const ModelFeatures& f, double h, double start_m) {
    const VehicleParams p = paper_truck();
    RideSimulation<double> sim;
    const auto road = RoadSource<double>::half_sine(kBumpHeightM, kBumpLengthM, 0.0);
    EXPECT_TRUE(sim.initialize(p, f, road, kSpeedMps, h, start_m).ok());
    const long steps = std::lround(kDurationS / h);
    const double blowoff_per_body = p.front_damping_nspm / (4.0 * p.damper_alpha_s_per_m * p.sprung_mass_kg);
    Run r;
    for (long n = 0; n < steps; ++n) {
        sim.step();
        for (const AxleForces<double>* a : {&sim.current().front, &sim.current().rear}) {
            // Tire in contact and pushing, bump stop open, damper below blow-off, spring
            // compressed: each law stays on one smooth branch.
            r.smooth = r.smooth && a->tire_compression_m > 0.0 && a->tire > 0.0 &&
                       a->suspension_travel_m < p.front_bump_clearance_m && a->spring > 0.0 &&
                       (!f.damper || a->damper < blowoff_per_body);
        }
    }
    r.end = sim.state();
    return r;
}

// Euclidean norm of the whole state difference. The velocities dominate it (they are
// the displacements times w); any fixed norm shows the same order.
double distance(const VehicleState<double>& a, const VehicleState<double>& b) {
    const double d[] = {a.z_m - b.z_m,         a.theta_rad - b.theta_rad, a.zf_m - b.zf_m,
                        a.zr_m - b.zr_m,       a.vz_mps - b.vz_mps,       a.vtheta_radps - b.vtheta_radps,
                        a.vzf_mps - b.vzf_mps, a.vzr_mps - b.vzr_mps};
    double s = 0.0;
    for (double x : d) s += x * x;
    return std::sqrt(s);
}

double error_ratio(const ModelFeatures& f, double h, double start_m, bool* smooth) {
    const Run reference = run(f, h / 16.0, start_m);
    const Run coarse = run(f, h, start_m);
    const Run fine = run(f, h / 2.0, start_m);
    *smooth = reference.smooth && coarse.smooth && fine.smooth;
    const double e_coarse = distance(coarse.end, reference.end);
    const double e_fine = distance(fine.end, reference.end);
    std::printf("h = %.4g s: e(h) = %.3e, e(h/2) = %.3e, ratio %.3f\n", h, e_coarse, e_fine,
                e_coarse / e_fine);
    // Rounding (~1e-13 after 8000 steps) must be far below the errors measured.
    EXPECT_GT(e_fine, 1e-9);
    return e_coarse / e_fine;
}

// h = 2 ms and 1 ms, reference at h/16 = 0.125 ms (whose own error, 16^-4 of e(h), shifts
// the ratio by under 0.1 %). The wheel-hop modes (w ~ 77 rad/s) have w h = 0.15: RK4's
// next error term, O((w h)^2) relative to the leading one, puts the measured ratio a few
// percent above 16 (16.7 linear, 17.0 nonlinear measured; at 4 ms / 2 ms it reaches 17.7,
// too near the bound). [14, 18] accepts 4th order and rejects 3rd (8) and 5th (32).
TEST(Rk4Order, HalvingTheStepCutsTheErrorSixteenfold) {
    for (const ModelFeatures& f : {ModelFeatures::linear(), ModelFeatures::nonlinear()}) {
        SCOPED_TRACE(f.large_angle ? "nonlinear" : "linear");
        bool smooth = false;
        const double ratio = error_ratio(f, 2e-3, 10.0, &smooth);
        EXPECT_TRUE(smooth) << "the run met a kink of a force law; the test premise fails";
        EXPECT_GE(ratio, 14.0);
        EXPECT_LE(ratio, 18.0);
    }
}

// The check can tell the orders apart: the same bump entered from the flat road with the
// entry kink inside a step (tire damping turns the slope jump into a force jump) leaves an
// error of first order in h, ratio ~2 (measured 2.05).
TEST(Rk4Order, KinkInsideAStepLowersTheOrder) {
    bool smooth = false;
    const double ratio = error_ratio(ModelFeatures::linear(), 2e-3, -0.0137, &smooth);
    EXPECT_LT(ratio, 8.0);  // below even third order
}

}  // namespace
}  // namespace halftruck
