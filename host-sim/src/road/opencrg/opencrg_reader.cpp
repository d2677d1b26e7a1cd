// Reading an OpenCRG file: the header's blocks, road parameters, channels and
// options; the payload they describe; and from both the surface.
#include "road/opencrg/opencrg_reader.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "io/utf8_text.hpp"
#include "road/opencrg/opencrg_blocks.hpp"
#include "road/opencrg/opencrg_channels.hpp"
#include "road/opencrg/opencrg_layout.hpp"
#include "road/opencrg/opencrg_options.hpp"
#include "road/opencrg/opencrg_payload.hpp"
#include "road/opencrg/opencrg_road_params.hpp"

namespace halftruck::host {
namespace {

using crg::Payload;

constexpr double kStraightPhi = 1e-5;  // rad; float32 headings of a straight line vary less
constexpr double kTwoPi = 6.283185307179586;

// A "reference line" channel: per segment (slope, phi: row 0 unused) or per row.
std::vector<double> reference_channel(const Payload& data, std::size_t channel, bool per_segment,
                                      double limit, const char* name) {
    std::vector<double> out(data.rows, 0.0);
    for (std::size_t r = per_segment ? 1 : 0; r < data.rows; ++r) {
        const double v = data.values[r * data.channels + channel];
        if (std::isnan(v) || std::fabs(v) > limit)
            throw InputError(data.location(r, channel) + ": data row " + std::to_string(r + 1) +
                             ": reference line " + name + " " +
                             (std::isnan(v)
                                  ? "is missing (NaN)"
                                  : text::format_number(v) + " is beyond +-" + text::format_number(limit)));
        out[r] = v;
    }
    return out;
}

// A constant REFERENCE_LINE_START_S/_B is used when there is no channel; an end
// value that differs would need one.
double constant_of(const std::optional<crg::Param>& start, const std::optional<crg::Param>& end,
                   bool has_channel, const char* channel, const std::string& source) {
    if (has_channel) return 0.0;
    const double s = start ? start->value : 0.0;
    if (end && end->value != s)
        throw InputError(crg::where(*end, source) + " differs from the start value " +
                         text::format_number(s) +
                         "; a value that changes along u needs a 'D:reference line " + channel + "' channel");
    return s;
}

void fill_grid(CrgSurface& s, const Payload& data, const crg::GridLayout& layout) {
    s.elevation_m.resize(s.rows * s.cols);
    for (std::size_t r = 0; r < s.rows; ++r) {
        std::size_t valid = 0;
        for (std::size_t c = 0; c < s.cols; ++c) {
            const std::size_t channel = layout.section_channel[c];
            const double z = data.values[r * data.channels + channel];
            if (std::fabs(z) > kMaxRoadElevationM)
                throw InputError(data.location(r, channel) + ": data row " + std::to_string(r + 1) +
                                 ", long section at v = " + text::format_number(s.v_m[c]) + ": elevation " +
                                 text::format_number(z) + " m is beyond +-100 km");
            s.nan_count += std::isnan(z) ? 1 : 0;
            valid += std::isnan(z) ? 0 : 1;
            s.elevation_m[r * s.cols + c] = z;
        }
        if (!valid)  // OpenCRG needs one valid value per cross section
            throw InputError(data.location(r, layout.section_channel[0]) + ": data row " +
                             std::to_string(r + 1) + " (u = " + text::format_number(s.u_at(r)) +
                             " m) has no valid elevation: every long section is NaN");
    }
}

bool turns(const std::vector<double>& phi) {
    for (std::size_t r = 2; r < phi.size(); ++r)
        if (std::fabs(std::remainder(phi[r] - phi[1], kTwoPi)) > kStraightPhi) return true;
    return false;
}

// Heading per segment from reference line points (x, y per row): the segment
// lengths must be the u increment, or u would not be the distance along the line.
std::vector<double> heading_from_points(const Payload& data, std::size_t xc, std::size_t yc,
                                        double increment) {
    const std::vector<double> x = reference_channel(data, xc, false, 1e7, "x");
    const std::vector<double> y = reference_channel(data, yc, false, 1e7, "y");
    std::vector<double> phi(data.rows, 0.0);
    double extent = 0.0;
    for (std::size_t r = 0; r < data.rows; ++r) extent = std::max({extent, std::fabs(x[r]), std::fabs(y[r])});
    const double tolerance = 0.01 * increment + 1e-6 * extent;  // float32 points far from the origin
    for (std::size_t r = 1; r < data.rows; ++r) {
        const double dx = x[r] - x[r - 1], dy = y[r] - y[r - 1];
        const double length = std::hypot(dx, dy);
        if (!(std::fabs(length - increment) <= tolerance))
            throw InputError(data.location(r, xc) + ": data row " + std::to_string(r + 1) +
                             ": the reference line points (" + text::format_number(x[r - 1]) + ", " +
                             text::format_number(y[r - 1]) + ") and (" + text::format_number(x[r]) + ", " +
                             text::format_number(y[r]) + ") are " + text::format_number(length) +
                             " m apart, but REFERENCE_LINE_INCREMENT is " + text::format_number(increment) +
                             " m");
        phi[r] = std::atan2(dy, dx);
    }
    phi[0] = phi[1];
    return phi;
}

// The modifiers of $ROAD_CRG_MODS, applied as the OpenCRG APIs apply them on
// loading: scaling, then the vertical placing (by reference point, or by offset).
void apply_modifiers(CrgSurface& s, const crg::Evaluation& e, const std::string& source) {
    s.modifiers = e.applied;
    for (double& z : s.elevation_m) z *= e.scale_z_grid;
    const auto scaled = [&](std::vector<double>& channel, double& constant, double scale, const char* what) {
        constant *= scale;
        for (double& v : channel) v *= scale;
        for (std::size_t r = 0; r < channel.size(); ++r)
            if (!(std::fabs(channel[r]) <= 1.0))
                throw InputError(source + ": $ROAD_CRG_MODS: SCALE_" + what + " makes the " + what +
                                 " of data row " + std::to_string(r + 1) + " " +
                                 text::format_number(channel[r]) + ", beyond +-1 m/m");
        if (!(std::fabs(constant) <= 1.0))
            throw InputError(source + ": $ROAD_CRG_MODS: SCALE_" + what + " makes the constant " + what +
                             " " + text::format_number(constant) + ", beyond +-1 m/m");
    };
    scaled(s.slope, s.constant_slope, e.scale_slope, "SLOPE");
    scaled(s.bank, s.constant_bank, e.scale_banking, "BANKING");
    s.u_start_m *= e.scale_length;
    s.u_end_m *= e.scale_length;
    s.u_increment_m *= e.scale_length;
    for (double& v : s.v_m) v *= e.scale_width;
    s.grid_nan_mode = e.grid_nan_mode;
    s.grid_nan_offset_m = e.grid_nan_offset_m;
    double shift = e.refline_offset_z_m;
    if (e.by_refpoint) {
        const double u = e.refpoint_u.value_or(s.u_start_m + e.refpoint_u_fraction.value_or(0.0) *
                                                                 (s.u_end_m - s.u_start_m)) +
                         e.refpoint_u_offset_m;
        const double v =
            (e.refpoint_v_fraction ? s.v_m.front() + *e.refpoint_v_fraction * (s.v_m.back() - s.v_m.front())
                                   : e.refpoint_v.value_or(0.0)) +
            e.refpoint_v_offset_m;
        const std::string at = e.refpoint_source + ":" + std::to_string(e.refpoint_line) +
                               ": $ROAD_CRG_MODS: the reference point u = " + text::format_number(u) +
                               " m, v = " + text::format_number(v) + " m";
        if (!(u >= s.u_start_m - 1e-9 && u <= s.u_end_m + 1e-9 && v >= s.v_m.front() - 1e-9 &&
              v <= s.v_m.back() + 1e-9))
            throw InputError(at + " lies outside the surface (u " + text::format_number(s.u_start_m) +
                             " to " + text::format_number(s.u_end_m) + " m, v " +
                             text::format_number(s.v_m.front()) + " to " + text::format_number(s.v_m.back()) +
                             " m)");
        double z = 0.0;
        try {
            z = crg_elevation_at(s, u, v);
        } catch (const InputError& error) {
            throw InputError(at + ": " + error.what());
        }
        shift = e.refpoint_z_m - z;  // by reference point: REFLINE_OFFSET_Z does not apply
    }
    s.z_start_m += shift;
    s.z_end_m += shift;
}

CrgSurface assemble(const std::string& source, const crg::ChannelDefs& defs, const crg::RoadParams& params,
                    const crg::GridLayout& layout, const crg::Evaluation& evaluation, const Payload& data) {
    CrgSurface s;
    s.source_name = source;
    s.format = defs.format;
    s.rows = data.rows;
    s.cols = layout.v_m.size();
    s.u_start_m = layout.u_start;
    s.u_increment_m = layout.u_increment;
    s.u_end_m = layout.u_end.value_or(s.u_at(s.rows - 1));
    s.v_m = layout.v_m;
    fill_grid(s, data, layout);
    if (defs.phi) {
        s.phi_rad = reference_channel(data, *defs.phi, true, std::numeric_limits<double>::infinity(), "phi");
        s.phi_rad[0] = params.phi_start ? params.phi_start->value : 0.0;  // as the C API does
        s.curved = turns(s.phi_rad);
    }
    if (defs.x && defs.y) {
        s.phi_rad = heading_from_points(data, *defs.x, *defs.y, s.u_increment_m);
        s.curved = turns(s.phi_rad);
    }
    if (defs.slope) s.slope = reference_channel(data, *defs.slope, true, 1.0, "slope");
    if (defs.bank) s.bank = reference_channel(data, *defs.bank, false, 1.0, "banking");
    s.constant_slope =
        constant_of(params.slope_start, params.slope_end, defs.slope.has_value(), "slope", source);
    s.constant_bank =
        constant_of(params.bank_start, params.bank_end, defs.bank.has_value(), "banking", source);
    s.z_start_m = params.z_start ? params.z_start->value : 0.0;
    s.has_z_end = params.z_end.has_value();
    s.z_end_m = params.z_end ? params.z_end->value : 0.0;
    s.border_mode_v = evaluation.border_mode_v;
    s.border_offset_v_m = evaluation.border_offset_v_m;
    apply_modifiers(s, evaluation, source);
    return s;
}

constexpr std::size_t kMaxReferenceDepth = 16;

// Where a referencing file's own $ROAD_CRG_OPTS / $ROAD_CRG_MODS came from:
// they replace the referenced file's, outermost first.
struct Replacing {
    const crg::Block* opts = nullptr;
    std::string opts_source;
    bool has_opts = false;
    const crg::Block* mods = nullptr;
    std::string mods_source;
    bool has_mods = false;
};

struct Visit {
    std::string name, identity;
};

// The path a $ROAD_CRG_FILE block names: its lines joined; a leading "$NAME"
// (up to the first '/') replaced by that environment variable; relative to
// the referencing file's folder.
std::string reference_path(const crg::Block& file, const std::string& source) {
    std::string path;
    for (const crg::HeaderLine& l : file.lines) path += std::string(l.text);
    if (path.empty())
        crg::fail_at(source, file.line, "$ROAD_CRG_FILE names no file (the block has no file name line)");
    if (path.front() == '$') {
        const std::size_t slash = path.find('/');
        const std::string name = path.substr(1, slash == std::string::npos ? std::string::npos : slash - 1);
        const char* value = name.empty() ? nullptr : std::getenv(name.c_str());
        if (!value)
            crg::fail_at(source, file.lines.front().number,
                         "$ROAD_CRG_FILE " + text::quote(path) + ": the environment variable " +
                             text::quote(name) + " is not set");
        path = std::string(value) + (slash == std::string::npos ? "" : path.substr(slash));
    }
    const std::size_t folder = source.find_last_of('/');
    if (path.front() != '/' && folder != std::string::npos) path = source.substr(0, folder + 1) + path;
    return path;
}

CrgSurface parse_level(const std::string& bytes, const std::string& source, std::vector<Visit>& chain,
                       const CrgFileLoader& loader, const Replacing& outer) {
    const crg::HeaderBlocks blocks = crg::split_header(bytes, source);
    Replacing replacing = outer;
    if (!replacing.has_opts && blocks.find("ROAD_CRG_OPTS")) {
        replacing.opts = blocks.find("ROAD_CRG_OPTS");
        replacing.opts_source = source;
    }
    if (!replacing.has_mods && blocks.find("ROAD_CRG_MODS")) {
        replacing.mods = blocks.find("ROAD_CRG_MODS");
        replacing.mods_source = source;
    }
    if (const crg::Block* file = blocks.find("ROAD_CRG_FILE")) {
        for (const char* own : {"ROAD_CRG", "KD_DEFINITION"})
            if (const crg::Block* b = blocks.find(own))
                crg::fail_at(source, b->line,
                             "$" + std::string(own) + " beside $ROAD_CRG_FILE (line " +
                                 std::to_string(file->line) +
                                 "): a file that references another holds no data of its own");
        if (blocks.separator_line)
            crg::fail_at(source, blocks.separator_line,
                         "data after a $ROAD_CRG_FILE reference (line " + std::to_string(file->line) +
                             "): a file that references another holds no data of its own");
        const std::string path = reference_path(*file, source);
        const std::size_t at_line = file->lines.front().number;
        if (!loader)
            crg::fail_at(source, at_line,
                         "$ROAD_CRG_FILE " + text::quote(path) + ": references are read from files only");
        if (chain.size() >= kMaxReferenceDepth)
            crg::fail_at(
                source, at_line,
                "$ROAD_CRG_FILE: more than " + std::to_string(kMaxReferenceDepth) + " references deep");
        CrgFile next;
        try {
            next = loader(path);
        } catch (const InputError& error) {
            crg::fail_at(source, at_line, "$ROAD_CRG_FILE: " + std::string(error.what()));
        }
        for (std::size_t i = 0; i < chain.size(); ++i) {
            if (chain[i].identity != next.identity) continue;
            std::string loop;
            for (std::size_t j = i; j < chain.size(); ++j) loop += text::quote(chain[j].name) + " -> ";
            crg::fail_at(source, at_line,
                         "$ROAD_CRG_FILE: the file references form a loop: " + loop + text::quote(path));
        }
        replacing.has_opts = replacing.has_opts || blocks.find("ROAD_CRG_OPTS");
        replacing.has_mods = replacing.has_mods || blocks.find("ROAD_CRG_MODS");
        chain.push_back({path, next.identity});
        CrgSurface s = parse_level(next.bytes, path, chain, loader, replacing);
        s.referenced_by.insert(s.referenced_by.begin(), source);
        return s;
    }
    const crg::Block* road = blocks.find("ROAD_CRG");
    const crg::Block* kd = blocks.find("KD_DEFINITION");
    if (!road)
        throw InputError(source + ": no $ROAD_CRG block (it must give at least REFERENCE_LINE_INCREMENT)");
    if (!kd) throw InputError(source + ": no $KD_DEFINITION block (the data format and channels)");
    const crg::RoadParams params = crg::parse_road_params(*road, source);
    const crg::ChannelDefs defs = crg::parse_channels(*kd, source);
    const crg::Evaluation evaluation =
        crg::parse_options(replacing.opts, replacing.opts_source, replacing.mods, replacing.mods_source);
    const crg::GridLayout layout = crg::grid_layout(params, defs, source);
    const Payload data = defs.binary() ? crg::read_binary_payload(bytes, blocks, defs, layout, source)
                                       : crg::read_ascii_payload(bytes, blocks, defs, layout, source);
    if (data.rows < 2)
        throw InputError(source + ": " + std::to_string(data.rows) + " data row(s) after the header (line " +
                         std::to_string(blocks.separator_line) + "); an OpenCRG surface needs at least two");
    return assemble(source, defs, params, layout, evaluation, data);
}

CrgSurface parse_root(const std::string& bytes, const std::string& source, const std::string& identity,
                      const CrgFileLoader& loader) {
    std::vector<Visit> chain{{source, identity}};
    return parse_level(bytes, source, chain, loader, Replacing{});
}

std::string identity_of(const std::string& path) {
    std::error_code error;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
    return error ? path : canonical.string();
}

}  // namespace

CrgSurface parse_crg(const std::string& bytes, const std::string& source_name, const CrgFileLoader& loader) {
    return parse_root(bytes, source_name, source_name, loader);
}

CrgSurface read_crg(const std::string& path) {
    // A referenced file is named in full (text::read_file shortens long names).
    const CrgFileLoader from_disk = [](const std::string& p) {
        try {
            return CrgFile{text::read_file(p), identity_of(p)};
        } catch (const InputError& error) {
            const std::string what = error.what();
            const std::size_t reason = what.rfind("': ");
            throw InputError("cannot read " + text::quote_name(p) + ": " +
                             (reason == std::string::npos ? what : what.substr(reason + 3)));
        }
    };
    return parse_root(text::read_file(path), path, identity_of(path), from_disk);
}

}  // namespace halftruck::host
