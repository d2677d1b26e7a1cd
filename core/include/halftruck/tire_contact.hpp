// The tire's vertical force (spec section 5): bilateral in the linear variant,
// unilateral when the wheel may leave the road. A tire never pulls.
#pragma once

#include "halftruck/scalar_traits.hpp"

namespace halftruck {

template <typename T>
T tire_force(T stiffness, T damping, T compression_m, T compression_rate_mps, bool liftoff) {
    const T bilateral = stiffness * compression_m + damping * compression_rate_mps;
    if (!liftoff) return bilateral;
    if (!(compression_m > lit<T>(0.0))) return lit<T>(0.0);
    return max_of(lit<T>(0.0), bilateral);
}

}  // namespace halftruck
