// The grid the header declares: the u samples of the reference line and the
// lateral position of each long section, from $ROAD_CRG and $KD_DEFINITION.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "road/opencrg/opencrg_channels.hpp"
#include "road/opencrg/opencrg_road_params.hpp"

namespace halftruck::host::crg {

// Rows x channels of the payload: bounded before anything is allocated.
constexpr std::size_t kMaxValues = 50'000'000;

struct GridLayout {
    double u_start = 0.0;
    double u_increment = 0.0;
    std::optional<double> u_end;               // REFERENCE_LINE_END_U, when given
    std::optional<std::size_t> rows;           // the rows it declares
    std::string rows_text;                     // "1001 rows (u 730 to 740 by 0.01)", for messages
    std::vector<double> v_m;                   // ascending (right to left)
    std::vector<std::size_t> section_channel;  // the channel of each long section
};

// InputError naming the line for a missing increment, a U: channel that
// disagrees with $ROAD_CRG, an end before the start, a length that is not a whole
// number of increments or makes more than kMaxValues values, and long-section
// positions that coincide or disagree with LONG_SECTION_V_RIGHT/_LEFT.
GridLayout grid_layout(const RoadParams& params, const ChannelDefs& defs, const std::string& source);

}  // namespace halftruck::host::crg
