// The static equilibrium on a level road (spec section 4): body level, weight
// split by the lever rule, springs and tires compressed so every acceleration is
// zero. Worked out once, in double, from the calibration data.
#pragma once

#include "halftruck/model/vehicle_params.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

struct AxleEquilibrium {
    double load_n;                // W_i, the body weight on this axle
    double spring_compression_m;  // d_i0
    double tire_compression_m;    // e_i0
};

struct StaticEquilibrium {
    AxleEquilibrium front;
    AxleEquilibrium rear;
};

// Positive root of k d (1 + beta d) = W, in the form that does not cancel, then
// polished by Newton steps so S(d0) = W to the last bits.
inline double static_spring_compression(double stiffness, double beta, double load, bool nonlinear) {
    const double linear = load / stiffness;
    if (!nonlinear || beta == 0.0 || load <= 0.0) return linear;
    double d = 2.0 * linear / (1.0 + __builtin_sqrt(1.0 + 4.0 * beta * linear));
    for (int i = 0; i < 3; ++i) {
        const double residual = stiffness * d * (1.0 + beta * d) - load;
        const double slope = stiffness * (1.0 + 2.0 * beta * d);
        d -= residual / slope;
    }
    return d;
}

[[gnu::cold]] inline StaticEquilibrium static_equilibrium(const VehicleParams& p, bool nonlinear_spring) {
    const double b = p.wheelbase_m();
    const double body_weight = p.sprung_mass_kg * p.gravity_mps2;
    StaticEquilibrium eq{};
    eq.front.load_n = body_weight * (-p.rear_axle_x_m) / b;
    eq.rear.load_n = body_weight * p.front_axle_x_m / b;
    eq.front.spring_compression_m = static_spring_compression(p.front_stiffness_npm, p.spring_beta_per_m,
                                                              eq.front.load_n, nonlinear_spring);
    eq.rear.spring_compression_m = static_spring_compression(p.rear_stiffness_npm, p.spring_beta_per_m,
                                                             eq.rear.load_n, nonlinear_spring);
    eq.front.tire_compression_m =
        (eq.front.load_n + p.front_unsprung_mass_kg * p.gravity_mps2) / p.front_tire_stiffness_npm;
    eq.rear.tire_compression_m =
        (eq.rear.load_n + p.rear_unsprung_mass_kg * p.gravity_mps2) / p.rear_tire_stiffness_npm;
    return eq;
}

}  // namespace halftruck
