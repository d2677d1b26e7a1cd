// The fixed-point family as the host runs it: saturating, and counting every
// saturation in a counter the host owns (the core keeps no state of its own).
#pragma once

#include <cstdint>
#include <string>

#include "halftruck/scalar/quantities.hpp"

namespace halftruck::host {

struct HostSaturations {
    static void add();
    static std::uint64_t count();
    static void reset();
};

using HostFixed = FixedScalar<CountSaturations<HostSaturations>>;

// The road heights a fixed-point run takes, relative to where the road starts:
// half the length format's range (+-8 m); the other half is headroom for the motion.
inline constexpr double kFixedPointRoadRangeM = 0.5 * Quantities<HostFixed>::length::kMax;

// InputError "<where>, beyond the fixed-point range ..." unless |height_m| fits.
void require_fixed_point_height(double height_m, const std::string& where);

// The fastest speed a fixed-point run holds (its velocity format's range), km/h.
inline constexpr double kFixedPointMaxSpeedKmh = 3.6 * Quantities<HostFixed>::velocity::kMax;

// "above the fixed-point speed range (230.4 km/h)": why a speed is refused.
std::string fixed_point_speed_range();

}  // namespace halftruck::host
