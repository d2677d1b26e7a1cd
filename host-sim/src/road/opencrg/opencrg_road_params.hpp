// The road parameters of the $ROAD_CRG block: u range and increment of the
// reference line, lateral range of the long sections, and the reference line's
// heading, elevation, slope and banking at its start and end.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "road/opencrg/opencrg_blocks.hpp"

namespace halftruck::host::crg {

struct Param {
    double value = 0.0;
    std::size_t line = 0;
    std::string key;   // as written
    std::string text;  // the value as written
};

struct RoadParams {
    std::size_t block_line = 0;  // of "$ROAD_CRG"
    std::optional<Param> u_start, u_end, u_increment;
    std::optional<Param> v_right, v_left, v_increment;
    std::optional<Param> phi_start, z_start, z_end;
    std::optional<Param> slope_start, slope_end, bank_start, bank_end;
};

// Keys are case-insensitive. InputError naming the line for an unknown or
// repeated key, a value that is not a finite number, an increment that is not
// greater than zero (or over 1000 m), a slope or banking beyond +-1 m/m, and an
// elevation or lateral position beyond +-100 km (so every profile stays finite).
RoadParams parse_road_params(const Block& block, const std::string& source);

// "source:line: $ROAD_CRG: key: 'text'", the start of a message about `p`.
std::string where(const Param& p, const std::string& source);

}  // namespace halftruck::host::crg
