// What this image was built for, from tests/target/CMakeLists.txt: the core's
// scalar (HALFTRUCK_TARGET_SCALAR) and the CPU's name.
#pragma once

#include "halftruck/scalar/quantities.hpp"

namespace halftruck::selftest {

#if defined(HALFTRUCK_TARGET_SCALAR_FLOAT)
using TargetScalar = float;
inline constexpr const char* kTargetScalarName = "float";
#elif defined(HALFTRUCK_TARGET_SCALAR_FIXED)
using TargetScalar = FixedScalar<SaturateOnOverflow>;  // the same family as selftest::TargetFixed
inline constexpr const char* kTargetScalarName = "fixed";
#else
#error "no target scalar: build through tests/target/CMakeLists.txt (HALFTRUCK_TARGET_SCALAR)"
#endif

#if defined(HALFTRUCK_TARGET_CPU_NAME)
inline constexpr const char* kTargetCpuName = HALFTRUCK_TARGET_CPU_NAME;
#else
#error "no target CPU name: build through tests/target/CMakeLists.txt"
#endif

// A road height in the target's length type.
inline Quantities<TargetScalar>::length target_length(double metres) {
    return lit<Quantities<TargetScalar>::length>(metres);
}

}  // namespace halftruck::selftest
