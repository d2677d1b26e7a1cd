#include "road/profile_text.hpp"

#include <cmath>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "io/length_units.hpp"

namespace halftruck::host {

namespace {

constexpr std::size_t kMaxColumns = 1000;
constexpr double kMaxValue = 1e5;  // m; beyond this a value is no road's

std::vector<std::string_view> split(std::string_view line, char separator) {
    std::vector<std::string_view> out;
    if (separator != ' ') {
        std::size_t start = 0;
        for (std::size_t i = 0; i <= line.size(); ++i)
            if (i == line.size() || line[i] == separator) {
                out.push_back(text::trim(line.substr(start, i - start)));
                start = i + 1;
            }
        return out;
    }
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// "Left (mm)", "Left [mm]" or "left_mm": the name and the unit.
bool name_and_unit(std::string_view column, std::string& name, std::string& unit) {
    column = text::trim(column);
    if (!column.empty() && (column.back() == ')' || column.back() == ']')) {
        const char open = column.back() == ')' ? '(' : '[';
        const std::size_t at = column.rfind(open);
        if (at == std::string_view::npos) return false;
        name = std::string(text::trim(column.substr(0, at)));
        unit = std::string(text::trim(column.substr(at + 1, column.size() - at - 2)));
        return !name.empty() && !unit.empty();
    }
    const std::size_t underscore = column.rfind('_');
    if (underscore == std::string_view::npos || underscore == 0) return false;
    name = std::string(column.substr(0, underscore));
    unit = std::string(column.substr(underscore + 1));
    return !unit.empty();
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return s;
}

}  // namespace

ProfileText parse_profile_text(const std::string& bytes, const std::string& source) {
    ProfileText f;
    f.source_name = source;
    text::LineReader reader(bytes);
    std::string_view line;
    std::size_t number = 0;
    char separator = ' ';
    std::vector<double> scale;
    std::size_t columns = 0;
    while (reader.next(line, number)) {
        const std::string_view t = text::trim(line);
        if (t.empty() || t.front() == '#') continue;
        const std::string at = source + ":" + std::to_string(number) + ": ";
        if (!columns) {
            separator = t.find(',') != std::string_view::npos    ? ','
                        : t.find('\t') != std::string_view::npos ? '\t'
                                                                 : ' ';
            const std::vector<std::string_view> names = split(t, separator);
            if (names.size() < 2 || names.size() > kMaxColumns)
                throw InputError(at +
                                 "expected a header of a distance column and 1 to 999 profile columns, got " +
                                 text::quote(t));
            for (std::size_t c = 0; c < names.size(); ++c) {
                std::string name, unit;
                if (!name_and_unit(names[c], name, unit))
                    throw InputError(
                        at + "column " + std::to_string(c + 1) + " " + text::quote(names[c]) +
                        ": expected a name with its unit, as 'Left (mm)', 'Left [mm]' or 'left_mm'");
                const auto s = metres_per_unit(unit);
                if (!s)
                    throw InputError(at + "column " + std::to_string(c + 1) + " " + text::quote(names[c]) +
                                     ": unknown unit " + text::quote(unit) + " (" + known_length_units() +
                                     ")");
                scale.push_back(*s);
                if (c == 0) {
                    f.distance_unit = unit;
                } else {
                    f.names.push_back(name);
                    f.units.push_back(unit);
                }
            }
            columns = names.size();
            f.elevation_m.assign(columns - 1, {});
            continue;
        }
        const std::vector<std::string_view> values = split(t, separator);
        if (values.size() != columns)
            throw InputError(at + std::to_string(values.size()) + " values, the header has " +
                             std::to_string(columns) + " columns");
        for (std::size_t c = 0; c < columns; ++c) {
            double v = 0.0;
            const std::string column = c == 0 ? "distance" : f.names[c - 1];
            if (const char* problem = text::parse_number(values[c], v))
                throw InputError(at + "column " + std::to_string(c + 1) + " (" + column +
                                 "): " + text::quote(values[c]) + " " + problem);
            const double metres = v * scale[c];
            if (!(std::fabs(metres) <= (c == 0 ? 1e9 : kMaxValue)))
                throw InputError(at + "column " + std::to_string(c + 1) + " (" + column + "): " +
                                 text::quote(values[c]) + " is beyond " + (c == 0 ? "1e6 km" : "+-100 km"));
            if (c == 0) {
                if (!f.distance_m.empty() && !(metres > f.distance_m.back()))
                    throw InputError(at + "distance " + text::quote(values[c]) +
                                     " does not increase from the row before");
                f.distance_m.push_back(metres);
            } else {
                f.elevation_m[c - 1].push_back(metres);
            }
        }
    }
    if (!columns) throw InputError(source + ": no header (the file is empty or only comments)");
    if (f.distance_m.size() < 2)
        throw InputError(source + ": a profile needs at least two rows, got " +
                         std::to_string(f.distance_m.size()));
    return f;
}

ProfileText read_profile_text(const std::string& path) {
    return parse_profile_text(text::read_file(path), path);
}

RoadProfile profile_text_channel(const ProfileText& f, const std::optional<std::string>& channel,
                                 std::size_t* index) {
    const std::size_t n = f.names.size();
    std::string list;
    for (std::size_t c = 0; c < n; ++c) list += (c ? ", " : "") + std::to_string(c + 1) + " " + f.names[c];
    std::size_t pick = n;
    if (!channel) {
        if (n != 1)
            throw InputError(f.source_name + " has " + std::to_string(n) + " profile columns (" + list +
                             "): pick one with --channel NAME|N");
        pick = 0;
    } else {
        for (std::size_t c = 0; c < n && pick == n; ++c)
            if (lower(f.names[c]) == lower(*channel)) pick = c;
        double v = 0.0;
        if (pick == n && !text::parse_number(*channel, v) && v == std::floor(v) && v >= 1.0 &&
            v <= static_cast<double>(n))
            pick = static_cast<std::size_t>(v) - 1;
        if (pick == n)
            throw InputError(f.source_name + ": --channel " + text::quote(*channel) +
                             " is none of its columns (" + list + ")");
    }
    if (index) *index = pick;
    return RoadProfile{f.distance_m, f.elevation_m[pick]};
}

}  // namespace halftruck::host
