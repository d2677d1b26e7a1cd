// What this image was built for, from tests/target/CMakeLists.txt: the core's
// scalar (HALFTRUCK_TARGET_SCALAR) and the CPU's name.
#pragma once

namespace halftruck::selftest {

#if defined(HALFTRUCK_TARGET_SCALAR_FLOAT)
using TargetScalar = float;
inline constexpr const char* kTargetScalarName = "float";
#else
#error "no target scalar: build through tests/target/CMakeLists.txt (HALFTRUCK_TARGET_SCALAR)"
#endif

#if defined(HALFTRUCK_TARGET_CPU_NAME)
inline constexpr const char* kTargetCpuName = HALFTRUCK_TARGET_CPU_NAME;
#else
#error "no target CPU name: build through tests/target/CMakeLists.txt"
#endif

}  // namespace halftruck::selftest
