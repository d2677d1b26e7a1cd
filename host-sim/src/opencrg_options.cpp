#include "opencrg_options.hpp"

#include <cmath>
#include <iterator>

#include "input_text.hpp"

namespace halftruck::host::crg {
namespace {

enum class Effect {
    none,          // does not touch the profile along the reference line: checked, ignored
    mode_v,        // BORDER_MODE_V, kept for tracks beyond the outer long sections
    offset_v,      // BORDER_OFFSET_V, likewise
    neutral_only,  // changes the profile unless it has its neutral value
    refused,       // changes the profile whatever its value
};

struct Entry {
    const char* name;
    Effect effect;
    int max_mode;  // > 0: a whole number 0..max_mode
    double neutral;
    const char* does;  // what it would do to the profile
};

// Options act per query: beyond the ends of u (border_*_u, refline_continuation),
// on the x/y -> u search (refline_search_*), or on messages and checks.
const Entry kOptions[] = {
    {"border_mode_u", Effect::none, 4, 0, ""},
    {"border_offset_u", Effect::none, 0, 0, ""},
    {"border_mode_v", Effect::mode_v, 4, 0, ""},
    {"border_offset_v", Effect::offset_v, 0, 0, ""},
    {"border_smooth_ubeg", Effect::neutral_only, 0, 0.0, "fades the elevation in from the start"},
    {"border_smooth_uend", Effect::neutral_only, 0, 0.0, "fades the elevation out towards the end"},
    {"refline_continuation", Effect::none, 1, 0, ""},
    {"refline_search_far", Effect::none, 0, 0, ""},
    {"refline_search_close", Effect::none, 0, 0, ""},
    {"refline_search_u", Effect::none, 0, 0, ""},
    {"refline_search_ufrac", Effect::none, 0, 0, ""},
    {"warn_msgs", Effect::none, 0, 0, ""},
    {"warn_curv_local", Effect::none, 0, 0, ""},
    {"warn_curv_global", Effect::none, 0, 0, ""},
    {"log_msgs", Effect::none, 0, 0, ""},
    {"log_eval", Effect::none, 0, 0, ""},
    {"log_eval_freq", Effect::none, 0, 0, ""},
    {"log_hist", Effect::none, 0, 0, ""},
    {"log_hist_freq", Effect::none, 0, 0, ""},
    {"log_stat", Effect::none, 0, 0, ""},
    {"log_stat_freq", Effect::none, 0, 0, ""},
    {"check_eps", Effect::none, 0, 0, ""},
    {"check_inc", Effect::none, 0, 0, ""},
    {"check_tol", Effect::none, 0, 0, ""},
    {"check_pro", Effect::none, 0, 0, ""},
    {"check_wgs", Effect::none, 0, 0, ""},
};

// Modifiers rewrite the data set. Those that only move or bend the reference
// line in x/y (scale_curvature, refline_rotcenter_*, refline_offset_x/y/phi)
// leave z(u, v) alone. A reference point (refpoint_*) re-places the whole
// surface so that z there becomes REFPOINT_Z (default 0): a vertical shift.
const Entry kModifiers[] = {
    {"scale_z_grid", Effect::neutral_only, 0, 1.0, "scales the elevation grid"},
    {"scale_slope", Effect::neutral_only, 0, 1.0, "scales the slope"},
    {"scale_banking", Effect::neutral_only, 0, 1.0, "scales the banking"},
    {"scale_length", Effect::neutral_only, 0, 1.0, "scales u, the distance along the road"},
    {"scale_width", Effect::neutral_only, 0, 1.0, "scales v, moving the long sections"},
    {"scale_curvature", Effect::none, 0, 0, ""},
    {"grid_nan_mode", Effect::neutral_only, 2, 2.0,
     "replaces missing values otherwise than by the nearest valid one (0 keeps NaN, 1 sets zero)"},
    {"grid_nan_offset", Effect::neutral_only, 0, 0.0, "shifts the values that replace missing ones"},
    {"refline_rotcenter_x", Effect::none, 0, 0, ""},
    {"refline_rotcenter_y", Effect::none, 0, 0, ""},
    {"refline_offset_phi", Effect::none, 0, 0, ""},
    {"refline_offset_x", Effect::none, 0, 0, ""},
    {"refline_offset_y", Effect::none, 0, 0, ""},
    {"refline_offset_z", Effect::neutral_only, 0, 0.0, "shifts every elevation"},
    {"refpoint_u", Effect::refused, 0, 0, "shifts every elevation to put the reference point at REFPOINT_Z"},
    {"refpoint_u_fraction", Effect::refused, 0, 0,
     "shifts every elevation to put the reference point at REFPOINT_Z"},
    {"refpoint_u_offset", Effect::refused, 0, 0,
     "shifts every elevation to put the reference point at REFPOINT_Z"},
    {"refpoint_v", Effect::refused, 0, 0, "shifts every elevation to put the reference point at REFPOINT_Z"},
    {"refpoint_v_fraction", Effect::refused, 0, 0,
     "shifts every elevation to put the reference point at REFPOINT_Z"},
    {"refpoint_v_offset", Effect::refused, 0, 0,
     "shifts every elevation to put the reference point at REFPOINT_Z"},
    {"refpoint_x", Effect::refused, 0, 0, "shifts every elevation to put the reference point at REFPOINT_Z"},
    {"refpoint_y", Effect::refused, 0, 0, "shifts every elevation to put the reference point at REFPOINT_Z"},
    {"refpoint_z", Effect::refused, 0, 0, "shifts every elevation to put the reference point at REFPOINT_Z"},
    {"refpoint_phi", Effect::refused, 0, 0,
     "shifts every elevation to put the reference point at REFPOINT_Z"},
};

template <std::size_t N>
void apply_block(const Block& block, const Entry (&table)[N], BorderV& border, const std::string& source) {
    std::size_t seen_line[N] = {};
    for (const HeaderLine& line : block.lines) {
        const Assignment a = split_assignment(line, block, source);
        const std::string at = "$" + block.name + ": " + std::string(a.key);
        std::size_t k = 0;
        while (k < N && a.name != table[k].name) ++k;
        if (k == N) fail_at(source, line.number, "$" + block.name + ": unknown entry " + text::quote(a.key));
        if (seen_line[k])
            fail_at(source, line.number,
                    at + " is given twice (also on line " + std::to_string(seen_line[k]) + ")");
        seen_line[k] = line.number;
        const Entry& e = table[k];
        double v = 0.0;
        if (const char* problem = text::parse_number(a.value, v))
            fail_at(source, line.number, at + ": " + text::quote(a.value) + " " + problem);
        if (e.max_mode > 0 && !(v >= 0.0 && v <= e.max_mode && v == std::floor(v)))
            fail_at(source, line.number,
                    at + ": " + text::quote(a.value) + " is not one of 0 to " + std::to_string(e.max_mode));
        const bool changes =
            e.effect == Effect::refused || (e.effect == Effect::neutral_only && v != e.neutral);
        if (changes)
            fail_at(source, line.number,
                    at + " = " + text::quote(a.value) + " " + e.does +
                        ", which changes the profile; not supported (remove it" +
                        (e.effect == Effect::neutral_only ? ", or set it to " + text::format_number(e.neutral)
                                                          : "") +
                        ")");
        if (e.effect == Effect::offset_v && !(std::fabs(v) <= 1e5))
            fail_at(source, line.number, at + ": " + text::quote(a.value) + " is beyond +-100 km");
        if (e.effect == Effect::mode_v) border.mode = static_cast<int>(v);
        if (e.effect == Effect::offset_v) border.offset_m = v;
    }
}

}  // namespace

BorderV parse_options(const Block* opts, const Block* mods, const std::string& source) {
    BorderV border;
    if (opts) apply_block(*opts, kOptions, border, source);
    if (mods) apply_block(*mods, kModifiers, border, source);
    return border;
}

}  // namespace halftruck::host::crg
