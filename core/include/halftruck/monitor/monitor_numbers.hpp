// The numbers of the monitor's own bookkeeping (the clock, the inputs' checks,
// the position along the route, the twin's speed control, the warning's
// timers), apart from the model's arithmetic:
//  * time in whole microseconds (std::uint64_t): exact, a tick's sums are
//    integer adds, and it cannot drift or wrap in a truck's life (584 000
//    years);
//  * speeds and short spans in Real: double in the double build (the host's
//    reference, unchanged), float in the float and fixed-point builds, because
//    neither ECU has double-precision hardware (one soft-float double multiply
//    is about 150 instructions on a Cortex-M; a float one is one on the M4F's
//    FPU, about 60 on the M3);
//  * positions along the route in Pos: double in the double build, else the
//    model's RoadPosition (2^-32 m in 64 bits), since a float's 24 bits are
//    0.25 mm at 2.6 km and a position integrated tick by tick in float would
//    drift by metres a kilometre.
#pragma once

#include <cstdint>

#include "halftruck/scalar/road_position.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

template <typename T>
struct MonitorNumbers {
    using Real = float;
    using Pos = RoadPosition;
};
template <>
struct MonitorNumbers<double> {
    using Real = double;
    using Pos = double;
};

// A calibration's duration in whole microseconds, rounded; saturating (and
// NaN to the largest), so a very long hold is "never" rather than a wrap.
constexpr std::uint64_t us_of(double s) {
    if (!(s > 0.0)) return s == 0.0 ? 0 : (s < 0.0 ? 0 : UINT64_MAX / 2);
    const double us = s * 1e6 + 0.5;
    return us < 9.2e18 ? static_cast<std::uint64_t>(us) : UINT64_MAX / 2;
}

// Positions: from and to double (set-up, reports), a span added, the span
// between two.
inline double pos_metres(double x) {
    return x;
}
inline double pos_metres(RoadPosition x) {
    return static_cast<double>(x);
}

template <typename Pos>
Pos pos_of(double m) {
    return Pos(m);
}

inline double pos_plus(double x, double span_m) {
    return x + span_m;
}
// A float span in 2^-32 m: below half a metre (a tick's travel up to 1 800
// km/h) one 32-bit conversion, the FPU's own; beyond it the 64-bit one,
// clamped to +-2^30 km (the clock jumping by days); NaN adds nothing.
inline RoadPosition pos_plus(RoadPosition x, float span_m) {
    const float units = span_m * 4294967296.0f;
    if (units > -2.0e9f && units < 2.0e9f)
        return x + RoadPosition::from_units(static_cast<std::int32_t>(units));
    if (!(units == units)) return x;
    constexpr float kMost = 4.0e18f;
    const float clamped = units > kMost ? kMost : (units < -kMost ? -kMost : units);
    return x + RoadPosition::from_units(static_cast<std::int64_t>(clamped));
}

inline double pos_minus(double a, double b) {
    return a - b;
}
inline float pos_minus(RoadPosition a, RoadPosition b) {
    return position_to_float(a - b);
}

}  // namespace halftruck
