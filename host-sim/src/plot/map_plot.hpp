// The map's plot: the route's profile above, the limit along it below (one
// line per payload), a PNG by gnuplot. No user text reaches gnuplot's script:
// gnuplot writes into a temporary directory of ours, the PNG is then copied
// to the user's path, so a file name with a quote or a newline is only a name.
#pragma once

#include <string>

#include "map/map_builder.hpp"

namespace halftruck::host {

// InputError when gnuplot fails or wrote no PNG.
void write_map_plot(const RouteMap& map, const CompactRoute& route, const std::string& route_name,
                    const std::string& png_path);

}  // namespace halftruck::host
