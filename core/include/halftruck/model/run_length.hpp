// How long a run lasts by default (spec section 10): until the rear axle has left
// the obstacle or passed the profile's last sample, plus 3 s.
#pragma once

#include "halftruck/road/road_source.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

inline constexpr double kRunTailS = 3.0;            // assumed in the spec
inline constexpr double kObstacleLeadM = 1.0;       // obstacle start ahead of the front axle
inline constexpr double kFlatRoadDurationS = 10.0;  // a flat road has no end: our choice

// Where the front axle starts on this road.
template <typename S>
double default_start_m(const RoadSource<S>& road) {
    return road.recorded() ? static_cast<double>(road.begin_m()) : 0.0;
}

// Seconds, or a negative value when the truck would never get there (speed 0).
template <typename S>
double default_duration_s(const RoadSource<S>& road, double wheelbase_m, double speed_mps, double start_m) {
    if (road.kind() == RoadKind::flat) return kFlatRoadDurationS;
    const double rear_clear_front_x = static_cast<double>(road.end_m()) + wheelbase_m;
    const double distance_m = rear_clear_front_x - start_m;
    if (distance_m <= 0.0) return kRunTailS;
    if (!(speed_mps > 0.0)) return -1.0;
    return distance_m / speed_mps + kRunTailS;
}

// Steps for a duration: the ceiling, robust to the rounding of duration / dt.
inline double run_steps(double duration_s, double dt_s) {
    const double steps = duration_s / dt_s;
    const double whole = static_cast<double>(static_cast<long long>(steps));
    return steps - whole > 1e-9 ? whole + 1.0 : whole;
}

}  // namespace halftruck
