// The tire's vertical force per unsprung mass (spec section 5): bilateral in the
// linear variant, unilateral when the wheel may leave the road. A tire never pulls.
#pragma once

#include "halftruck/scalar/quantities.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

template <typename S>
typename Quantities<S>::accel tire_force(typename Quantities<S>::stiffness stiffness,
                                         typename Quantities<S>::coefficient damping,
                                         typename Quantities<S>::length compression_m,
                                         typename Quantities<S>::velocity compression_rate_mps,
                                         bool liftoff) {
    using G = typename Quantities<S>::accel;
    using L = typename Quantities<S>::length;
    const G bilateral = mul<G>(stiffness, compression_m) + mul<G>(damping, compression_rate_mps);
    if (!liftoff) return bilateral;
    if (!(compression_m > lit<L>(0.0))) return lit<G>(0.0);
    return max_of(lit<G>(0.0), bilateral);
}

}  // namespace halftruck
