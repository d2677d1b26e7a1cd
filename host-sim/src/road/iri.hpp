// The International Roughness Index of a longitudinal profile (ASTM E1926,
// after Sayers): the golden quarter car driven at 80 km/h over the profile
// smoothed by a 250 mm moving average, its accumulated suspension stroke per
// distance travelled, in m/km.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "road/road_csv.hpp"

namespace halftruck::host {

// The golden car's parameters, per unit sprung mass (ASTM E1926).
struct GoldenCar {
    static constexpr double k1 = 653.0;  // tire stiffness, 1/s^2
    static constexpr double k2 = 63.3;   // suspension stiffness, 1/s^2
    static constexpr double c = 6.0;     // suspension damping, 1/s
    static constexpr double mu = 0.15;   // unsprung / sprung mass
    static constexpr double speed_mps = 80.0 / 3.6;
    static constexpr double base_m = 0.25;        // the moving average's base
    static constexpr double lead_in_m = 11.0;     // the initial slope is taken over this
    static constexpr double max_spacing_m = 0.3;  // coarser profiles miss what the car feels
};

struct IriSegment {
    double from_m = 0.0, to_m = 0.0;  // along the profile's distance (its first sample's and on)
    double iri_m_per_km = 0.0;
};

struct IriResult {
    double iri_m_per_km = 0.0;     // over the whole profile
    double spacing_m = 0.0;        // of the (uniform, or made uniform) profile used
    bool resampled = false;        // the profile's spacing varied: interpolated linearly at its median
    std::size_t base_samples = 0;  // the moving average's length in samples
    std::vector<IriSegment> segments;
};

// InputError (naming `source`) for a profile that is shorter than its moving
// average plus one spacing, coarser than 0.3 m, or that would need more than
// 5e7 samples to be made uniform. `segment_m` > 0 also gives the IRI of each
// segment of that length from the first sample on (the last one may be shorter):
// the car runs on over the whole profile, each step counted in the segment
// where its smoothed slope lies.
IriResult road_iri(const RoadProfile& profile, const std::string& source, double segment_m = 0.0);

}  // namespace halftruck::host
