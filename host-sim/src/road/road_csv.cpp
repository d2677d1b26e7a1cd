#include "road/road_csv.hpp"

#include <cstddef>
#include <string_view>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "io/output_file.hpp"
#include "io/utf8_text.hpp"

namespace halftruck::host {
namespace {

constexpr const char* kHeader = "distance_m,elevation_m";
constexpr const char* kColumn[2] = {"distance_m", "elevation_m"};

// Splits a row at its single comma; false unless there are exactly two fields.
bool split_two(std::string_view row, std::string_view& first, std::string_view& second) {
    const std::size_t comma = row.find(',');
    if (comma == std::string_view::npos || row.find(',', comma + 1) != std::string_view::npos) return false;
    first = text::trim(row.substr(0, comma));
    second = text::trim(row.substr(comma + 1));
    return true;
}

std::size_t field_count(std::string_view row) {
    std::size_t n = 1;
    for (char c : row) n += c == ',' ? 1 : 0;
    return n;
}

// A number as the file wrote it, unless that text is too long for a message.
std::string shown(std::string_view written, double value) {
    return written.size() <= 32 ? std::string(written) : text::format_number(value);
}

}  // namespace

RoadProfile parse_road_csv(const std::string& text, const std::string& source_name) {
    RoadProfile road;
    bool have_header = false;
    std::string_view previous_text;  // the previous distance as written, for messages
    std::size_t previous_line = 0;
    text::LineReader lines(text);
    std::string_view line;
    std::size_t number = 0;
    while (lines.next(line, number)) {
        const std::string at = source_name + ":" + std::to_string(number);
        const std::string_view row = text::trim(line);
        if (row.empty() || row.front() == '#') continue;
        std::string_view field[2];
        const bool two = split_two(row, field[0], field[1]);
        if (!have_header) {
            if (!two || field[0] != kColumn[0] || field[1] != kColumn[1])
                throw InputError(at + ": expected header '" + kHeader + "', got " + text::quote(row));
            have_header = true;
            continue;
        }
        if (!two)
            throw InputError(at + ": expected 2 fields (" + kHeader + "), got " +
                             std::to_string(field_count(row)) + " in " + text::quote(row));
        double value[2] = {0.0, 0.0};
        for (int c = 0; c < 2; ++c) {
            if (const char* problem = text::parse_number(field[c], value[c]))
                throw InputError(at + ", column " + std::to_string(c + 1) + " (" + kColumn[c] +
                                 "): " + text::quote(field[c]) + " " + problem);
        }
        if (!road.distance_m.empty() && !(value[0] > road.distance_m.back()))
            throw InputError(at + ", column 1 (distance_m): " + text::quote(field[0]) +
                             " is not greater than the previous distance " +
                             shown(previous_text, road.distance_m.back()) + " on line " +
                             std::to_string(previous_line));
        road.distance_m.push_back(value[0]);
        road.elevation_m.push_back(value[1]);
        previous_text = field[0];
        previous_line = number;
    }
    if (!have_header)
        throw InputError(source_name + ": no header '" + std::string(kHeader) +
                         "' (the file is empty or only comments)");
    if (road.distance_m.size() < 2)
        throw InputError(source_name + ": a profile needs at least two samples, got " +
                         std::to_string(road.distance_m.size()));
    return road;
}

RoadProfile read_road_csv(const std::string& path) {
    return parse_road_csv(text::read_file(path), path);
}

}  // namespace halftruck::host

namespace halftruck::host {

void write_road_csv(const std::string& path, const RoadProfile& profile, const std::string& comment) {
    OutputFile out(path);
    std::size_t start = 0;
    while (start <= comment.size() && !comment.empty()) {
        const auto end = comment.find('\n', start);
        // Each line of the comment stays one comment line: a carriage return in
        // a file name would end it for other readers (text::printable_line).
        out.print("# %s\n", text::printable_line(comment.substr(start, end - start)).c_str());
        if (end == std::string::npos) break;
        start = end + 1;
    }
    out.print("distance_m,elevation_m\n");
    for (std::size_t i = 0; i < profile.distance_m.size(); ++i)
        out.print("%s,%s\n", text::format_number(profile.distance_m[i]).c_str(),
                  text::format_number(profile.elevation_m[i]).c_str());
    out.close();
}

}  // namespace halftruck::host
