// `halftruck map`: the comfort-limit map of a route (docs/map.md), of every
// route of a manifest, or the check of a map image against its route.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "cli/input_error.hpp"
#include "cli/run_options.hpp"
#include "halftruck/model/param_check.hpp"
#include "io/input_text.hpp"
#include "io/json_object.hpp"
#include "io/output_file.hpp"
#include "io/param_file.hpp"
#include "io/utf8_text.hpp"
#include "io/whole_file.hpp"
#include "map/map_builder.hpp"
#include "map/map_image.hpp"
#include "map/map_manifest.hpp"
#include "map/route_c_array.hpp"
#include "plot/gnuplot_plot.hpp"
#include "plot/map_plot.hpp"
#include "road/road_file.hpp"
#include "road/route_table.hpp"

namespace halftruck::host {

namespace {

std::vector<OptionSpec> map_options() {
    std::vector<OptionSpec> table = {
        {"route-file", true, false, "ROUTE", "the route: a .csv profile or an OpenCRG .crg"},
        {"manifest", true, false, "FILE.csv", "map every route of a manifest (columns route,params)"},
        {"out", true, false, "DIR", "with --manifest: the directory for each route's STEM.json and STEM.bin"},
        {"check-image", true, false, "IMG", "check a map image against --route-file and print its header"},
        {"model", true, false, "linear|nonlinear", "model variant (default nonlinear, the paper's model)"},
        {"feature", true, true, "NAME=on|off",
         "switch one non-linear feature: large_angle, spring, damper, bump_stop, tire_liftoff"},
        {"truck", true, false, "paper|damped", "built-in truck data (default paper: the paper's Table 2)"},
        {"params", true, true, "FILE",
         "a payload's parameter file over the truck's data; repeat for several payloads"},
        {"masses-kg", true, false, "M1,M2,..",
         "payloads by sprung mass (pitch inertia scaled with the mass), strictly increasing"},
        {"cell-m", true, false, "S", "the map's cell spacing along the route, m (default 5)"},
        {"threads", true, false, "N", "threads searching windows (default: the machine's cores)"},
        {"scalar-search", false, false, "",
         "each window's speeds one at a time, the core's own search (the reference; the same map)"},
        {"json", false, false, "", "print one JSON object"},
        {"csv", true, false, "FILE.csv", "write one row per segment"},
        {"windows", true, false, "FILE.csv", "write every window's search result"},
        {"plot", true, false, "FILE.png|.svg",
         "plot the limit along the route under the profile (gnuplot; PNG or SVG by the name)"},
        {"image", true, false, "FILE.bin", "write the flash image"},
        {"c-array", true, false, "FILE.c", "write the flash image as a C array"},
        {"c-name", true, false, "NAME", "the C array's name (default comfort_limit_map)"},
        {"route-c-array", true, false, "FILE.c", "write the route table the map was built for as C arrays"},
        {"route-c-name", true, false, "NAME", "the route's C names' stem (default route_table)"},
    };
    for (auto& o : metric_options()) table.push_back(o);
    for (auto& o : road_file_option_specs()) table.push_back(o);
    table.push_back({"route-spacing-m", true, false, "S",
                     "spacing of the route table for an unevenly spaced profile, m (default 0.05)"});
    table.push_back({"help", false, false, "", "show this help"});
    return table;
}

VehicleParams base_truck(const ParsedOptions& options) {
    if (const auto truck = options.value("truck")) {
        if (*truck == "damped") return damped_example_truck();
        if (*truck != "paper")
            throw InputError("map: --truck " + text::quote(*truck) + ": expected 'paper' or 'damped'");
    }
    return paper_truck();
}

std::vector<double> parse_masses(const std::string& list) {
    std::vector<double> masses;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = list.find(',', start);
        const std::string item = list.substr(start, comma == std::string::npos ? comma : comma - start);
        double m = 0.0;
        if (text::parse_number(text::trim(item), m) || !(m > 0.0) || m > 1e7)
            throw InputError("map: --masses-kg " + text::quote(list) + ": " + text::quote(item) +
                             " is not a mass in kg (expected e.g. 7000,9000,12000)");
        masses.push_back(m);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return masses;
}

// The payloads: each --params file over the truck, or each --masses-kg over
// the truck (and one --params), the pitch inertia scaled with the mass (the
// load's radius of gyration taken as the body's); or the truck alone.
std::vector<VehicleParams> payloads_from(const ParsedOptions& options, const std::string& row_params) {
    const VehicleParams truck = base_truck(options);
    std::vector<std::string> files = options.values("params");
    if (!row_params.empty()) files = {row_params};
    const auto masses = options.value("masses-kg");
    if (masses && files.size() > 1)
        throw InputError("map: give either several --params files or --masses-kg over one, not both");
    std::vector<VehicleParams> payloads;
    for (const std::string& f : files) payloads.push_back(read_param_file(f, truck));
    if (payloads.empty()) payloads.push_back(truck);
    if (masses) {
        const VehicleParams base = payloads.front();
        payloads.clear();
        for (double m : parse_masses(*masses)) {
            VehicleParams p = base;
            p.sprung_mass_kg = m;
            p.pitch_inertia_kgm2 = base.pitch_inertia_kgm2 * m / base.sprung_mass_kg;
            const ParamCheck check = check_params(p);
            if (!check.ok())
                throw InputError("map: --masses-kg " + text::format_number(m) + ": parameter '" + check.key +
                                 "' = " + text::format_number(check.value) + ": " + param_problem(check));
            payloads.push_back(p);
        }
    }
    return payloads;
}

struct MapRoute {
    RoadFile road;
    RouteTable table;
};

MapRoute read_route(const std::string& path, const ParsedOptions& options) {
    RoadFile road = read_road_file(path, road_file_options_from(options));
    const double spacing = positive_or(options, "route-spacing-m", 0.05);
    RouteTable table = RouteTable::from_profile(road.profile, path, spacing);
    return {std::move(road), std::move(table)};
}

// The metric and threshold of --metric and --limit-mps2, or of a manifest row's
// own metric and limit_mps2 cells (over the options').
void apply_metric(const ParsedOptions& options, const ManifestRow* row, MonitorCalibration& cal) {
    RideRunConfig metric;
    metric_from(options, metric);
    if (row != nullptr && !row->metric.empty()) {
        metric.metric = row->metric == "iso2631" ? ComfortMetric::iso2631 : ComfortMetric::rcl;
        if (metric.metric == ComfortMetric::rcl) metric.limit_mps2 = kIsoComfortLimitMps2;
    }
    if (row != nullptr && row->limit_mps2 > 0.0) metric.limit_mps2 = row->limit_mps2;
    cal.metric = metric.metric;
    cal.limit_mps2 = metric.limit_mps2;
}

MapBuildConfig build_config(const ParsedOptions& options, const std::string& row_params,
                            const ManifestRow* row = nullptr) {
    MapBuildConfig c;
    c.features = features_from(options);
    c.payloads = payloads_from(options, row_params);
    apply_metric(options, row, c.calibration);
    if (const auto cell = options.number("cell-m")) {
        if (!(*cell >= 0.01 && *cell <= 1000.0))
            throw InputError("map: --cell-m " + *options.value("cell-m") + ": expected 0.01 to 1000 m");
        c.cell_mm = static_cast<std::uint32_t>(std::lround(*cell * 1000.0));
    }
    c.threads = threads_from(options);
    c.lanes = !options.has("scalar-search");
    return c;
}

std::string hex32(std::uint32_t v) {
    char s[16];
    std::snprintf(s, sizeof s, "0x%08" PRIx32, v);
    return s;
}

double rounded(double v, double per) {
    return std::round(v * per) / per;
}

JsonObject map_json(const RouteMap& map, const MapRoute& r, std::size_t image_bytes) {
    const CompactRoute& route = r.table.route();
    JsonObject o;
    o.add("route", r.road.description);
    o.add("route_checksum", hex32(route_checksum(route)));
    o.add("route_begin_m", route.begin_m);
    o.add("route_length_m", route.end_m() - route.begin_m);
    o.add("route_spacing_m", route.spacing_m);
    o.add("route_samples", static_cast<std::uint64_t>(route.count));
    o.add("cell_m", map.cell_mm * 1e-3);
    o.add("cells", static_cast<std::uint64_t>(map.payloads.front().cells.size()));
    o.add("window_length_m", map.window_length_m);
    o.add("window_hop_m", map.window_hop_m);
    o.add("windows", static_cast<std::uint64_t>(map.payloads.front().windows.size()));
    o.add("metric", comfort_metric_name(map.metric));
    if (map.metric == ComfortMetric::iso2631)
        o.add("limit_mps2", map.threshold);
    else
        o.add("limit_db", map.threshold);
    o.add("steps", map.steps);
    o.add("image_bytes", static_cast<std::uint64_t>(image_bytes));
    std::vector<JsonObject> payloads;
    for (const PayloadMap& p : map.payloads) {
        JsonObject j;
        j.add("sprung_mass_kg", p.params.sprung_mass_kg);
        j.add("pitch_inertia_kgm2", p.params.pitch_inertia_kgm2);
        payloads.push_back(j);
    }
    o.add("payloads", payloads);
    std::vector<JsonObject> segments;
    for (const MapSegment& s : map_segments(map, route)) {
        std::size_t low = 0;
        for (std::size_t p = 1; p < s.limits.size(); ++p)
            if (s.limits[p].limit_dkmh < s.limits[low].limit_dkmh) low = p;
        JsonObject j;
        j.add("from_m", rounded(s.from_m, 1e6)).add("to_m", rounded(s.to_m, 1e6));
        j.add("limit_kmh", rounded(s.limits[low].limit_kmh(), 10.0));
        j.add("status", cell_status_name(s.limits[low].status));
        if (s.limits.size() > 1) {
            std::vector<double> limits;
            std::vector<JsonObject> by_payload;
            for (const CellLimit& l : s.limits) {
                limits.push_back(rounded(l.limit_kmh(), 10.0));
                JsonObject b;
                b.add("limit_kmh", rounded(l.limit_kmh(), 10.0)).add("status", cell_status_name(l.status));
                by_payload.push_back(b);
            }
            j.add("limits_kmh", limits);
            j.add("by_payload", by_payload);
        }
        segments.push_back(j);
    }
    o.add("segments", segments);
    return o;
}

// The measure the limits were searched by, as a column name and its value.
const char* threshold_column(const RouteMap& map) {
    return map.metric == ComfortMetric::iso2631 ? "limit_mps2" : "limit_db";
}

void write_segments_csv(const RouteMap& map, const CompactRoute& route, OutputFile& out) {
    out.print("from_m,to_m,limit_kmh,status");
    if (map.payloads.size() > 1)
        for (std::size_t p = 1; p <= map.payloads.size(); ++p) out.print(",limit_kmh_%zu,status_%zu", p, p);
    out.print(",metric,%s\n", threshold_column(map));
    for (const MapSegment& s : map_segments(map, route)) {
        std::size_t low = 0;
        for (std::size_t p = 1; p < s.limits.size(); ++p)
            if (s.limits[p].limit_dkmh < s.limits[low].limit_dkmh) low = p;
        out.print("%.6f,%.6f,%.1f,%s", s.from_m, s.to_m, s.limits[low].limit_kmh(),
                  cell_status_name(s.limits[low].status));
        if (s.limits.size() > 1)
            for (const CellLimit& l : s.limits)
                out.print(",%.1f,%s", l.limit_kmh(), cell_status_name(l.status));
        out.print(",%s,%g\n", comfort_metric_name(map.metric), map.threshold);
    }
    out.close();
}

void write_windows_csv(const RouteMap& map, OutputFile& out) {
    out.print("payload,window,start_m,to_m,level,status,limit_kmh,apply_from_m,apply_to_m,steps\n");
    for (std::size_t p = 0; p < map.payloads.size(); ++p)
        for (std::size_t k = 0; k < map.payloads[p].windows.size(); ++k) {
            const WindowLimit& w = map.payloads[p].windows[k];
            out.print("%zu,%zu,%.6f,%.6f,%d,%s,%.4f,%.6f,%.6f,%" PRIu64 "\n", p + 1, k, w.start_m,
                      map.window_to_m[k], w.level ? 1 : 0, limit_status_name(w.status), w.limit_kmh,
                      w.apply_from_m, w.apply_to_m, w.steps);
        }
    out.close();
}

void print_text(const RouteMap& map, const MapRoute& r, std::size_t image_bytes, unsigned threads) {
    const CompactRoute& route = r.table.route();
    const double km = (route.end_m() - route.begin_m) / 1000.0;
    std::printf("route      %s\n", r.road.description.c_str());
    std::printf("           %zu samples at %g m from %g m, %g m long; checksum %s\n", route.count,
                route.spacing_m, route.begin_m, km * 1000.0, hex32(route_checksum(route)).c_str());
    if (map.metric == ComfortMetric::iso2631)
        std::printf("metric     iso2631: ISO 2631-1 MTVV at most %g m/s^2\n", map.threshold);
    else
        std::printf("metric     rcl: peak RCL at most %g dB\n", map.threshold);
    std::printf("windows    %zu of %g m every %g m, %llu model steps, %.2f s on %u threads\n",
                map.payloads.front().windows.size(), map.window_length_m, map.window_hop_m,
                static_cast<unsigned long long>(map.steps), map.elapsed_s, threads);
    for (std::size_t p = 0; p < map.payloads.size(); ++p)
        std::printf("payload %zu  %g kg, pitch inertia %g kg m^2\n", p + 1,
                    map.payloads[p].params.sprung_mass_kg, map.payloads[p].params.pitch_inertia_kgm2);
    std::printf("image      %zu bytes: %zu cells of %g m, %.0f bytes per km per payload\n", image_bytes,
                map.payloads.front().cells.size(), map.cell_mm * 1e-3,
                km > 0.0 ? 2.0 * static_cast<double>(map.payloads.front().cells.size()) / km : 0.0);
    std::printf("segments   from_m      to_m  limit_kmh  status\n");
    for (const MapSegment& s : map_segments(map, route)) {
        std::printf("         %8.1f  %8.1f", s.from_m, s.to_m);
        for (const CellLimit& l : s.limits)
            std::printf("  %9.1f  %-11s", l.limit_kmh(), cell_status_name(l.status));
        std::printf("\n");
    }
}

int check_image(const ParsedOptions& options, const std::string& image_path) {
    const auto route_file = options.value("route-file");
    if (!route_file) throw InputError("map: --check-image needs --route-file ROUTE, the route it is for");
    const MapRoute r = read_route(*route_file, options);
    const std::vector<std::uint8_t> bytes = read_binary_file(image_path);
    ComfortLimitMap map;
    const MapStatus status = map.open(bytes.data(), bytes.size(), r.table.route());
    if (status != MapStatus::ok) {
        std::string detail;
        if (status == MapStatus::route_checksum_mismatch)
            detail = " (the image's " + hex32(map_detail::u32_at(bytes.data() + map_offset::route_checksum)) +
                     ", " + text::quote(*route_file) + "'s " + hex32(route_checksum(r.table.route())) + ")";
        throw InputError("map: " + text::quote(image_path) + ": " + describe(status) + detail);
    }
    const std::uint8_t* b = bytes.data();
    std::printf("image      %s: %zu bytes, format version %u, CRC-32 %s: ok\n", image_path.c_str(),
                bytes.size(), map_detail::u16_at(b + map_offset::version),
                hex32(map_detail::u32_at(b + bytes.size() - kMapCrcBytes)).c_str());
    std::printf("route      %s: checksum %s, %u samples at %g m from %g m, %g m long: matches\n",
                route_file->c_str(), hex32(map_detail::u32_at(b + map_offset::route_checksum)).c_str(),
                map_detail::u32_at(b + map_offset::route_samples), r.table.route().spacing_m,
                map.route_begin_m(), map.route_length_m());
    if (map.metric() == ComfortMetric::iso2631)
        std::printf("metric     iso2631: ISO 2631-1 MTVV at most %g m/s^2\n",
                    static_cast<double>(map.threshold()));
    else
        std::printf("metric     rcl: peak RCL at most %g dB%s\n", static_cast<double>(map.threshold()),
                    map_detail::u16_at(b + map_offset::version) == kMapVersionWithoutMetric
                        ? " (format version 1: always the RCL at 113 dB)"
                        : "");
    std::printf("cells      %zu of %g m\n", map.cell_count(), map.cell_m());
    std::printf("windows    %g m every %g m\n", map_detail::u32_at(b + map_offset::window_length_mm) * 1e-3,
                map_detail::u32_at(b + map_offset::window_hop_mm) * 1e-3);
    for (std::size_t p = 0; p < map.payload_count(); ++p)
        std::printf("payload %zu  %g kg, pitch inertia %g kg m^2\n", p + 1,
                    static_cast<double>(map.payload_mass_kg(p)),
                    static_cast<double>(map.payload_pitch_inertia_kgm2(p)));
    return 0;
}

int map_manifest(const ParsedOptions& options, const std::string& manifest_path) {
    const auto out = options.value("out");
    if (!out) throw InputError("map: --manifest needs --out DIR for the results");
    for (const char* single :
         {"route-file", "json", "csv", "windows", "plot", "image", "c-array", "route-c-array", "params"})
        if (options.has(single))
            throw InputError(std::string("map: --") + single +
                             " is for one route; with --manifest each route's results go to --out");
    const std::vector<ManifestRow> rows = read_manifest(manifest_path);
    std::error_code error;
    std::filesystem::create_directories(*out, error);
    if (!std::filesystem::is_directory(*out, error))
        throw InputError("map: --out " + text::quote(*out) + ": cannot create the directory");
    for (const ManifestRow& row : rows) {
        const MapRoute r = read_route(row.route, options);
        const MapBuildConfig config = build_config(options, row.params, &row);
        const RouteMap map = build_route_map(r.table.route(), config);
        const std::vector<std::uint8_t> image = encode_map_image(map, r.table.route());
        const std::string base = (std::filesystem::path(*out) / row.stem).string();
        write_binary_file(base + ".bin", image);
        OutputFile json(base + ".json");
        json.print("%s\n", map_json(map, r, image.size()).str().c_str());
        json.close();
        std::printf("%s: %zu windows, %s, %.2f s -> %s.json, %s.bin (%zu bytes)\n", row.route.c_str(),
                    map.payloads.front().windows.size(), comfort_metric_name(map.metric), map.elapsed_s,
                    base.c_str(), base.c_str(), image.size());
    }
    return 0;
}

}  // namespace

int map_command(const std::vector<std::string>& args) {
    const auto table = map_options();
    const ParsedOptions options = parse_options("map", table, args);
    if (options.has("help")) {
        std::printf(
            "usage: halftruck map --route-file ROUTE [options]\n"
            "       halftruck map --manifest FILE.csv --out DIR [options]\n"
            "       halftruck map --check-image IMG --route-file ROUTE\n\n"
            "The comfort-limit map of a route: every look-ahead window of the monitor searched alone with "
            "the spec's full search (5 to 150 km/h by 1, bisection to 0.1), on all cores; docs/map.md.\n"
            "Each window is judged by --metric: the peak RCL at most 113 dB (rcl, the default), or ISO "
            "2631-1's MTVV (the largest 1 s running RMS of the Wk-weighted acceleration) at most "
            "--limit-mps2 A (iso2631; default 0.315 m/s^2). The image, JSON and CSV record which; a monitor "
            "calibrated for another refuses the map. A manifest may give a route its own metric and "
            "limit_mps2 (columns of those names).\n\n%s",
            options_help(table).c_str());
        return 0;
    }
    if (const auto image = options.value("check-image")) return check_image(options, *image);
    if (const auto manifest = options.value("manifest")) return map_manifest(options, *manifest);
    if (options.has("out")) throw InputError("map: --out DIR goes with --manifest");
    const auto route_file = options.value("route-file");
    if (!route_file)
        throw InputError("map: --route-file ROUTE is required (or --manifest, or --check-image)");
    const std::string c_name = options.value("c-name").value_or("comfort_limit_map");
    if (!is_c_identifier(c_name))
        throw InputError("map: --c-name " + text::quote(c_name) +
                         ": not a C identifier (letters, digits, _)");
    const std::string route_c_name = options.value("route-c-name").value_or("route_table");
    if (!is_c_identifier(route_c_name))
        throw InputError("map: --route-c-name " + text::quote(route_c_name) +
                         ": not a C identifier (letters, digits, _)");
    const MapRoute r = read_route(*route_file, options);
    const MapBuildConfig config = build_config(options, "");
    if (const auto plot = options.value("plot")) check_plot_target(*plot);
    // Every output file is created before the search, so a bad path fails before any work.
    std::optional<OutputFile> csv, windows, c_array;
    if (const auto path = options.value("csv")) csv.emplace(*path);
    if (const auto path = options.value("windows")) windows.emplace(*path);
    if (const auto path = options.value("c-array")) c_array.emplace(*path);
    std::optional<OutputFile> route_c;
    if (const auto path = options.value("route-c-array")) route_c.emplace(*path);
    if (const auto path = options.value("image")) check_writable(*path);

    const RouteMap map = build_route_map(r.table.route(), config);
    const std::vector<std::uint8_t> image = encode_map_image(map, r.table.route());
    if (csv) write_segments_csv(map, r.table.route(), *csv);
    if (windows) write_windows_csv(map, *windows);
    if (c_array) {
        c_array->print("%s", map_c_array(image, c_name, *route_file).c_str());
        c_array->close();
    }
    if (route_c) {
        route_c->print("%s", route_c_array(r.table.route(), route_c_name, *route_file).c_str());
        route_c->close();
    }
    if (const auto path = options.value("image")) write_binary_file(*path, image);
    if (const auto plot = options.value("plot")) write_map_plot(map, r.table.route(), *route_file, *plot);
    if (options.has("json")) {
        std::printf("%s\n", map_json(map, r, image.size()).str().c_str());
        return 0;
    }
    print_text(map, r, image.size(), config.threads);
    for (const char* o : {"csv", "windows", "plot", "image", "c-array", "route-c-array"})
        if (const auto path = options.value(o))
            std::printf("wrote %s\n", text::printable_line(*path).c_str());
    return 0;
}

}  // namespace halftruck::host
