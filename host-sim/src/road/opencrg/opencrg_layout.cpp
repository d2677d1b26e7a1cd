#include "road/opencrg/opencrg_layout.hpp"

#include <algorithm>
#include <cmath>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host::crg {
namespace {

constexpr double kDefaultVIncrement = 0.01;  // m, as both OpenCRG APIs assume
constexpr double kVTolerance = 1e-6;         // m; the C API's smallest long-section spacing

bool same(double a, double b) {
    return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

// The header value, the U: channel's, or the default; both given must agree.
double u_value(const std::optional<Param>& header, const std::optional<UChannel>& u,
               std::optional<double> UChannel::*field, const char* what, double fallback,
               const std::string& source) {
    // "U:reference line x" carries x for viewing, not u: $ROAD_CRG alone defines u.
    const std::optional<double> from_u = u && !u->x_spelling ? (*u).*field : std::nullopt;
    if (header && from_u && !same(header->value, *from_u))
        fail_at(source, u->line,
                "$KD_DEFINITION: U:reference line u: " + std::string(what) + " " +
                    text::format_number(*from_u) + " differs from " + header->key + " = " + header->text +
                    " on line " + std::to_string(header->line));
    return header ? header->value : from_u.value_or(fallback);
}

void declared_rows(const RoadParams& p, const ChannelDefs& defs, GridLayout& g, const std::string& source) {
    const Param& end = *p.u_end;
    const std::string range = "u " + text::format_number(g.u_start) + " to " + end.text + " by " +
                              text::format_number(g.u_increment);
    if (!(end.value > g.u_start))
        fail_at(source, end.line,
                "$ROAD_CRG: " + end.key + ": " + text::quote(end.text) +
                    " must be greater than the start u " + text::format_number(g.u_start));
    const double steps = (end.value - g.u_start) / g.u_increment;
    const double values = (steps + 1.0) * static_cast<double>(defs.channels);
    if (!(values <= static_cast<double>(kMaxValues)))  // also NaN and infinity
        fail_at(source, end.line,
                "$ROAD_CRG: " + range + " declares " + text::format_number(std::floor(steps) + 1.0) +
                    " rows of " + std::to_string(defs.channels) + " channels, more than the " +
                    std::to_string(kMaxValues) + " values this reader accepts");
    const double whole = std::round(steps);
    if (std::fabs(steps - whole) > 1e-4)
        fail_at(source, end.line,
                "$ROAD_CRG: " + range + ": the length " + text::format_number(end.value - g.u_start) +
                    " m is not a whole number of increments");
    g.u_end = end.value;
    g.rows = static_cast<std::size_t>(whole) + 1;
    g.rows_text = std::to_string(*g.rows) + " rows (" + range + ")";
}

void by_position(const RoadParams& p, const ChannelDefs& defs, GridLayout& g, const std::string& source) {
    std::vector<LongSection> s = defs.sections;
    std::sort(s.begin(), s.end(), [](const LongSection& a, const LongSection& b) { return a.key < b.key; });
    for (std::size_t i = 1; i < s.size(); ++i)
        if (!(s[i].key - s[i - 1].key >= kVTolerance))
            fail_at(source, s[i].line,
                    "$KD_DEFINITION: the long sections at v = " + text::format_number(s[i - 1].key) +
                        " (line " + std::to_string(s[i - 1].line) +
                        ") and v = " + text::format_number(s[i].key) + " are less than " +
                        text::format_number(kVTolerance) + " m apart");
    const auto check_border = [&](const std::optional<Param>& border, const LongSection& outer) {
        if (border && std::fabs(border->value - outer.key) > kVTolerance)
            fail_at(source, border->line,
                    "$ROAD_CRG: " + border->key + ": " + text::quote(border->text) +
                        " does not match the outer long section at v = " + text::format_number(outer.key) +
                        " (line " + std::to_string(outer.line) + ")");
    };
    check_border(p.v_right, s.front());
    check_border(p.v_left, s.back());
    for (const LongSection& l : s) {
        g.v_m.push_back(l.key);
        g.section_channel.push_back(l.channel);
    }
}

void by_number(const RoadParams& p, const ChannelDefs& defs, GridLayout& g, const std::string& source) {
    const std::size_t n = defs.sections.size();
    const double gaps = static_cast<double>(n - 1);
    double inc = p.v_increment ? p.v_increment->value : kDefaultVIncrement;
    if (!p.v_increment && p.v_right && p.v_left) inc = (p.v_left->value - p.v_right->value) / gaps;
    if (!(inc > 0.0))
        fail_at(source, p.v_left->line,
                "$ROAD_CRG: " + p.v_left->key + ": " + text::quote(p.v_left->text) +
                    " must be greater than " + p.v_right->key + " " + p.v_right->text);
    double right = -0.5 * gaps * inc;  // centred on the reference line, as the MATLAB API does
    if (p.v_right)
        right = p.v_right->value;
    else if (p.v_left)
        right = p.v_left->value - gaps * inc;
    const double left = right + gaps * inc;
    if (p.v_left && std::fabs(left - p.v_left->value) > kVTolerance)
        fail_at(source, p.v_left->line,
                "$ROAD_CRG: " + p.v_left->key + ": " + text::quote(p.v_left->text) + " does not match " +
                    std::to_string(n) + " long sections from v = " + text::format_number(right) + " by " +
                    text::format_number(inc) + " m, which end at " + text::format_number(left));
    std::vector<std::size_t> channel(n);
    for (const LongSection& l : defs.sections) channel[static_cast<std::size_t>(l.key) - 1] = l.channel;
    for (std::size_t i = 0; i < n; ++i) {
        const double v = right + static_cast<double>(i) * inc;
        if (!std::isfinite(v) || (i > 0 && !(v > g.v_m.back())))
            throw InputError(source + ": $ROAD_CRG: long sections from v = " + text::format_number(right) +
                             " by " + text::format_number(inc) + " m are not distinct numbers");
        g.v_m.push_back(v);
        g.section_channel.push_back(channel[i]);
    }
}

}  // namespace

GridLayout grid_layout(const RoadParams& p, const ChannelDefs& defs, const std::string& source) {
    GridLayout g;
    g.u_increment = u_value(p.u_increment, defs.u, &UChannel::increment, "increment", 0.0, source);
    if (!(g.u_increment > 0.0))
        fail_at(source, p.block_line,
                "$ROAD_CRG: REFERENCE_LINE_INCREMENT is missing (the one road parameter an "
                "OpenCRG file must give)");
    g.u_start = u_value(p.u_start, defs.u, &UChannel::start, "start", 0.0, source);
    if (p.u_end) declared_rows(p, defs, g, source);
    if (defs.by_position)
        by_position(p, defs, g, source);
    else
        by_number(p, defs, g, source);
    return g;
}

}  // namespace halftruck::host::crg
