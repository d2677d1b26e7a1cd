#include "map/route_c_array.hpp"

#include <cstdio>

#include "map/map_image.hpp"

namespace halftruck::host {

namespace {

std::string c_double(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

}  // namespace

std::string route_c_array(const CompactRoute& route, const std::string& name, const std::string& source) {
    std::string out = "/* Route table (halftruck map --route-c-array, docs/map.md) of " +
                      c_comment_text(source) + ": 16-bit counts. Generated: do not edit. */\n";
    out += "#include <stddef.h>\n#include <stdint.h>\n\n";
    out += "const int16_t " + name + "_counts[] = {\n";
    char number[16];
    for (std::size_t i = 0; i < route.count; ++i) {
        if (i % 12 == 0) out += "   ";
        std::snprintf(number, sizeof number, " %d", static_cast<int>(route.counts[i]));
        out += number;
        if (i + 1 < route.count) out += ",";
        if (i % 12 == 11 || i + 1 == route.count) out += "\n";
    }
    out += "};\n";
    out += "const size_t " + name + "_count = " + std::to_string(route.count) + ";\n";
    out += "const double " + name + "_spacing_m = " + c_double(route.spacing_m) + ";\n";
    out += "const double " + name + "_quantum_m = " + c_double(route.quantum_m) + ";\n";
    out += "const double " + name + "_base_elevation_m = " + c_double(route.base_elevation_m) + ";\n";
    out += "const double " + name + "_begin_m = " + c_double(route.begin_m) + ";\n";
    return out;
}

}  // namespace halftruck::host
