#include "road/opencrg/opencrg_options.hpp"

#include <cmath>
#include <iterator>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host::crg {
namespace {

enum class Range {
    any,     // checked as a number, ignored
    mode,    // a whole number 0..max_mode
    scale,   // within +-100 (length and width: greater than zero)
    offset,  // within +-100 km
    fraction,
    refused,  // changes the profile; not implemented
};

struct Entry {
    const char* name;
    Range range;
    int max_mode;
    double Evaluation::*value;                 // where a number goes, or null
    int Evaluation::*mode;                     // where a mode goes, or null
    std::optional<double> Evaluation::*maybe;  // where an optional number goes, or null
    const char* does;                          // for a refusal
};

// Options act per query: beyond the ends of u (border_*_u, refline_continuation:
// the profile ends there, and the road beyond is level), on the x/y -> u search
// (refline_search_*), or on messages and checks.
const Entry kOptions[] = {
    {"border_mode_u", Range::mode, 4, nullptr, nullptr, nullptr, ""},
    {"border_offset_u", Range::offset, 0, nullptr, nullptr, nullptr, ""},
    {"border_mode_v", Range::mode, 4, nullptr, &Evaluation::border_mode_v, nullptr, ""},
    {"border_offset_v", Range::offset, 0, &Evaluation::border_offset_v_m, nullptr, nullptr, ""},
    {"border_smooth_ubeg", Range::refused, 0, nullptr, nullptr, nullptr,
     "fades the elevation in from the start"},
    {"border_smooth_uend", Range::refused, 0, nullptr, nullptr, nullptr,
     "fades the elevation out towards the end"},
    {"refline_continuation", Range::mode, 1, nullptr, nullptr, nullptr, ""},
    {"refline_search_far", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"refline_search_close", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"refline_search_u", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"refline_search_ufrac", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"warn_msgs", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"warn_curv_local", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"warn_curv_global", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"log_msgs", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"log_eval", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"log_eval_freq", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"log_hist", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"log_hist_freq", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"log_stat", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"log_stat_freq", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"check_eps", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"check_inc", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"check_tol", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"check_pro", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"check_wgs", Range::any, 0, nullptr, nullptr, nullptr, ""},
};

// Modifiers rewrite the data set. Those that only move or bend the reference
// line in x/y (scale_curvature, refline_rotcenter_*, refline_offset_x/y/phi,
// refpoint_x/y/phi) leave z(u, v) alone.
const Entry kModifiers[] = {
    {"scale_z_grid", Range::scale, 0, &Evaluation::scale_z_grid, nullptr, nullptr, ""},
    {"scale_slope", Range::scale, 0, &Evaluation::scale_slope, nullptr, nullptr, ""},
    {"scale_banking", Range::scale, 0, &Evaluation::scale_banking, nullptr, nullptr, ""},
    {"scale_length", Range::scale, 0, &Evaluation::scale_length, nullptr, nullptr, ""},
    {"scale_width", Range::scale, 0, &Evaluation::scale_width, nullptr, nullptr, ""},
    {"scale_curvature", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"grid_nan_mode", Range::mode, 2, nullptr, &Evaluation::grid_nan_mode, nullptr, ""},
    {"grid_nan_offset", Range::offset, 0, &Evaluation::grid_nan_offset_m, nullptr, nullptr, ""},
    {"refline_rotcenter_x", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"refline_rotcenter_y", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"refline_offset_phi", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"refline_offset_x", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"refline_offset_y", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"refline_offset_z", Range::offset, 0, &Evaluation::refline_offset_z_m, nullptr, nullptr, ""},
    {"refpoint_u", Range::offset, 0, nullptr, nullptr, &Evaluation::refpoint_u, ""},
    {"refpoint_u_fraction", Range::fraction, 0, nullptr, nullptr, &Evaluation::refpoint_u_fraction, ""},
    {"refpoint_u_offset", Range::offset, 0, &Evaluation::refpoint_u_offset_m, nullptr, nullptr, ""},
    {"refpoint_v", Range::offset, 0, nullptr, nullptr, &Evaluation::refpoint_v, ""},
    {"refpoint_v_fraction", Range::fraction, 0, nullptr, nullptr, &Evaluation::refpoint_v_fraction, ""},
    {"refpoint_v_offset", Range::offset, 0, &Evaluation::refpoint_v_offset_m, nullptr, nullptr, ""},
    {"refpoint_x", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"refpoint_y", Range::any, 0, nullptr, nullptr, nullptr, ""},
    {"refpoint_z", Range::offset, 0, &Evaluation::refpoint_z_m, nullptr, nullptr, ""},
    {"refpoint_phi", Range::any, 0, nullptr, nullptr, nullptr, ""},
};

// A value as written, or OpenCRG's sample files' "2.000000000+e00" (the
// exponent's sign before its 'e'), which the C API reads (as atof does) and so
// must we: read as 2.000000000e+00.
const char* parse_value(std::string_view text, double& v) {
    const char* problem = text::parse_number(text, v);
    if (!problem) return nullptr;
    const std::size_t e = text.find_first_of("eE");
    if (e == std::string_view::npos || e < 2 || (text[e - 1] != '+' && text[e - 1] != '-')) return problem;
    const std::string fixed =
        std::string(text.substr(0, e - 1)) + "e" + text[e - 1] + std::string(text.substr(e + 1));
    return text::parse_number(fixed, v) ? problem : nullptr;
}

template <std::size_t N>
void apply_block(const Block& block, const Entry (&table)[N], Evaluation& out, const std::string& source) {
    std::size_t seen_line[N] = {};
    double seen_value[N] = {};
    for (const HeaderLine& line : block.lines) {
        const Assignment a = split_assignment(line, block, source);
        const std::string at = "$" + block.name + ": " + std::string(a.key);
        std::size_t k = 0;
        while (k < N && a.name != table[k].name) ++k;
        if (k == N) fail_at(source, line.number, "$" + block.name + ": unknown entry " + text::quote(a.key));
        const Entry& e = table[k];
        double v = 0.0;
        if (const char* problem = parse_value(a.value, v))
            fail_at(source, line.number, at + ": " + text::quote(a.value) + " " + problem);
        // OpenCRG's own sample files repeat LOG_EVAL with its value: harmless.
        // Another value would leave which one holds to the reader: refused.
        if (seen_line[k] && seen_value[k] != v)
            fail_at(source, line.number,
                    at + " is given twice with different values (also on line " +
                        std::to_string(seen_line[k]) + ")");
        if (seen_line[k]) continue;
        seen_line[k] = line.number;
        seen_value[k] = v;
        const auto bad = [&](const char* what) {
            fail_at(source, line.number, at + ": " + text::quote(a.value) + " " + what);
        };
        switch (e.range) {
            case Range::mode:
                if (!(v >= 0.0 && v <= e.max_mode && v == std::floor(v)))
                    bad(("is not one of 0 to " + std::to_string(e.max_mode)).c_str());
                break;
            case Range::scale:
                if (!(std::fabs(v) <= 100.0)) bad("is beyond +-100");
                // u and v scaled to nothing would merge rows or long sections.
                if ((a.name == "scale_length" || a.name == "scale_width") && !(v >= 1e-3))
                    bad("must be at least 0.001");
                break;
            case Range::offset:
                if (!(std::fabs(v) <= 1e5)) bad("is beyond +-100 km");
                break;
            case Range::fraction:
                if (!(v >= 0.0 && v <= 1.0)) bad("must be from 0 to 1");
                break;
            case Range::refused:
                if (v != 0.0)
                    fail_at(source, line.number,
                            at + " = " + text::quote(a.value) + " " + e.does +
                                ", which changes the profile; not supported (remove it, or set it to 0)");
                break;
            case Range::any:
                break;
        }
        if (e.value) out.*(e.value) = v;
        if (e.mode) out.*(e.mode) = static_cast<int>(v);
        if (e.maybe) out.*(e.maybe) = v;
        if (a.name.rfind("refpoint_", 0) == 0) {
            out.by_refpoint = true;
            if (!out.refpoint_line) {
                out.refpoint_line = line.number;
                out.refpoint_source = source;
            }
        }
        const bool changes = e.range != Range::any && e.range != Range::refused &&
                             a.name.rfind("border_", 0) != 0 && a.name != "refline_continuation";
        if (changes)
            out.applied +=
                (out.applied.empty() ? "" : ", ") + std::string(a.key) + " = " + std::string(a.value);
    }
}

}  // namespace

Evaluation parse_options(const Block* opts, const std::string& opts_source, const Block* mods,
                         const std::string& mods_source) {
    Evaluation e;
    if (opts) apply_block(*opts, kOptions, e, opts_source);
    if (mods) apply_block(*mods, kModifiers, e, mods_source);
    if ((e.border_mode_v == 3 || e.border_mode_v == 4) && e.border_offset_v_m != 0.0)
        throw InputError(opts_source +
                         ": $ROAD_CRG_OPTS: BORDER_OFFSET_V = " + text::format_number(e.border_offset_v_m) +
                         " with BORDER_MODE_V = " + std::to_string(e.border_mode_v) +
                         " (repeat or reflect) is not supported; it changes the profile beyond the border");
    if (e.refpoint_u && e.refpoint_u_fraction)
        throw InputError(mods_source + ": $ROAD_CRG_MODS: give REFPOINT_U or REFPOINT_U_FRACTION, not both");
    if (e.refpoint_v && e.refpoint_v_fraction)
        throw InputError(mods_source + ": $ROAD_CRG_MODS: give REFPOINT_V or REFPOINT_V_FRACTION, not both");
    return e;
}

}  // namespace halftruck::host::crg
