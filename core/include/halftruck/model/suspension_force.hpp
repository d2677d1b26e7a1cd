// Force laws of the suspension strut (spec section 5). Compressive force is
// positive. The model folds the body mass into every coefficient, so each law
// gives a force per mass (an acceleration) in the scalar family S.
#pragma once

#include "halftruck/scalar/quantities.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

// S = k d, or S = k d (1 + beta max(d, 0)): hardening in compression only, so the
// law and its slope stay continuous through the free length.
template <typename S>
[[gnu::always_inline]] inline typename Quantities<S>::accel spring_force(
    typename Quantities<S>::stiffness stiffness, typename Quantities<S>::coefficient beta_per_m,
    typename Quantities<S>::length compression_m, bool nonlinear) {
    using Q = Quantities<S>;
    using G = typename Q::accel;
    using R = typename Q::ratio;
    using L = typename Q::length;
    const G linear = mul<G>(stiffness, compression_m);
    if (!nonlinear) return linear;
    const R hardening = lit<R>(1.0) + mul<R>(beta_per_m, max_of(compression_m, lit<L>(0.0)));
    return mul<G>(linear, hardening);
}

// The damper's law with its constants worked out once (no division per step).
template <typename S>
struct DamperLaw {
    using Q = Quantities<S>;
    typename Q::coefficient damping;        // c (per mass), 1/s
    typename Q::coefficient alpha_s_per_m;  // alpha; zero makes the law linear
    typename Q::velocity blowoff_rate;      // 1/(2 alpha): compression rate where the force stops rising
    typename Q::accel blowoff_force;        // c/(4 alpha): the force from there on
    bool nonlinear;

    static DamperLaw make(double damping, double alpha_s_per_m, bool nonlinear) {
        DamperLaw law{};
        law.damping = lit<typename Q::coefficient>(damping);
        law.alpha_s_per_m = lit<typename Q::coefficient>(alpha_s_per_m);
        law.nonlinear = nonlinear && alpha_s_per_m > 0.0;
        law.blowoff_rate = lit<typename Q::velocity>(law.nonlinear ? 1.0 / (2.0 * alpha_s_per_m) : 0.0);
        law.blowoff_force = lit<typename Q::accel>(law.nonlinear ? damping / (4.0 * alpha_s_per_m) : 0.0);
        return law;
    }
};

// D = c v (1 - alpha v) up to the blow-off rate, c/(4 alpha) above it; in rebound
// (v < 0) the same expression gives |D| = c |v| (1 + alpha |v|), larger than in
// compression, as the paper's eq. 21 intends.
template <typename S>
[[gnu::always_inline]] inline typename Quantities<S>::accel damper_force(
    const DamperLaw<S>& law, typename Quantities<S>::velocity rate_mps) {
    using G = typename Quantities<S>::accel;
    using R = typename Quantities<S>::ratio;
    const G linear = mul<G>(law.damping, rate_mps);
    if (!law.nonlinear) return linear;
    if (rate_mps > law.blowoff_rate) return law.blowoff_force;
    return mul<G>(linear, lit<R>(1.0) - mul<R>(law.alpha_s_per_m, rate_mps));
}

// B = k_b max(0, travel - clearance), travel = d - d0 measured from the static position.
template <typename S>
typename Quantities<S>::accel bump_stop_force(typename Quantities<S>::stiffness stiffness,
                                              typename Quantities<S>::length clearance_m,
                                              typename Quantities<S>::length travel_m) {
    using L = typename Quantities<S>::length;
    using G = typename Quantities<S>::accel;
    const L beyond = travel_m - clearance_m;
    // Off its stop nearly always: then no product (it would be exactly zero).
    if (!(beyond > lit<L>(0.0))) return lit<G>(0.0);
    return mul<G>(stiffness, beyond);
}

}  // namespace halftruck
