// Force laws of the suspension strut (spec section 5). Compressive force is
// positive. Every law is written for a coefficient in any unit (N/m, or N/m per kg
// when the model folds a mass in), so the same code serves every scaling.
#pragma once

#include "halftruck/scalar_traits.hpp"

namespace halftruck {

// S = k d, or S = k d (1 + beta max(d, 0)): hardening in compression only, so the
// law and its slope stay continuous through the free length.
template <typename T>
T spring_force(T stiffness, T beta_per_m, T compression_m, bool nonlinear) {
    if (!nonlinear) return stiffness * compression_m;
    return stiffness * compression_m * (lit<T>(1.0) + beta_per_m * max_of(compression_m, lit<T>(0.0)));
}

// The damper's law with its constants worked out once (no division per step).
template <typename T>
struct DamperLaw {
    T damping;        // c
    T alpha_s_per_m;  // alpha; zero makes the law linear
    T blowoff_rate;   // 1/(2 alpha): compression rate where the force stops rising
    T blowoff_force;  // c/(4 alpha): the force from there on
    bool nonlinear;

    static DamperLaw make(double damping, double alpha_s_per_m, bool nonlinear) {
        DamperLaw law{};
        law.damping = lit<T>(damping);
        law.alpha_s_per_m = lit<T>(alpha_s_per_m);
        law.nonlinear = nonlinear && alpha_s_per_m > 0.0;
        law.blowoff_rate = law.nonlinear ? lit<T>(1.0 / (2.0 * alpha_s_per_m)) : lit<T>(0.0);
        law.blowoff_force = law.nonlinear ? lit<T>(damping / (4.0 * alpha_s_per_m)) : lit<T>(0.0);
        return law;
    }
};

// D = c v (1 - alpha v) up to the blow-off rate, c/(4 alpha) above it; in rebound
// (v < 0) the same expression gives |D| = c |v| (1 + alpha |v|), larger than in
// compression, as the paper's eq. 21 intends.
template <typename T>
T damper_force(const DamperLaw<T>& law, T rate_mps) {
    if (!law.nonlinear) return law.damping * rate_mps;
    if (rate_mps > law.blowoff_rate) return law.blowoff_force;
    return law.damping * rate_mps * (lit<T>(1.0) - law.alpha_s_per_m * rate_mps);
}

// B = k_b max(0, travel - clearance), travel = d - d0 measured from the static position.
template <typename T>
T bump_stop_force(T stiffness, T clearance_m, T travel_m) {
    return stiffness * max_of(lit<T>(0.0), travel_m - clearance_m);
}

}  // namespace halftruck
