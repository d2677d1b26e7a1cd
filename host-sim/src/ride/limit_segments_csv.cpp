#include "ride/limit_segments_csv.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {

std::vector<LimitSegment> parse_limit_segments(const std::string& text, const std::string& source) {
    text::LineReader reader(text);
    std::string_view line;
    std::size_t number = 0;
    bool header = false;
    std::vector<LimitSegment> out;
    while (reader.next(line, number)) {
        const std::string_view t = text::trim(line);
        if (t.empty() || t.front() == '#') continue;
        const std::string at = source + ":" + std::to_string(number) + ": ";
        if (!header) {
            if (t.rfind("from_m,to_m,limit_kmh", 0) != 0)
                throw InputError(
                    at + "expected the header of 'halftruck map --csv' (from_m,to_m,limit_kmh,...), got " +
                    text::quote(t));
            header = true;
            continue;
        }
        double v[3] = {};
        std::string_view rest = t;
        for (int i = 0; i < 3; ++i) {
            const std::size_t comma = rest.find(',');
            const std::string_view field = text::trim(rest.substr(0, comma));
            static const char* const kNames[] = {"from_m", "to_m", "limit_kmh"};
            if (const char* problem = text::parse_number(field, v[i]))
                throw InputError(at + kNames[i] + " " + text::quote(field) + " " + problem);
            if (comma == std::string_view::npos && i < 2)
                throw InputError(at + "a row needs from_m, to_m and limit_kmh, got " + text::quote(t));
            rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
        }
        if (!(v[1] > v[0]) || (!out.empty() && v[0] < out.back().to_m - 1e-6))
            throw InputError(at + "segment " + text::format_number(v[0]) + " to " +
                             text::format_number(v[1]) +
                             " m is not after the one before and of positive length");
        if (!(v[2] >= 0.0 && v[2] <= 1000.0))
            throw InputError(at + "limit_kmh " + text::format_number(v[2]) +
                             " is not a speed from 0 to 1000 km/h");
        out.push_back({v[0], v[1], v[2]});
    }
    if (out.empty())
        throw InputError(source + ": no comfort-limit segment (is it the CSV of 'halftruck map --csv'?)");
    return out;
}

std::vector<LimitSegment> read_limit_segments(const std::string& path) {
    return parse_limit_segments(text::read_file(path), path);
}

double lowest_limit_kmh(const std::vector<LimitSegment>& segments, double from_m, double to_m) {
    double low = std::numeric_limits<double>::quiet_NaN();
    for (const LimitSegment& s : segments)
        if (s.to_m > from_m && s.from_m < to_m)
            low = std::isnan(low) ? s.limit_kmh : std::min(low, s.limit_kmh);
    return low;
}

}  // namespace halftruck::host
