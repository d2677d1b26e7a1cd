// The comfort-limit segments that `halftruck map --csv` writes (from_m, to_m,
// limit_kmh, status, ...), read back to be set beside another view of the
// route (the IRI of `road iri --limits`).
#pragma once

#include <string>
#include <vector>

namespace halftruck::host {

struct LimitSegment {
    double from_m = 0.0, to_m = 0.0;
    double limit_kmh = 0.0;  // the lowest payload's
};

// InputError naming the file and line for a header that does not start
// "from_m,to_m,limit_kmh", a row without those three numbers, segments that
// are not in order and positive length, or no segment at all.
std::vector<LimitSegment> read_limit_segments(const std::string& path);
std::vector<LimitSegment> parse_limit_segments(const std::string& text, const std::string& source);

// The lowest limit of the segments overlapping [from_m, to_m]; NaN when none does.
double lowest_limit_kmh(const std::vector<LimitSegment>& segments, double from_m, double to_m);

}  // namespace halftruck::host
