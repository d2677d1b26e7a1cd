#include "road/road_spec.hpp"

#include <cstddef>
#include <string_view>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {
namespace {

struct Key {
    const char* name;
    double RoadSpec::*member;
};

constexpr Key kHalfSineKeys[] = {
    {"height", &RoadSpec::height_m}, {"length", &RoadSpec::length_m}, {"start", &RoadSpec::start_m}};
constexpr Key kTrapezoidKeys[] = {{"height", &RoadSpec::height_m},
                                  {"length", &RoadSpec::length_m},
                                  {"ramp", &RoadSpec::ramp_m},
                                  {"start", &RoadSpec::start_m}};

std::string key_list(const Key* keys, std::size_t n) {
    std::string list;
    for (std::size_t i = 0; i < n; ++i) list += (i ? ", " : "") + std::string(keys[i].name);
    return list;
}

}  // namespace

RoadSpec parse_road_spec(const std::string& spec) {
    const std::string prefix = "road-spec " + text::quote(spec) + ": ";
    const auto fail = [&prefix](const std::string& what) { return InputError(prefix + what); };
    for (char c : spec)
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') throw fail("whitespace is not allowed");

    RoadSpec road;
    road.text = spec;
    const std::size_t colon = spec.find(':');
    const std::string_view whole(spec);
    const std::string_view kind = whole.substr(0, colon);
    const Key* keys = nullptr;
    std::size_t key_count = 0;
    if (kind == "flat") {
        if (colon != std::string::npos) throw fail("'flat' takes no parameters");
        return road;
    } else if (kind == "half-sine") {
        road.kind = RoadKind::half_sine;
        keys = kHalfSineKeys;
        key_count = sizeof kHalfSineKeys / sizeof kHalfSineKeys[0];
    } else if (kind == "trapezoid") {
        road.kind = RoadKind::trapezoid;
        keys = kTrapezoidKeys;
        key_count = sizeof kTrapezoidKeys / sizeof kTrapezoidKeys[0];
    } else {
        throw fail("unknown road kind " + text::quote(kind) + " (known: flat, half-sine, trapezoid)");
    }

    bool seen[4] = {};
    if (colon != std::string::npos) {
        std::string_view rest = whole.substr(colon + 1);
        while (true) {
            const std::size_t comma = rest.find(',');
            const std::string_view item = rest.substr(0, comma);
            const std::size_t eq = item.find('=');
            if (eq == std::string_view::npos || eq == 0)
                throw fail("expected 'key=value', got " + text::quote(item));
            const std::string_view name = item.substr(0, eq);
            const std::string_view value = item.substr(eq + 1);
            std::size_t k = 0;
            while (k < key_count && name != keys[k].name) ++k;
            if (k == key_count)
                throw fail("unknown key " + text::quote(name) + " for " + std::string(kind) +
                           " (known: " + key_list(keys, key_count) + ")");
            if (seen[k]) throw fail("'" + std::string(keys[k].name) + "' repeated");
            seen[k] = true;
            double v = 0.0;
            if (const char* problem = text::parse_number(value, v))
                throw fail(std::string(keys[k].name) + ": value " + text::quote(value) + " " + problem);
            road.*(keys[k].member) = v;
            if (comma == std::string_view::npos) break;
            rest.remove_prefix(comma + 1);
        }
    }

    // height and length are the first two keys of both kinds; ramp is the trapezoid's third.
    if (!seen[0]) throw fail("missing 'height'");
    if (!seen[1]) throw fail("missing 'length'");
    if (!(road.length_m > 0.0))
        throw fail("length must be greater than zero, got " + text::format_number(road.length_m));
    if (road.kind == RoadKind::trapezoid) {
        if (!seen[2]) road.ramp_m = road.length_m / 3.0;  // spec section 8 (assumed)
        if (road.ramp_m < 0.0 || 2.0 * road.ramp_m > road.length_m)
            throw fail("ramp " + text::format_number(road.ramp_m) + " must satisfy 0 <= ramp <= length/2 (" +
                       text::format_label(road.length_m / 2.0) + ")");
    }
    return road;
}

std::string describe_road(const RoadSpec& spec) {
    const auto m = [](const char* name, double v) {
        return std::string(" ") + name + "=" + text::format_label(v) + " m";
    };
    switch (spec.kind) {
        case RoadKind::flat:
            return "flat";
        case RoadKind::half_sine:
            return "half-sine" + m("height", spec.height_m) + m("length", spec.length_m) +
                   m("start", spec.start_m);
        case RoadKind::trapezoid:
            return "trapezoid" + m("height", spec.height_m) + m("length", spec.length_m) +
                   m("ramp", spec.ramp_m) + m("start", spec.start_m);
        case RoadKind::profile:
            return "recorded profile";
        case RoadKind::route:
            return "compact route";
    }
    return "unknown road";
}

}  // namespace halftruck::host
