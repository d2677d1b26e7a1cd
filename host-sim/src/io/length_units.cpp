#include "io/length_units.hpp"

#include <string>

#include "io/input_text.hpp"

namespace halftruck::host {

namespace {

struct Unit {
    const char* name;
    double metres;
};

constexpr Unit kUnits[] = {{"m", 1.0},        {"meter", 1.0},     {"meters", 1.0},    {"metre", 1.0},
                           {"metres", 1.0},   {"cm", 0.01},       {"mm", 1e-3},       {"um", 1e-6},
                           {"micron", 1e-6},  {"microns", 1e-6},  {"km", 1e3},        {"in", 0.0254},
                           {"inch", 0.0254},  {"inches", 0.0254}, {"ft", 0.3048},     {"feet", 0.3048},
                           {"foot", 0.3048},  {"mi", 1609.344},   {"mile", 1609.344}, {"miles", 1609.344},
                           {"mils", 2.54e-5}, {"mil", 2.54e-5}};

}  // namespace

std::optional<double> metres_per_unit(std::string_view unit) {
    std::string u(text::trim(unit));
    for (char& c : u) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    for (const Unit& k : kUnits)
        if (u == k.name) return k.metres;
    return std::nullopt;
}

const char* known_length_units() {
    return "m, cm, mm, um, km, in, ft, mi, mils";
}

}  // namespace halftruck::host
