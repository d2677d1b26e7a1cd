// Plain text exports of profilers (`.txt`): a header naming the columns with
// their units, then rows of numbers; the first column the distance, each other
// a profile channel (left, right, ...), picked by name or number.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "road/road_csv.hpp"

namespace halftruck::host {

struct ProfileText {
    std::string source_name;
    std::string distance_unit;
    std::vector<std::string> names;  // per channel, without the unit
    std::vector<std::string> units;  // per channel, as written
    std::vector<double> distance_m;
    std::vector<std::vector<double>> elevation_m;  // per channel, in metres
};

// `#` lines are comments anywhere. The first other line is the header: column
// names separated by commas (or tabs, or else blanks), each with its unit as
// "Name (unit)", "Name [unit]" or "name_unit": "Distance (ft),Left (in),Right
// (in)" or "distance_m left_mm right_mm". Rows hold one number per column,
// separated alike; distances strictly increase, at least two rows. InputError
// naming the file, the line, the column and the value otherwise.
ProfileText parse_profile_text(const std::string& text, const std::string& source_name);
ProfileText read_profile_text(const std::string& path);

// One channel by name (any letter case) or number 1..N; none given is the
// only channel, or an InputError listing them.
RoadProfile profile_text_channel(const ProfileText& file, const std::optional<std::string>& channel,
                                 std::size_t* index = nullptr);

}  // namespace halftruck::host
