#include "road/opencrg/opencrg_road_params.hpp"

#include <cmath>
#include <iterator>
#include <string_view>

#include "io/input_text.hpp"
#include "road/road_csv.hpp"

namespace halftruck::host::crg {
namespace {

enum class Check { any, increment, lateral, unit_slope, elevation };

struct Key {
    const char* name;
    std::optional<Param> RoadParams::*member;  // null: accepted and not needed for the profile
    Check check;
};

// Bounds that keep every sum in a profile finite; no road is larger.
constexpr double kMaxLateral = 1e5;    // m
constexpr double kMaxIncrement = 1e3;  // m

// Not needed: x/y place the reference line in the plane (its heading comes
// from the phi channel), the offsets and lon/lat/alt georeference it (the C
// API applies them to global coordinates only, not to z(u, v)).
const Key kKeys[] = {
    {"reference_line_start_u", &RoadParams::u_start, Check::any},
    {"reference_line_end_u", &RoadParams::u_end, Check::any},
    {"reference_line_increment", &RoadParams::u_increment, Check::increment},
    {"long_section_v_right", &RoadParams::v_right, Check::lateral},
    {"long_section_v_left", &RoadParams::v_left, Check::lateral},
    {"long_section_v_increment", &RoadParams::v_increment, Check::increment},
    {"reference_line_start_phi", &RoadParams::phi_start, Check::any},
    {"reference_line_start_z", &RoadParams::z_start, Check::elevation},
    {"reference_line_end_z", &RoadParams::z_end, Check::elevation},
    {"reference_line_start_s", &RoadParams::slope_start, Check::unit_slope},
    {"reference_line_end_s", &RoadParams::slope_end, Check::unit_slope},
    {"reference_line_start_b", &RoadParams::bank_start, Check::unit_slope},
    {"reference_line_end_b", &RoadParams::bank_end, Check::unit_slope},
    {"reference_line_end_phi", nullptr, Check::any},
    {"reference_line_start_x", nullptr, Check::any},
    {"reference_line_start_y", nullptr, Check::any},
    {"reference_line_end_x", nullptr, Check::any},
    {"reference_line_end_y", nullptr, Check::any},
    {"reference_line_offset_x", nullptr, Check::any},
    {"reference_line_offset_y", nullptr, Check::any},
    {"reference_line_offset_z", nullptr, Check::any},
    {"reference_line_offset_phi", nullptr, Check::any},
    {"reference_line_start_lon", nullptr, Check::any},
    {"reference_line_start_lat", nullptr, Check::any},
    {"reference_line_start_alt", nullptr, Check::any},
    {"reference_line_end_lon", nullptr, Check::any},
    {"reference_line_end_lat", nullptr, Check::any},
    {"reference_line_end_alt", nullptr, Check::any},
    {"reference_line_curv_check", nullptr, Check::any},
};

const char* problem_of(Check check, double v) {
    switch (check) {
        case Check::increment:
            if (!(v > 0.0)) return "must be greater than zero";
            return v <= kMaxIncrement ? nullptr : "is more than 1000 m";
        case Check::lateral:
            return std::fabs(v) <= kMaxLateral ? nullptr : "is beyond +-100 km";
        case Check::unit_slope:
            return std::fabs(v) <= 1.0 ? nullptr : "must be within -1 to 1 m/m";
        case Check::elevation:
            return std::fabs(v) <= kMaxRoadElevationM ? nullptr : "is beyond +-100 km";
        case Check::any:
            break;
    }
    return nullptr;
}

}  // namespace

std::string where(const Param& p, const std::string& source) {
    return source + ":" + std::to_string(p.line) + ": $ROAD_CRG: " + p.key + ": " + text::quote(p.text);
}

RoadParams parse_road_params(const Block& block, const std::string& source) {
    RoadParams params;
    params.block_line = block.line;
    std::size_t seen_line[std::size(kKeys)] = {};
    for (const HeaderLine& line : block.lines) {
        const Assignment a = split_assignment(line, block, source);
        std::size_t k = 0;
        while (k < std::size(kKeys) && a.name != kKeys[k].name) ++k;
        if (k == std::size(kKeys))
            fail_at(source, line.number, "$ROAD_CRG: unknown key " + text::quote(a.key));
        if (seen_line[k])
            fail_at(source, line.number,
                    "$ROAD_CRG: " + std::string(a.key) + " is given twice (also on line " +
                        std::to_string(seen_line[k]) + ")");
        seen_line[k] = line.number;
        Param p{0.0, line.number, std::string(a.key), std::string(a.value)};
        if (const char* problem = text::parse_number(a.value, p.value))
            fail_at(source, line.number, "$ROAD_CRG: " + p.key + ": " + text::quote(a.value) + " " + problem);
        if (const char* problem = problem_of(kKeys[k].check, p.value))
            fail_at(source, line.number, "$ROAD_CRG: " + p.key + ": " + text::quote(a.value) + " " + problem);
        if (kKeys[k].member) params.*(kKeys[k].member) = p;
    }
    return params;
}

}  // namespace halftruck::host::crg
