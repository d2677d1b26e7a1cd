// The IRI's plot: the profile above, the IRI of each segment below, a PNG or
// SVG by gnuplot. As for the map's plot, no user text reaches gnuplot's script
// but the cleaned title: gnuplot writes into a temporary directory of ours, and
// the plot is then copied to the user's path.
#pragma once

#include <string>

#include "ride/limit_segments_csv.hpp"
#include "road/iri.hpp"
#include "road/road_csv.hpp"

namespace halftruck::host {

// With `limits` (the map's segments) a third panel: the comfort limit along
// the same distance. InputError when gnuplot fails or wrote no plot.
void write_iri_plot(const RoadProfile& profile, const IriResult& iri, const std::string& road_name,
                    const std::vector<LimitSegment>& limits, const std::string& plot_path);

}  // namespace halftruck::host
