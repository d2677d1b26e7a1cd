// ASAM OpenCRG road surfaces: the ASCII formats LRFI and LDFI and the binary
// KRBI and KDBI, read into a grid of elevations over (u along the reference line,
// v across it), and the longitudinal profiles a half truck needs from it.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "road/road_csv.hpp"

namespace halftruck::host {

struct CrgSurface {
    std::string source_name;
    std::string format;      // "LRFI", "LDFI", "KRBI" or "KDBI"
    double u_start_m = 0.0;  // reference line: first and last u, increment
    double u_end_m = 0.0;
    double u_increment_m = 0.0;
    std::vector<double> v_m;          // lateral position of each long section, ascending (right to left)
    std::size_t rows = 0;             // u samples
    std::size_t cols = 0;             // long sections
    std::vector<double> elevation_m;  // rows * cols, row-major (row = u), NaN where missing
    // Heading per row when the file has a "reference line phi" channel; row i is the
    // heading from row i-1 to row i, so row 0 holds REFERENCE_LINE_START_PHI.
    std::vector<double> phi_rad;
    // Longitudinal slope (m/m) per row when it has a "reference line slope" channel;
    // per segment like phi, so row 0 is 0 (the file's first value is unused).
    std::vector<double> slope;
    std::size_t nan_count = 0;  // missing elevations in the grid
    bool curved = false;        // the reference line turns (a phi channel that changes)

    // Elevation of the reference line, added to the grid as the C API does:
    // REFERENCE_LINE_START_Z, plus the slope integrated along u when there is
    // slope (blended to REFERENCE_LINE_END_Z when that is given).
    double z_start_m = 0.0;
    bool has_z_end = false;
    double z_end_m = 0.0;
    double constant_slope = 0.0;  // REFERENCE_LINE_START_S, used when there is no slope channel
    std::vector<double> bank;     // banking (m/m) per row when it has a "reference line banking" channel
    double constant_bank = 0.0;   // REFERENCE_LINE_START_B, used when there is no banking channel
    // $ROAD_CRG_OPTS: what a track beyond the outer long sections gets (default:
    // keep last; 0 none, 1 zero, 3 repeat, 4 reflect).
    int border_mode_v = 2;
    double border_offset_v_m = 0.0;
    // $ROAD_CRG_MODS GRID_NAN_MODE: 2 keep last in the cross section (default),
    // 1 set zero, 0 keep NaN (a track through one has no elevation there); the
    // replaced values get GRID_NAN_OFFSET.
    int grid_nan_mode = 2;
    double grid_nan_offset_m = 0.0;
    std::string modifiers;  // the modifiers applied, as written ("" if none)
    // $ROAD_CRG_FILE: the files that led here, outermost first (empty when the
    // data are in source_name itself); source_name is the file with the data.
    std::vector<std::string> referenced_by;

    double u_at(std::size_t row) const { return u_start_m + static_cast<double>(row) * u_increment_m; }
    double at(std::size_t row, std::size_t col) const { return elevation_m[row * cols + col]; }
};

// Throws InputError naming the file and, where it applies, the line (ASCII and
// header) or byte offset (binary data) and the field, for every malformed file:
// truncated, wrong record lengths, wrong counts, bad numbers, missing sections,
// huge declared sizes (bounded before anything is allocated), unsupported
// formats, and $ROAD_CRG_OPTS / $ROAD_CRG_MODS entries that would change the
// longitudinal profile (refused with their name, never silently ignored).
//
// A $ROAD_CRG_FILE block names the file that holds the data instead (lines
// joined, "$NAME" at its start replaced by the environment variable, relative to
// the referencing file's folder); that file's $ROAD_CRG_OPTS / $ROAD_CRG_MODS are
// replaced by the referencing file's where it has them (even empty). A loop of
// references is an InputError naming every file in it.
CrgSurface read_crg(const std::string& path);

// Reads a referenced file: given the path as resolved, its bytes and the name
// that identifies it for loops (the canonical path on disk).
struct CrgFile {
    std::string bytes;
    std::string identity;
};
using CrgFileLoader = std::function<CrgFile(const std::string& path)>;

// From bytes in memory; references are read through `loader` (without one, a
// reference is an InputError).
CrgSurface parse_crg(const std::string& bytes, const std::string& source_name,
                     const CrgFileLoader& loader = nullptr);

// The surface's elevation at (u, v) inside its grid, interpolated bilinearly
// (with missing values replaced as the surface's GRID_NAN_MODE says), plus the
// reference line's elevation and banking x v: the value a query gets.
// InputError outside the grid or at a value GRID_NAN_MODE = 0 leaves missing.
double crg_elevation_at(const CrgSurface& surface, double u_m, double v_m);

// The longitudinal profile at lateral offset v (m) along the reference line:
// distance = u - u_start, elevation interpolated linearly between the two
// nearest long sections. Missing values are replaced by the nearest valid value
// across (OpenCRG's default "keep last" at the borders); a row with no valid
// value at all is an InputError naming u. A slope channel, where present, is
// integrated into the elevation as OpenCRG defines it.
RoadProfile crg_track(const CrgSurface& surface, double v_m);

// The mean over the band v1..v2 (m) of every long section inside it, per row.
RoadProfile crg_band_mean(const CrgSurface& surface, double v1_m, double v2_m);

}  // namespace halftruck::host
