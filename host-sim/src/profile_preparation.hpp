// Preparing a recorded profile before a run (both off by default, and off for
// the paper's obstacles): removing the grade, and enveloping by the tire's
// contact patch.
#pragma once

#include "road_csv.hpp"

namespace halftruck::host {

// Subtracts the least-squares straight line through the samples: the road's
// grade and offset go, its unevenness stays.
void detrend(RoadProfile& profile);

// Replaces each elevation by the mean of the piecewise-linear profile over
// [x - L/2, x + L/2] (flat beyond the ends, as the model sees it): a moving
// average over the tire's contact patch of length L, which fills short dips the
// tire bridges. Exact for any spacing (integrated, not a sample count).
// InputError for a length that is not finite and positive.
void envelope(RoadProfile& profile, double patch_length_m);

}  // namespace halftruck::host
