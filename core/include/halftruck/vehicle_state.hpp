// The model's state (spec section 1), measured from the static equilibrium.
#pragma once

#include "halftruck/scalar_traits.hpp"

namespace halftruck {

template <typename T>
struct VehicleState {
    T z_m = lit<T>(0.0);        // body CG bounce
    T theta_rad = lit<T>(0.0);  // body pitch, nose up
    T zf_m = lit<T>(0.0);       // front axle
    T zr_m = lit<T>(0.0);       // rear axle
    T vz_mps = lit<T>(0.0);
    T vtheta_radps = lit<T>(0.0);
    T vzf_mps = lit<T>(0.0);
    T vzr_mps = lit<T>(0.0);
};

// The time derivative of a state: velocities and accelerations.
template <typename T>
struct StateRate {
    T z, theta, zf, zr;      // velocities
    T vz, vtheta, vzf, vzr;  // accelerations
};

// y + h*k, the building block of every Runge-Kutta stage.
template <typename T>
VehicleState<T> advanced(const VehicleState<T>& y, const StateRate<T>& k, T h) {
    return {y.z_m + h * k.z,     y.theta_rad + h * k.theta,     y.zf_m + h * k.zf,     y.zr_m + h * k.zr,
            y.vz_mps + h * k.vz, y.vtheta_radps + h * k.vtheta, y.vzf_mps + h * k.vzf, y.vzr_mps + h * k.vzr};
}

}  // namespace halftruck
