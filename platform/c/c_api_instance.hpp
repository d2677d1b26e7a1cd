// What a halftruck_monitor's storage holds: the core's monitor and the
// calibration and route it refers to (it keeps references: they live beside it).
// Its size is measured at configure time for halftruck_config.h.
#pragma once

#include "halftruck/monitor/comfort_monitor.hpp"
#include "halftruck/monitor/monitor_calibration.hpp"
#include "halftruck/road/compact_route.hpp"

namespace halftruck::c_api {

#if defined(HALFTRUCK_C_SCALAR_FLOAT)
using Scalar = float;
inline constexpr const char* kScalarName = "float";
#elif defined(HALFTRUCK_C_SCALAR_FIXED)
using Scalar = FixedScalar<SaturateOnOverflow>;
inline constexpr const char* kScalarName = "fixed";
#elif defined(HALFTRUCK_C_SCALAR_DOUBLE)
using Scalar = double;
inline constexpr const char* kScalarName = "double";
#else
#error "no scalar for the C interface: build through CMake (HALFTRUCK_C_SCALAR)"
#endif

struct Instance {
    ComfortMonitor<Scalar> monitor;
    MonitorCalibration calibration;
    CompactRoute route;
};

}  // namespace halftruck::c_api
