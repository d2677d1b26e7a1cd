// The model's state (spec section 1), measured from the static equilibrium, in
// the quantity types of the scalar family S (quantities.hpp).
#pragma once

#include "halftruck/scalar/quantities.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

template <typename S>
struct VehicleState {
    using Q = Quantities<S>;
    typename Q::length z_m = lit<typename Q::length>(0.0);      // body CG bounce
    typename Q::ratio theta_rad = lit<typename Q::ratio>(0.0);  // body pitch, nose up
    typename Q::length zf_m = lit<typename Q::length>(0.0);     // front axle
    typename Q::length zr_m = lit<typename Q::length>(0.0);     // rear axle
    typename Q::velocity vz_mps = lit<typename Q::velocity>(0.0);
    typename Q::velocity vtheta_radps = lit<typename Q::velocity>(0.0);
    typename Q::velocity vzf_mps = lit<typename Q::velocity>(0.0);
    typename Q::velocity vzr_mps = lit<typename Q::velocity>(0.0);
};

// The time derivative of a state: velocities and accelerations.
template <typename S>
struct StateRate {
    using Q = Quantities<S>;
    typename Q::velocity z, theta, zf, zr;   // velocities
    typename Q::accel vz, vtheta, vzf, vzr;  // accelerations
};

// y + h*k, the building block of every Runge-Kutta stage.
template <typename S>
VehicleState<S> advanced(const VehicleState<S>& y, const StateRate<S>& k, typename Quantities<S>::time h) {
    using Q = Quantities<S>;
    using L = typename Q::length;
    using R = typename Q::ratio;
    using V = typename Q::velocity;
    return {y.z_m + mul<L>(h, k.z),       y.theta_rad + mul<R>(h, k.theta),
            y.zf_m + mul<L>(h, k.zf),     y.zr_m + mul<L>(h, k.zr),
            y.vz_mps + mul<V>(h, k.vz),   y.vtheta_radps + mul<V>(h, k.vtheta),
            y.vzf_mps + mul<V>(h, k.vzf), y.vzr_mps + mul<V>(h, k.vzr)};
}

// The step's update from the four stage slopes (classic RK4), h6 = h/6.
template <typename S>
VehicleState<S> rk4_combined(const VehicleState<S>& y, typename Quantities<S>::time h6,
                             const StateRate<S>& k1, const StateRate<S>& k2, const StateRate<S>& k3,
                             const StateRate<S>& k4) {
    return {rk4_update(y.z_m, h6, k1.z, k2.z, k3.z, k4.z),
            rk4_update(y.theta_rad, h6, k1.theta, k2.theta, k3.theta, k4.theta),
            rk4_update(y.zf_m, h6, k1.zf, k2.zf, k3.zf, k4.zf),
            rk4_update(y.zr_m, h6, k1.zr, k2.zr, k3.zr, k4.zr),
            rk4_update(y.vz_mps, h6, k1.vz, k2.vz, k3.vz, k4.vz),
            rk4_update(y.vtheta_radps, h6, k1.vtheta, k2.vtheta, k3.vtheta, k4.vtheta),
            rk4_update(y.vzf_mps, h6, k1.vzf, k2.vzf, k3.vzf, k4.vzf),
            rk4_update(y.vzr_mps, h6, k1.vzr, k2.vzr, k3.vzr, k4.vzr)};
}

}  // namespace halftruck
