// $ROAD_CRG_OPTS (evaluation options) and $ROAD_CRG_MODS (data set modifiers):
// what each entry does to a longitudinal profile taken along the reference line,
// and so whether this reader applies it, ignores it, or refuses it.
#pragma once

#include <optional>
#include <string>

#include "road/opencrg/opencrg_blocks.hpp"

namespace halftruck::host::crg {

struct Evaluation {
    // Options: beyond the outer long sections.
    int border_mode_v = 2;  // 0 none, 1 zero, 2 keep last (default), 3 repeat, 4 reflect
    double border_offset_v_m = 0.0;
    // Modifiers, applied to the data set as OpenCRG's APIs apply them on loading.
    double scale_z_grid = 1.0, scale_slope = 1.0, scale_banking = 1.0;
    double scale_length = 1.0, scale_width = 1.0;
    int grid_nan_mode = 2;  // 0 keep NaN, 1 set zero, 2 keep last in the cross section (default)
    double grid_nan_offset_m = 0.0;
    double refline_offset_z_m = 0.0;
    // By reference point (when any REFPOINT_* is given; REFLINE_OFFSET_* then do not apply):
    // the surface is shifted so that its elevation at (u, v) becomes refpoint_z.
    bool by_refpoint = false;
    std::optional<double> refpoint_u, refpoint_u_fraction, refpoint_v, refpoint_v_fraction;
    double refpoint_u_offset_m = 0.0, refpoint_v_offset_m = 0.0, refpoint_z_m = 0.0;
    std::string applied;  // "SCALE_Z_GRID = 2, ...": what changes the profile, for reports
    std::size_t refpoint_line = 0;
    std::string refpoint_source;
};

// Entries that do not change the profile (messages, checks, the x/y placing
// of the reference line, beyond the ends of u) are checked and ignored; the
// others are returned. InputError naming the file and line for unknown or
// repeated entries, bad values, and combinations this reader does not
// implement (BORDER_OFFSET_V with repeat or reflect, smoothing at the ends).
// Either block may be null; each names its own file (a file reference's
// blocks replace those of the file it references).
Evaluation parse_options(const Block* opts, const std::string& opts_source, const Block* mods,
                         const std::string& mods_source);

}  // namespace halftruck::host::crg
