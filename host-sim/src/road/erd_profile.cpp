#include "road/erd_profile.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "io/length_units.hpp"

namespace halftruck::host {

namespace {

constexpr double kMaxValues = 5e7;
constexpr std::size_t kMaxChannels = 1000;

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
    throw InputError(source + ":" + std::to_string(line) + ": " + what);
}

// The fields of line 2, separated by commas and/or blanks.
std::vector<std::string_view> fields_of(std::string_view line) {
    std::vector<std::string_view> f;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != ',') ++i;
        if (i > start) f.push_back(line.substr(start, i - start));
    }
    return f;
}

// Fortran-style numbers too: "0.2500000E+00", "0.25D+00".
const char* parse_erd_number(std::string_view s, double& v) {
    std::string t(s);
    for (char& c : t)
        if (c == 'd' || c == 'D') c = 'e';
    return text::parse_number(t, v);
}

long whole_field(std::string_view f, std::size_t index, const std::string& source, const char* what) {
    double v = 0.0;
    if (const char* problem = parse_erd_number(f, v))
        fail(source, 2,
             "field " + std::to_string(index) + " (" + what + ") " + text::quote(f) + " " + problem);
    if (v != std::floor(v) || std::fabs(v) > 1e12)
        fail(source, 2,
             "field " + std::to_string(index) + " (" + what + ") " + text::quote(f) +
                 " is not a whole number");
    return static_cast<long>(v);
}

// The values of a keyword line: 8-character fields after the 8-character keyword.
std::vector<std::string> columns(std::string_view rest, std::size_t count) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t at = 8 * i;
        out.emplace_back(at < rest.size() ? text::trim(rest.substr(at, 8)) : std::string_view());
    }
    return out;
}

double decode(const unsigned char* p, std::size_t bytes) {
    std::uint64_t bits = 0;
    for (std::size_t b = bytes; b-- > 0;) bits = (bits << 8) | p[b];  // little endian
    if (bytes == 4) {
        const auto narrow = static_cast<std::uint32_t>(bits);
        float f = 0.0f;
        std::memcpy(&f, &narrow, sizeof f);
        return static_cast<double>(f);
    }
    double d = 0.0;
    std::memcpy(&d, &bits, sizeof d);
    return d;
}

}  // namespace

std::string erd_binary_path(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.rfind('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + ".bin";
    return path.substr(0, dot) + ".bin";
}

ErdFile parse_erd(const std::string& bytes, const std::string& source, const ErdDataLoader& loader) {
    ErdFile erd;
    erd.source_name = source;
    text::LineReader reader(bytes);
    std::string_view line;
    std::size_t number = 0;
    if (!reader.next(line, number) || text::trim(line).rfind("ERDFILEV2", 0) != 0)
        fail(source, 1, "an ERD file starts with 'ERDFILEV2.00', got " + text::quote(text::trim(line)));
    if (!reader.next(line, number)) fail(source, 2, "the ERD header ends before its data layout line");
    const std::vector<std::string_view> f = fields_of(line);
    if (f.size() < 6)
        fail(source, 2,
             "expected 'NCHAN, NPTS, STORAGE, 1, BYTES, INTERVAL', got " + text::quote(text::trim(line)));
    const long channels = whole_field(f[0], 1, source, "channels");
    const long samples = whole_field(f[1], 2, source, "samples per channel");
    const long storage = whole_field(f[2], 3, source, "storage");
    const long implied_x = whole_field(f[3], 4, source, "independent variable");
    const long value_bytes = whole_field(f[4], 5, source, "bytes per value");
    double interval = 0.0;
    if (const char* problem = parse_erd_number(f[5], interval))
        fail(source, 2, "field 6 (interval) " + text::quote(f[5]) + " " + problem);
    if (channels < 1 || channels > static_cast<long>(kMaxChannels))
        fail(source, 2, "field 1 (channels) " + text::quote(f[0]) + " must be from 1 to 1000");
    if (samples < 2)
        fail(source, 2, "field 2 (samples per channel) " + text::quote(f[1]) + " must be at least 2");
    if (static_cast<double>(samples) * static_cast<double>(channels) > kMaxValues)
        fail(source, 2,
             text::quote(f[0]) + " channels of " + text::quote(f[1]) +
                 " samples are more than the 5e7 values this reader accepts");
    if (implied_x != 1)
        fail(source, 2,
             "field 4 (independent variable) " + text::quote(f[3]) +
                 ": only 1 (distance implied by the interval) is supported");
    if (!(interval > 0.0) || interval > 1e3)
        fail(source, 2,
             "field 6 (interval) " + text::quote(f[5]) + " must be greater than zero and at most 1000");
    erd.binary = storage != -1;
    if (erd.binary && value_bytes != 4 && value_bytes != 8)
        fail(source, 2,
             "field 5 (bytes per value) " + text::quote(f[4]) +
                 ": binary data must be 4 (float32) or 8 (float64) bytes a value");
    const auto n = static_cast<std::size_t>(channels);
    erd.samples = static_cast<std::size_t>(samples);
    std::vector<std::string> names(n), units(n);
    std::string x_unit;
    std::size_t x_unit_line = 0, units_line = 0;
    bool ended = false;
    while (reader.next(line, number)) {
        const std::string_view t = text::trim(line);
        if (t.empty()) continue;
        const std::string key(text::trim(line.substr(0, std::min<std::size_t>(8, line.size()))));
        const std::string_view rest = line.size() > 8 ? line.substr(8) : std::string_view();
        if (t == "END") {
            ended = true;
            break;
        }
        if (key == "SHORTNAM") names = columns(rest, n);
        if (key == "UNITSNAM") {
            units = columns(rest, n);
            units_line = number;
        }
        if (key == "XUNITS" || key == "GENUNITS") {
            x_unit = std::string(text::trim(rest));
            x_unit_line = number;
        }
        if (key == "TITLE") erd.title = std::string(text::trim(rest));
        // Other keywords (DATE, LONGNAME, GENNAME, ...) describe the data only.
    }
    if (!ended) throw InputError(source + ": the ERD header has no 'END' line");
    const std::size_t data_line = number + 1;
    double x_scale = 1.0;
    if (!x_unit.empty()) {
        const auto s = metres_per_unit(x_unit);
        if (!s)
            fail(source, x_unit_line,
                 "unknown unit of distance " + text::quote(x_unit) + " (m, ft, km, mi, ...)");
        x_scale = *s;
    }
    erd.spacing_m = interval * x_scale;
    std::vector<double> scale(n);
    for (std::size_t c = 0; c < n; ++c) {
        if (names[c].empty()) names[c] = "channel " + std::to_string(c + 1);
        if (units[c].empty())
            throw InputError(source + ": channel " + std::to_string(c + 1) + " (" + names[c] +
                             ") has no unit (UNITSNAM), so its elevations cannot be converted to metres");
        const auto s = metres_per_unit(units[c]);
        if (!s)
            fail(source, units_line,
                 "UNITSNAM: channel " + std::to_string(c + 1) + " (" + names[c] + "): unknown unit " +
                     text::quote(units[c]) + " (m, mm, in, ...)");
        scale[c] = *s;
    }
    erd.names = names;
    erd.units = units;
    erd.elevation_m.assign(n, std::vector<double>());
    const auto reserve = [&] {
        for (auto& ch : erd.elevation_m) ch.reserve(erd.samples);
    };
    const auto store = [&](std::size_t index, double v, const std::string& where) {
        const std::size_t c = index % n;
        const double z = v * scale[c];
        if (!std::isfinite(z) || std::fabs(z) > kMaxRoadElevationM)
            throw InputError(where + ": sample " + std::to_string(index / n + 1) + ", channel " +
                             std::to_string(c + 1) + " (" + names[c] + "): " + text::format_number(v) + " " +
                             units[c] +
                             (std::isfinite(z) ? " is beyond +-100 km" : " is not a finite number"));
        erd.elevation_m[c].push_back(z);
    };
    const std::size_t total = erd.samples * n;
    if (!erd.binary) {
        erd.data_name = source;
        // Each value takes at least two characters: a header that declares
        // more than the rest of the file can hold is refused before allocating.
        const auto consumed = static_cast<std::size_t>(line.data() + line.size() - bytes.data());
        const std::size_t rest_bytes = bytes.size() - std::min(bytes.size(), consumed);
        if (static_cast<double>(total) * 2.0 > static_cast<double>(rest_bytes) + 1.0)
            throw InputError(source + ":" + std::to_string(data_line) + ": the header declares " +
                             std::to_string(erd.samples) + " samples of " + std::to_string(n) +
                             " channels (" + std::to_string(total) + " values), more than the " +
                             std::to_string(rest_bytes) + " bytes after END can hold");
        reserve();
        std::size_t index = 0;
        while (reader.next(line, number)) {
            for (std::string_view token : fields_of(line)) {
                const std::string at = source + ":" + std::to_string(number);
                if (index == total)
                    throw InputError(at + ": more values than the header's " + std::to_string(erd.samples) +
                                     " samples of " + std::to_string(n) + " channels");
                double v = 0.0;
                if (const char* problem = parse_erd_number(token, v))
                    throw InputError(at + ": sample " + std::to_string(index / n + 1) + ", channel " +
                                     std::to_string(index % n + 1) + ": " + text::quote(token) + " " +
                                     problem);
                store(index++, v, at);
            }
        }
        if (index < total)
            throw InputError(source + ":" + std::to_string(data_line) + ": the data hold " +
                             std::to_string(index) + " values, the header declares " +
                             std::to_string(erd.samples) + " samples of " + std::to_string(n) +
                             " channels (" + std::to_string(total) + ")");
        return erd;
    }
    erd.data_name = erd_binary_path(source);
    if (!loader)
        throw InputError(source + ": its binary data part " + text::quote(erd.data_name) +
                         " cannot be read here");
    const std::string data = loader(erd.data_name);
    const std::size_t width = static_cast<std::size_t>(value_bytes);
    if (data.size() != total * width)
        throw InputError(erd.data_name + ": " + std::to_string(data.size()) + " bytes, but the header " +
                         source + " declares " + std::to_string(erd.samples) + " samples of " +
                         std::to_string(n) + " channels of " + std::to_string(width) + " bytes (" +
                         std::to_string(total * width) + ")");
    reserve();
    const auto* p = reinterpret_cast<const unsigned char*>(data.data());
    for (std::size_t i = 0; i < total; ++i)
        store(i, decode(p + i * width, width), erd.data_name + ": byte " + std::to_string(i * width));
    return erd;
}

ErdFile read_erd(const std::string& path) {
    return parse_erd(text::read_file(path), path, [](const std::string& p) { return text::read_file(p); });
}

std::size_t erd_channel_index(const ErdFile& erd, const std::optional<std::string>& channel) {
    const std::size_t n = erd.names.size();
    std::string list;
    for (std::size_t c = 0; c < n; ++c) list += (c ? ", " : "") + std::to_string(c + 1) + " " + erd.names[c];
    if (!channel) {
        if (n == 1) return 0;
        throw InputError(erd.source_name + " has " + std::to_string(n) + " profile channels (" + list +
                         "): pick one with --channel NAME|N");
    }
    const auto lower = [](std::string s) {
        for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
        return s;
    };
    for (std::size_t c = 0; c < n; ++c)
        if (lower(erd.names[c]) == lower(*channel)) return c;
    double v = 0.0;
    if (!text::parse_number(*channel, v) && v == std::floor(v) && v >= 1.0 && v <= static_cast<double>(n))
        return static_cast<std::size_t>(v) - 1;
    throw InputError(erd.source_name + ": --channel " + text::quote(*channel) + " is none of its channels (" +
                     list + ")");
}

RoadProfile erd_profile(const ErdFile& erd, const std::optional<std::string>& channel) {
    const std::size_t c = erd_channel_index(erd, channel);
    RoadProfile p;
    p.elevation_m = erd.elevation_m[c];
    p.distance_m.resize(p.elevation_m.size());
    for (std::size_t i = 0; i < p.distance_m.size(); ++i)
        p.distance_m[i] = static_cast<double>(i) * erd.spacing_m;
    return p;
}

}  // namespace halftruck::host
