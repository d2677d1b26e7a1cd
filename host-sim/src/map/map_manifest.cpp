#include "map/map_manifest.hpp"

#include <cmath>
#include <filesystem>
#include <map>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {

namespace {

std::vector<std::string> cells_of(std::string_view line) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        cells.emplace_back(text::trim(line.substr(start, comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return cells;
}

}  // namespace

std::vector<ManifestRow> read_manifest(const std::string& path) {
    namespace fs = std::filesystem;
    const std::string text = text::read_file(path);
    const fs::path dir = fs::path(path).parent_path();
    const auto where = [&](std::size_t line) { return text::quote(path) + " line " + std::to_string(line); };
    text::LineReader lines(text);
    std::string_view line;
    std::size_t number = 0;
    int route_col = -1, params_col = -1, metric_col = -1, limit_col = -1;
    std::size_t columns = 0;
    std::vector<ManifestRow> rows;
    std::map<std::string, std::size_t> stems;  // stem -> line
    while (lines.next(line, number)) {
        const std::string_view t = text::trim(line);
        if (t.empty() || t[0] == '#') continue;
        const std::vector<std::string> cells = cells_of(t);
        if (route_col < 0) {
            columns = cells.size();
            for (std::size_t i = 0; i < cells.size(); ++i) {
                if (cells[i] == "route" && route_col < 0)
                    route_col = static_cast<int>(i);
                else if (cells[i] == "params" && params_col < 0)
                    params_col = static_cast<int>(i);
                else if (cells[i] == "metric" && metric_col < 0)
                    metric_col = static_cast<int>(i);
                else if (cells[i] == "limit_mps2" && limit_col < 0)
                    limit_col = static_cast<int>(i);
                else
                    throw InputError(where(number) + ": column " + text::quote(cells[i]) +
                                     ": expected the header 'route,params' (params optional; metric and "
                                     "limit_mps2 optional)");
            }
            if (route_col < 0)
                throw InputError(where(number) + ": no 'route' column (expected the header 'route,params')");
            continue;
        }
        if (cells.size() != columns)
            throw InputError(where(number) + ": " + std::to_string(cells.size()) + " cells, the header has " +
                             std::to_string(columns));
        ManifestRow row;
        row.line = number;
        const std::string& route = cells[static_cast<std::size_t>(route_col)];
        if (route.empty()) throw InputError(where(number) + ": the route is empty");
        row.route = fs::path(route).is_absolute() ? route : (dir / route).string();
        std::error_code error;
        if (!fs::is_regular_file(row.route, error))
            throw InputError(where(number) + ": route file " + text::quote(row.route) + " does not exist");
        if (params_col >= 0 && !cells[static_cast<std::size_t>(params_col)].empty()) {
            const std::string& params = cells[static_cast<std::size_t>(params_col)];
            row.params = fs::path(params).is_absolute() ? params : (dir / params).string();
            if (!fs::is_regular_file(row.params, error))
                throw InputError(where(number) + ": params file " + text::quote(row.params) +
                                 " does not exist");
        }
        if (metric_col >= 0) {
            row.metric = cells[static_cast<std::size_t>(metric_col)];
            if (!row.metric.empty() && row.metric != "rcl" && row.metric != "iso2631")
                throw InputError(where(number) + ": metric " + text::quote(row.metric) +
                                 ": expected 'rcl' or 'iso2631' (or empty: the command's --metric)");
        }
        if (limit_col >= 0 && !cells[static_cast<std::size_t>(limit_col)].empty()) {
            const std::string& cell = cells[static_cast<std::size_t>(limit_col)];
            double a = 0.0;
            if (text::parse_number(cell, a) || !std::isfinite(a) || !(a > 0.0) || a > 100.0)
                throw InputError(where(number) + ": limit_mps2 " + text::quote(cell) +
                                 ": expected an MTVV limit above 0 and at most 100 m/s^2");
            if (row.metric == "rcl")
                throw InputError(where(number) + ": limit_mps2 " + text::quote(cell) +
                                 " on a row whose metric is rcl: it is the limit of iso2631");
            row.limit_mps2 = a;
        }
        row.stem = fs::path(row.route).stem().string();
        const auto [it, fresh] = stems.emplace(row.stem, number);
        if (!fresh)
            throw InputError(where(number) + ": route " + text::quote(route) + " has the stem " +
                             text::quote(row.stem) + " of line " + std::to_string(it->second) +
                             ": their results would have the same name");
        rows.push_back(row);
    }
    if (route_col < 0)
        throw InputError(text::quote(path) + ": empty manifest (expected the header 'route,params')");
    if (rows.empty()) throw InputError(text::quote(path) + ": no route in the manifest");
    return rows;
}

}  // namespace halftruck::host
