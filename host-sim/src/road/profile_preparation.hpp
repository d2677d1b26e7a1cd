// Preparing a recorded profile before a run (both off by default, and off for
// the paper's obstacles): removing the grade, and enveloping by the tire's
// contact patch.
#pragma once

#include "road/road_csv.hpp"

namespace halftruck::host {

// Subtracts the least-squares straight line through the samples: the road's
// grade and offset go, its unevenness stays.
void detrend(RoadProfile& profile);

// The profile as the monitor sees a window cut from a route (RoadSource::route,
// route_grade.hpp): the grade of the chord of its first 8 m (its run-up) is
// taken out, so the road before it continues level where the truck starts at
// rest. Returns the grade of its last 8 m less the run-up's: the run-out that
// RoadSource::with_run_out_grade() continues beyond its last sample for
// kRunOutM. So a graded stretch cut to a file gives the limit the monitor gives
// its window, and no cut makes a kink.
double follow_grade(RoadProfile& profile);

// Replaces each elevation by the mean of the piecewise-linear profile over
// [x - L/2, x + L/2] (flat beyond the ends, as the model sees it): a moving
// average over the tire's contact patch of length L, which fills short dips the
// tire bridges. Exact for any spacing (integrated, not a sample count).
// InputError for a length that is not finite and positive.
void envelope(RoadProfile& profile, double patch_length_m);

}  // namespace halftruck::host
