// Reading an OpenCRG file: the header's blocks, road parameters, channels and
// options; the payload they describe; and from both the surface.
#include "opencrg_reader.hpp"

#include <cmath>
#include <limits>

#include "input_error.hpp"
#include "input_text.hpp"
#include "opencrg_blocks.hpp"
#include "opencrg_channels.hpp"
#include "opencrg_layout.hpp"
#include "opencrg_options.hpp"
#include "opencrg_payload.hpp"
#include "opencrg_road_params.hpp"

namespace halftruck::host {
namespace {

using crg::Payload;

constexpr double kMaxElevation = 1e5;  // m; beyond this a value is not a road elevation
constexpr double kStraightPhi = 1e-5;  // rad; float32 headings of a straight line vary less
constexpr double kTwoPi = 6.283185307179586;

std::string num(double v) {
    return text::format_number(v);
}

// A "reference line" channel: per segment (slope, phi: row 0 unused) or per row.
std::vector<double> reference_channel(const Payload& data, std::size_t channel, bool per_segment,
                                      double limit, const char* name) {
    std::vector<double> out(data.rows, 0.0);
    for (std::size_t r = per_segment ? 1 : 0; r < data.rows; ++r) {
        const double v = data.values[r * data.channels + channel];
        if (std::isnan(v) || std::fabs(v) > limit)
            throw InputError(data.location(r, channel) + ": data row " + std::to_string(r + 1) +
                             ": reference line " + name + " " +
                             (std::isnan(v) ? "is missing (NaN)" : num(v) + " is beyond +-" + num(limit)));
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
        throw InputError(crg::where(*end, source) + " differs from the start value " + num(s) +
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
            if (std::fabs(z) > kMaxElevation)
                throw InputError(data.location(r, channel) + ": data row " + std::to_string(r + 1) +
                                 ", long section at v = " + num(s.v_m[c]) + ": elevation " + num(z) +
                                 " m is beyond +-100 km");
            s.nan_count += std::isnan(z) ? 1 : 0;
            valid += std::isnan(z) ? 0 : 1;
            s.elevation_m[r * s.cols + c] = z;
        }
        if (!valid)  // OpenCRG needs one valid value per cross section
            throw InputError(data.location(r, layout.section_channel[0]) + ": data row " +
                             std::to_string(r + 1) + " (u = " + num(s.u_at(r)) +
                             " m) has no valid elevation: every long section is NaN");
    }
}

bool turns(const std::vector<double>& phi) {
    for (std::size_t r = 2; r < phi.size(); ++r)
        if (std::fabs(std::remainder(phi[r] - phi[1], kTwoPi)) > kStraightPhi) return true;
    return false;
}

CrgSurface assemble(const std::string& source, const crg::ChannelDefs& defs, const crg::RoadParams& params,
                    const crg::GridLayout& layout, const crg::BorderV& border, const Payload& data) {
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
    if (defs.slope) s.slope = reference_channel(data, *defs.slope, true, 1.0, "slope");
    if (defs.bank) s.bank = reference_channel(data, *defs.bank, false, 1.0, "banking");
    s.constant_slope =
        constant_of(params.slope_start, params.slope_end, defs.slope.has_value(), "slope", source);
    s.constant_bank =
        constant_of(params.bank_start, params.bank_end, defs.bank.has_value(), "banking", source);
    s.z_start_m = params.z_start ? params.z_start->value : 0.0;
    s.has_z_end = params.z_end.has_value();
    s.z_end_m = params.z_end ? params.z_end->value : 0.0;
    s.border_mode_v = border.mode;
    s.border_offset_v_m = border.offset_m;
    return s;
}

}  // namespace

CrgSurface parse_crg(const std::string& bytes, const std::string& source_name) {
    const crg::HeaderBlocks blocks = crg::split_header(bytes, source_name);
    const crg::Block* road = blocks.find("ROAD_CRG");
    const crg::Block* kd = blocks.find("KD_DEFINITION");
    if (!road)
        throw InputError(source_name +
                         ": no $ROAD_CRG block (it must give at least REFERENCE_LINE_INCREMENT)");
    if (!kd) throw InputError(source_name + ": no $KD_DEFINITION block (the data format and channels)");
    const crg::RoadParams params = crg::parse_road_params(*road, source_name);
    const crg::ChannelDefs defs = crg::parse_channels(*kd, source_name);
    const crg::BorderV border =
        crg::parse_options(blocks.find("ROAD_CRG_OPTS"), blocks.find("ROAD_CRG_MODS"), source_name);
    const crg::GridLayout layout = crg::grid_layout(params, defs, source_name);
    const Payload data = defs.binary() ? crg::read_binary_payload(bytes, blocks, defs, layout, source_name)
                                       : crg::read_ascii_payload(bytes, blocks, defs, layout, source_name);
    if (data.rows < 2)
        throw InputError(source_name + ": " + std::to_string(data.rows) +
                         " data row(s) after the header (line " + std::to_string(blocks.separator_line) +
                         "); an OpenCRG surface needs at least two");
    return assemble(source_name, defs, params, layout, border, data);
}

CrgSurface read_crg(const std::string& path) {
    return parse_crg(text::read_file(path), path);
}

}  // namespace halftruck::host
