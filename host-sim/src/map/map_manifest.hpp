// A fleet's manifest for `halftruck map --manifest`: a CSV with a header line
// naming the columns `route` (required) and `params` (optional; an empty cell
// is the --truck default), and optionally `metric` (rcl or iso2631) and
// `limit_mps2` (the MTVV limit of iso2631; empty cells: the command's
// --metric and --limit-mps2), one route a line. Paths relative to the manifest's
// directory. Blank lines and lines starting with '#' are skipped; no quoting
// (a path with a comma cannot be given).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace halftruck::host {

struct ManifestRow {
    std::size_t line = 0;
    std::string route;        // resolved against the manifest's directory
    std::string params;       // empty: the --truck default
    std::string stem;         // the route file's name without its ending: names the results
    std::string metric;       // "rcl", "iso2631", or empty: the command's --metric
    double limit_mps2 = 0.0;  // > 0: the row's MTVV limit (its metric iso2631); 0: the command's
};

// InputError naming the manifest and the line for: a missing route column, an
// unknown column, a row with the wrong number of cells, an empty route, a route
// or params file that does not exist, two routes with the same stem, no rows;
// a metric that is not rcl or iso2631, a limit_mps2 that is not a number above
// 0 and at most 100, or one on a row whose metric is rcl.
std::vector<ManifestRow> read_manifest(const std::string& path);

}  // namespace halftruck::host
