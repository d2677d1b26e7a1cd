#include "map/map_image.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "io/whole_file.hpp"

namespace halftruck::host {

namespace {

void put_u16(std::vector<std::uint8_t>& b, std::size_t at, std::uint16_t v) {
    b[at] = static_cast<std::uint8_t>(v);
    b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
    put_u16(b, at, static_cast<std::uint16_t>(v));
    put_u16(b, at + 2, static_cast<std::uint16_t>(v >> 16));
}
void put_u64(std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t v) {
    put_u32(b, at, static_cast<std::uint32_t>(v));
    put_u32(b, at + 4, static_cast<std::uint32_t>(v >> 32));
}
void put_f64(std::vector<std::uint8_t>& b, std::size_t at, double v) {
    std::uint64_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    put_u64(b, at, u);
}
void put_f32(std::vector<std::uint8_t>& b, std::size_t at, float v) {
    std::uint32_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    put_u32(b, at, u);
}
std::uint32_t millimetres(double m) {
    return static_cast<std::uint32_t>(std::lround(m * 1000.0));
}

}  // namespace

std::vector<std::uint8_t> encode_map_image(const RouteMap& map, const CompactRoute& route) {
    namespace o = map_offset;
    const std::size_t payloads = map.payloads.size();
    const std::size_t cells = payloads ? map.payloads.front().cells.size() : 0;
    const std::size_t header = kMapFixedHeaderBytes + kMapPayloadBytes * payloads;
    std::vector<std::uint8_t> b(header + 2 * payloads * cells + kMapCrcBytes, 0);
    for (std::size_t i = 0; i < 4; ++i) b[i] = kMapMagic[i];
    put_u16(b, o::version, kMapVersion);
    put_u16(b, o::header_bytes, static_cast<std::uint16_t>(header));
    put_u16(b, o::payloads, static_cast<std::uint16_t>(payloads));
    put_u16(b, o::metric, static_cast<std::uint16_t>(map.metric));
    put_f32(b, o::threshold, static_cast<float>(map.threshold));
    put_u32(b, o::route_checksum, route_checksum(route));
    put_u32(b, o::route_samples, static_cast<std::uint32_t>(route.count));
    put_u32(b, o::cell_mm, map.cell_mm);
    put_u32(b, o::cells, static_cast<std::uint32_t>(cells));
    put_u32(b, o::window_length_mm, millimetres(map.window_length_m));
    put_f64(b, o::route_begin_m, route.begin_m);
    put_f64(b, o::route_length_m, route.end_m() - route.begin_m);
    put_f64(b, o::route_spacing_m, route.spacing_m);
    put_u32(b, o::window_hop_mm, millimetres(map.window_hop_m));
    for (std::size_t p = 0; p < payloads; ++p) {
        const std::size_t at = kMapFixedHeaderBytes + kMapPayloadBytes * p;
        put_f32(b, at, static_cast<float>(map.payloads[p].params.sprung_mass_kg));
        put_f32(b, at + 4, static_cast<float>(map.payloads[p].params.pitch_inertia_kgm2));
        for (std::size_t c = 0; c < cells; ++c) {
            const CellLimit& l = map.payloads[p].cells[c];
            put_u16(b, header + 2 * (p * cells + c), encode_cell(l.status, l.limit_dkmh));
        }
    }
    put_u32(b, b.size() - kMapCrcBytes, crc32(b.data(), b.size() - kMapCrcBytes));
    return b;
}

std::string c_comment_text(const std::string& source) {
    std::string safe;
    for (char c : source) {
        const unsigned char u = static_cast<unsigned char>(c);
        safe += (u >= 32 && u < 127 && c != '*') ? c : '?';
    }
    return safe;
}

bool is_c_identifier(const std::string& name) {
    static const char* const kKeywords[] = {
        "auto",     "break",  "case",   "char",     "const",      "continue", "default",  "do",
        "double",   "else",   "enum",   "extern",   "float",      "for",      "goto",     "if",
        "inline",   "int",    "long",   "register", "restrict",   "return",   "short",    "signed",
        "sizeof",   "static", "struct", "switch",   "typedef",    "union",    "unsigned", "void",
        "volatile", "while",  "_Bool",  "_Complex", "_Imaginary", "bool",     "true",     "false"};
    if (name.empty() || name.size() > 200) return false;
    if (std::isdigit(static_cast<unsigned char>(name[0]))) return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_') || static_cast<unsigned char>(c) > 127)
            return false;
    for (const char* k : kKeywords)
        if (name == k) return false;
    return true;
}

std::string map_c_array(const std::vector<std::uint8_t>& image, const std::string& name,
                        const std::string& source) {
    const std::string safe = c_comment_text(source);
    // What built it, from the image's own header (version 2: metric and threshold).
    std::string judged;
    if (image.size() >= kMapFixedHeaderBytes) {
        const std::uint16_t metric = map_detail::u16_at(image.data() + map_offset::metric);
        const double threshold =
            map_detail::float_of(map_detail::u32_at(image.data() + map_offset::threshold));
        char text[96];
        if (metric == static_cast<std::uint16_t>(ComfortMetric::iso2631))
            std::snprintf(text, sizeof text, ", metric iso2631: MTVV at most %g m/s^2", threshold);
        else
            std::snprintf(text, sizeof text, ", metric rcl: peak RCL at most %g dB", threshold);
        judged = text;
    }
    std::string out = "/* Comfort-limit map (halftruck map, format version " + std::to_string(kMapVersion) +
                      judged + ", docs/map.md) of " + safe + ". Generated: do not edit. */\n";
    out += "#include <stddef.h>\n#include <stdint.h>\n\n";
    out += "const uint8_t " + name + "[] = {\n";
    char hex[8];
    for (std::size_t i = 0; i < image.size(); ++i) {
        if (i % 12 == 0) out += "   ";
        std::snprintf(hex, sizeof hex, " 0x%02x", image[i]);
        out += hex;
        if (i + 1 < image.size()) out += ",";
        if (i % 12 == 11 || i + 1 == image.size()) out += "\n";
    }
    out += "};\nconst size_t " + name + "_size = " + std::to_string(image.size()) + ";\n";
    return out;
}

void write_binary_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    // Whole or not at all (whole_file.hpp): a flash image cut short must never be flashed.
    write_whole_file(path, std::string(bytes.begin(), bytes.end()));
}

std::vector<std::uint8_t> read_binary_file(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InputError("cannot open " + text::quote(path) + ": " + std::strerror(errno));
    std::vector<std::uint8_t> bytes;
    std::uint8_t buffer[65536];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
        bytes.insert(bytes.end(), buffer, buffer + got);
        if (bytes.size() > (std::size_t{1} << 30)) {
            std::fclose(f);
            throw InputError(text::quote(path) + ": larger than 1 GiB: not a map image");
        }
    }
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) throw InputError("cannot read " + text::quote(path));
    return bytes;
}

}  // namespace halftruck::host
