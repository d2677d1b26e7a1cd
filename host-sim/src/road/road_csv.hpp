// Recorded road profiles in CSV (spec section 8): header `distance_m,elevation_m`.
#pragma once

#include <string>
#include <vector>

namespace halftruck::host {

struct RoadProfile {
    std::vector<double> distance_m;
    std::vector<double> elevation_m;
};

// Beyond this a value is not a road's elevation (the readers of road files refuse it).
inline constexpr double kMaxRoadElevationM = 1e5;

// Throws InputError naming the file, the line and the column for: a file that
// cannot be read, an empty file, a missing or wrong header, a row without two
// fields, a value that is not a finite number, distances that do not strictly
// increase, fewer than two samples. Lines starting with `#` are comments; blank
// lines are skipped; a trailing '\r' (CRLF files) is accepted.
RoadProfile read_road_csv(const std::string& path);
RoadProfile parse_road_csv(const std::string& text, const std::string& source_name);

// Writes a profile in the same format, `comment` lines first (each prefixed "# ").
// InputError when the file cannot be written.
void write_road_csv(const std::string& path, const RoadProfile& profile, const std::string& comment);

}  // namespace halftruck::host
