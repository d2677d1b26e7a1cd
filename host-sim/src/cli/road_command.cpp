// `halftruck road info|export|iso8608`: look into road files, turn them into
// profiles, and make standard random roads.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "cli/input_error.hpp"
#include "cli/run_options.hpp"
#include "io/input_text.hpp"
#include "io/json_object.hpp"
#include "io/output_file.hpp"
#include "io/utf8_text.hpp"
#include "plot/gnuplot_plot.hpp"
#include "plot/iri_plot.hpp"
#include "ride/limit_segments_csv.hpp"
#include "road/erd_profile.hpp"
#include "road/iri.hpp"
#include "road/iso8608_road.hpp"
#include "road/opencrg/opencrg_reader.hpp"
#include "road/profile_text.hpp"
#include "road/road_file.hpp"
#include "road/route_compose.hpp"

namespace halftruck::host {

namespace {

struct ElevationStats {
    double min = 0.0, max = 0.0, mean = 0.0, rms = 0.0;
    std::size_t count = 0;
};

// Two passes: the mean first, then the mean square about it. The one-pass
// mean of squares minus the squared mean cancels a 0.2 mm texture at 2 500 m.
ElevationStats stats_of(const std::vector<double>& values) {
    ElevationStats s;
    double sum = 0.0;
    for (double v : values) {
        if (std::isnan(v)) continue;
        s.min = s.count ? std::min(s.min, v) : v;
        s.max = s.count ? std::max(s.max, v) : v;
        sum += v;
        ++s.count;
    }
    if (s.count) {
        s.mean = sum / static_cast<double>(s.count);
        double sum_sq = 0.0;
        for (double v : values)
            if (!std::isnan(v)) sum_sq += (v - s.mean) * (v - s.mean);
        s.rms = std::sqrt(sum_sq / static_cast<double>(s.count));
    }
    return s;
}

JsonObject stats_json(const ElevationStats& s) {
    JsonObject o;
    o.add("min_m", s.min).add("max_m", s.max).add("mean_m", s.mean).add("std_m", s.rms);
    return o;
}

std::string file_argument(const std::vector<std::string>& args, const char* command) {
    if (args.empty() || args.front().rfind("--", 0) == 0)
        throw InputError(std::string("road ") + command + ": give the road FILE first (see 'halftruck road " +
                         command + " --help')");
    return args.front();
}

// The IRI of a profile for `road info`: the figure, or why there is none.
struct IriLine {
    std::optional<double> iri_m_per_km;
    std::string note;  // where it was taken, or why it is not computed
};

IriLine iri_line(const RoadProfile& p, const std::string& source, const std::string& where) {
    try {
        const IriResult r = road_iri(p, source);
        return {r.iri_m_per_km,
                where + (r.resampled ? ", resampled at " + text::format_label(r.spacing_m) + " m" : "")};
    } catch (const InputError& e) {
        const std::string what = e.what();
        const std::string prefix = source + ": ";
        return {std::nullopt,
                "not computed: " + (what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what)};
    }
}

void add_iri(JsonObject& report, const IriLine& iri) {
    if (iri.iri_m_per_km)
        report.add("iri_m_per_km", *iri.iri_m_per_km);
    else
        report.add_null("iri_m_per_km");
    report.add("iri_note", iri.note);
}

std::string iri_text(const IriLine& iri) {
    char line[512];
    if (iri.iri_m_per_km)
        std::snprintf(line, sizeof line,
                      "IRI           %.3f m/km (%s; ASTM E1926, 80 km/h, 250 mm moving average)\n",
                      *iri.iri_m_per_km, text::printable_line(iri.note).c_str());
    else
        std::snprintf(line, sizeof line, "IRI           %s\n", text::printable_line(iri.note).c_str());
    return line;
}

// Each channel of a profilometer file (ERD or text export): its statistics and
// IRI, in the report and the text; then the chosen channel's IRI as the file's.
template <typename ProfileOf>
void add_channels(JsonObject& report, std::string& text, const std::string& path,
                  const std::vector<std::string>& names, const std::vector<std::string>& units,
                  std::size_t chosen, ProfileOf profile_of) {
    std::vector<JsonObject> channels;
    IriLine chosen_iri;
    char line[1024];
    for (std::size_t c = 0; c < names.size(); ++c) {
        const RoadProfile p = profile_of(std::to_string(c + 1));
        const ElevationStats e = stats_of(p.elevation_m);
        const IriLine iri = iri_line(p, path, "channel " + std::to_string(c + 1));
        if (c == chosen) chosen_iri = iri;
        JsonObject ch;
        ch.add("number", static_cast<std::uint64_t>(c + 1)).add("name", names[c]).add("unit", units[c]);
        ch.add("elevation", stats_json(e));
        add_iri(ch, iri);
        channels.push_back(ch);
        std::snprintf(line, sizeof line, "  %zu %-10s (%s) min %.4f, max %.4f, mean %.4f, std %.3g m; ",
                      c + 1, text::printable_line(names[c]).c_str(), text::printable_line(units[c]).c_str(),
                      e.min, e.max, e.mean, e.rms);
        text += line;
        text += iri.iri_m_per_km ? "IRI " + text::format_rounded(*iri.iri_m_per_km, 3, false) + " m/km\n"
                                 : "IRI " + iri.note + "\n";
    }
    report.add("channels", channels);
    report.add("iri_channel", names[chosen]);
    add_iri(report, chosen_iri);
    text += iri_text(chosen_iri);
}

int road_info(const std::vector<std::string>& args) {
    const std::vector<OptionSpec> table = {
        {"json", false, false, "", "print one JSON object"},
        {"track-v", true, false, "V",
         "OpenCRG: the wheel track whose IRI is given, m (default 0, or the middle)"},
        {"channel", true, false, "NAME|N",
         "ERD: the channel whose IRI is \"iri_m_per_km\" (default the first)"},
        {"help", false, false, "", "show this help"}};
    if (!args.empty() && args.front() == "--help") {
        std::printf("usage: halftruck road info FILE [--json] [--track-v V] [--channel NAME|N]\n\n%s",
                    options_help(table).c_str());
        return 0;
    }
    const std::string path = file_argument(args, "info");
    const ParsedOptions options = parse_options("road info", table, {args.begin() + 1, args.end()});
    if (options.has("track-v") && !is_opencrg_file(path))
        throw InputError(text::quote(path) + ": --track-v applies to OpenCRG (.crg) files only");
    if (options.has("channel") && !is_erd_file(path) && !is_profile_text_file(path))
        throw InputError(text::quote(path) +
                         ": --channel applies to profilometer files (.erd, and .txt exports) only");
    JsonObject report;
    report.add("file", path);
    std::string text;
    char line[1024];
    if (is_opencrg_file(path)) {
        const CrgSurface s = read_crg(path);
        const ElevationStats e = stats_of(s.elevation_m);
        const double middle = 0.5 * (s.v_m.front() + s.v_m.back());
        const bool zero_inside = s.v_m.front() <= 0.0 && s.v_m.back() >= 0.0;
        const double v = options.number("track-v").value_or(zero_inside ? 0.0 : middle);
        if (v < s.v_m.front() - 1e-9 || v > s.v_m.back() + 1e-9)
            throw InputError(text::quote(path) + ": --track-v " + text::format_number(v) +
                             " m lies outside the surface's lateral range " +
                             text::format_label(s.v_m.front()) + " to " + text::format_label(s.v_m.back()) +
                             " m");
        std::optional<RoadProfile> track;
        IriLine iri;
        try {
            track = crg_track(s, v);
            iri = iri_line(*track, path, "track v = " + text::format_label(v) + " m");
        } catch (const InputError& error) {
            iri = {std::nullopt, std::string("not computed: ") + error.what()};
        }
        report.add("format", "OpenCRG " + s.format);
        if (!s.referenced_by.empty()) {
            report.add("data_file", s.source_name);
            std::string chain;
            for (const std::string& r : s.referenced_by) chain += text::quote_name(r) + " -> ";
            report.add("referenced_by", chain + text::quote_name(s.source_name));
        }
        report.add("u_start_m", s.u_start_m).add("u_end_m", s.u_end_m);
        report.add("length_m", s.u_end_m - s.u_start_m).add("spacing_m", s.u_increment_m);
        report.add("rows", static_cast<std::uint64_t>(s.rows));
        report.add("long_sections", static_cast<std::uint64_t>(s.cols));
        report.add("v_right_m", s.v_m.front()).add("v_left_m", s.v_m.back());
        report.add("reference_line", s.curved ? "curved" : "straight");
        report.add("slope_channel", !s.slope.empty());
        report.add("banking_channel", !s.bank.empty());
        report.add("modifiers", s.modifiers);
        report.add("nan_count", static_cast<std::uint64_t>(s.nan_count));
        report.add("elevation", stats_json(e));
        report.add("iri_track_v_m", v);
        add_iri(report, iri);
        if (!s.referenced_by.empty()) {
            std::string chain;
            for (const std::string& r : s.referenced_by) chain += text::quote_name(r) + " -> ";
            text += "reference     " + text::printable_line(chain) + text::quote_name(s.source_name) + "\n";
        }
        std::snprintf(
            line, sizeof line,
            "format        OpenCRG %s\nlength        %g m (u %g to %g m), spacing %g m, %zu rows\n"
            "lateral       v %g to %g m, %zu long sections\nreference     %s line%s%s\n"
            "elevation     min %.4f, max %.4f, mean %.4f, std %.3g m\nmissing       %zu values (NaN)\n",
            s.format.c_str(), s.u_end_m - s.u_start_m, s.u_start_m, s.u_end_m, s.u_increment_m, s.rows,
            s.v_m.front(), s.v_m.back(), s.cols, s.curved ? "curved" : "straight",
            s.slope.empty() ? "" : ", with a slope channel", s.bank.empty() ? "" : ", with a banking channel",
            e.min, e.max, e.mean, e.rms, s.nan_count);
        text += line;
        if (!s.modifiers.empty()) text += "modifiers     " + text::printable_line(s.modifiers) + "\n";
        text += iri_text(iri);
    } else if (is_erd_file(path)) {
        const ErdFile erd = read_erd(path);
        const std::size_t chosen =
            options.has("channel") ? erd_channel_index(erd, options.value("channel")) : 0;
        const double length = erd.spacing_m * static_cast<double>(erd.samples - 1);
        report.add("format", std::string("ERD profile, ") + (erd.binary ? "binary" : "text") + " data");
        report.add("data_file", erd.data_name);
        report.add("title", erd.title);
        report.add("samples", static_cast<std::uint64_t>(erd.samples));
        report.add("length_m", length).add("spacing_m", erd.spacing_m);
        std::snprintf(line, sizeof line,
                      "format        ERD profile, %s data%s\nlength        %g m, %zu samples at %g m\n"
                      "channels      %zu\n",
                      erd.binary ? "binary" : "text",
                      erd.binary ? (" in " + text::printable_line(erd.data_name)).c_str() : "", length,
                      erd.samples, erd.spacing_m, erd.names.size());
        text = line;
        if (!erd.title.empty()) text = "title         " + text::printable_line(erd.title) + "\n" + text;
        add_channels(report, text, path, erd.names, erd.units, chosen,
                     [&](const std::string& n) { return erd_profile(erd, n); });
    } else if (is_profile_text_file(path)) {
        const ProfileText t = read_profile_text(path);
        std::size_t chosen = 0;
        if (options.has("channel")) profile_text_channel(t, options.value("channel"), &chosen);
        const auto& x = t.distance_m;
        report.add("format", "text export");
        report.add("samples", static_cast<std::uint64_t>(x.size()));
        report.add("start_m", x.front()).add("end_m", x.back()).add("length_m", x.back() - x.front());
        std::snprintf(
            line, sizeof line,
            "format        text export (distance in %s)\nlength        %g m (%g to %g m), %zu samples\n"
            "channels      %zu\n",
            text::printable_line(t.distance_unit).c_str(), x.back() - x.front(), x.front(), x.back(),
            x.size(), t.names.size());
        text = line;
        add_channels(report, text, path, t.names, t.units, chosen,
                     [&](const std::string& n) { return profile_text_channel(t, n); });
    } else {
        const RoadFile f = read_road_file(path, {});
        const auto& x = f.profile.distance_m;
        double min_dx = x[1] - x[0], max_dx = min_dx;
        for (std::size_t i = 1; i < x.size(); ++i) {
            min_dx = std::min(min_dx, x[i] - x[i - 1]);
            max_dx = std::max(max_dx, x[i] - x[i - 1]);
        }
        const ElevationStats e = stats_of(f.profile.elevation_m);
        const IriLine iri = iri_line(f.profile, path, "the profile");
        report.add("format", "CSV profile");
        report.add("samples", static_cast<std::uint64_t>(x.size()));
        report.add("start_m", x.front()).add("end_m", x.back()).add("length_m", x.back() - x.front());
        report.add("spacing_min_m", min_dx).add("spacing_max_m", max_dx);
        report.add("nan_count", static_cast<std::uint64_t>(0));
        report.add("elevation", stats_json(e));
        add_iri(report, iri);
        std::snprintf(line, sizeof line,
                      "format        CSV profile\nlength        %g m (%g to %g m), %zu samples\n"
                      "spacing       %g to %g m\nelevation     min %.4f, max %.4f, mean %.4f, std %.3g m\n",
                      x.back() - x.front(), x.front(), x.back(), x.size(), min_dx, max_dx, e.min, e.max,
                      e.mean, e.rms);
        text = line;
        text += iri_text(iri);
    }
    if (options.has("json"))
        std::printf("%s\n", report.str().c_str());
    else
        std::printf("%s", text.c_str());
    return 0;
}

int road_iri_command(const std::vector<std::string>& args) {
    std::vector<OptionSpec> table = road_file_option_specs();
    table.push_back({"segment-m", true, false, "L", "the length of each segment, m (required)"});
    table.push_back({"out", true, false, "FILE.csv", "write from_m,to_m,iri_m_per_km, one row a segment"});
    table.push_back({"json", false, false, "", "print one JSON object instead of the table"});
    table.push_back(
        {"plot", true, false, "FILE.png|.svg", "draw the profile and the IRI per segment below it"});
    table.push_back(
        {"limits", true, false, "MAP.csv",
         "the route's comfort-limit segments ('halftruck map --csv'): each segment's lowest limit "
         "beside its IRI"});
    table.push_back({"help", false, false, "", "show this help"});
    if (!args.empty() && args.front() == "--help") {
        std::printf(
            "usage: halftruck road iri FILE --segment-m L [--out iri.csv] [--json] [--plot iri.png] [road "
            "file "
            "options]\n\nThe International Roughness Index (ASTM E1926: the golden quarter car at 80 km/h "
            "over "
            "the profile\nsmoothed by a 250 mm moving average), of the whole profile and of each "
            "segment.\n\n%s",
            options_help(table).c_str());
        return 0;
    }
    const std::string path = file_argument(args, "iri");
    const ParsedOptions options = parse_options("road iri", table, {args.begin() + 1, args.end()});
    const auto segment = options.number("segment-m");
    if (!segment) throw InputError("road iri: --segment-m L is required (e.g. 100)");
    if (!(*segment > 0.0))
        throw InputError("road iri: --segment-m " + text::format_number(*segment) +
                         ": must be greater than zero");
    const auto plot = options.value("plot");
    if (plot) check_plot_target(*plot);
    std::vector<LimitSegment> limits;
    if (const auto map_csv = options.value("limits")) limits = read_limit_segments(*map_csv);
    const RoadFile f = read_road_file(path, road_file_options_from(options));
    const IriResult r = road_iri(f.profile, path, *segment);
    const auto limit_of = [&](const IriSegment& s) { return lowest_limit_kmh(limits, s.from_m, s.to_m); };
    if (const auto out = options.value("out")) {
        OutputFile csv(*out);
        csv.print("# IRI (ASTM E1926, golden quarter car at 80 km/h, 250 mm moving average) of %s\n",
                  text::printable_line(f.description).c_str());
        csv.print("# overall %s m/km; distances along the file's own\n",
                  text::format_number(r.iri_m_per_km).c_str());
        csv.print("from_m,to_m,iri_m_per_km%s\n", limits.empty() ? "" : ",limit_kmh");
        for (const IriSegment& s : r.segments) {
            csv.print("%s,%s,%s", text::format_label(s.from_m).c_str(), text::format_label(s.to_m).c_str(),
                      text::format_number(s.iri_m_per_km).c_str());
            if (!limits.empty()) {
                const double l = limit_of(s);
                csv.print(",%s", std::isnan(l) ? "" : text::format_label(l).c_str());
            }
            csv.print("\n");
        }
        csv.close();
    }
    if (plot) write_iri_plot(f.profile, r, path, limits, *plot);
    if (options.has("json")) {
        JsonObject report;
        report.add("file", path).add("road", f.description);
        report.add("iri_m_per_km", r.iri_m_per_km).add("segment_m", *segment);
        report.add("spacing_m", r.spacing_m).add("resampled", r.resampled);
        report.add("moving_average_samples", static_cast<std::uint64_t>(r.base_samples));
        std::vector<JsonObject> segments;
        for (const IriSegment& s : r.segments) {
            JsonObject o;
            o.add("from_m", s.from_m).add("to_m", s.to_m).add("iri_m_per_km", s.iri_m_per_km);
            if (!limits.empty()) o.add("limit_kmh", limit_of(s));  // null where the map has no segment
            segments.push_back(o);
        }
        report.add("segments", segments);
        std::printf("%s\n", report.str().c_str());
        return 0;
    }
    std::printf("road      %s\n", f.description.c_str());
    std::printf("IRI       %.3f m/km overall (ASTM E1926, 80 km/h, 250 mm moving average%s)\n",
                r.iri_m_per_km,
                r.resampled ? (", resampled at " + text::format_label(r.spacing_m) + " m").c_str() : "");
    std::printf("    from_m      to_m  iri_m_per_km%s\n", limits.empty() ? "" : "  limit_kmh");
    for (const IriSegment& s : r.segments) {
        std::printf("%10.1f %9.1f  %12.3f", s.from_m, s.to_m, s.iri_m_per_km);
        if (!limits.empty()) std::printf("  %9.1f", limit_of(s));
        std::printf("\n");
    }
    if (const auto out = options.value("out")) std::printf("wrote %s\n", text::printable_line(*out).c_str());
    if (plot) std::printf("wrote %s\n", text::printable_line(*plot).c_str());
    return 0;
}

int road_export(const std::vector<std::string>& args) {
    std::vector<OptionSpec> table = road_file_option_specs();
    table.push_back({"out", true, false, "FILE.csv", "where the profile goes (required)"});
    table.push_back({"help", false, false, "", "show this help"});
    if (!args.empty() && args.front() == "--help") {
        std::printf("usage: halftruck road export FILE [options] --out profile.csv\n\n%s",
                    options_help(table).c_str());
        return 0;
    }
    const std::string path = file_argument(args, "export");
    const ParsedOptions options = parse_options("road export", table, {args.begin() + 1, args.end()});
    const auto out = options.value("out");
    if (!out) throw InputError("road export: --out FILE.csv is required");
    const RoadFile f = read_road_file(path, road_file_options_from(options));
    write_road_csv(*out, f.profile, "exported by halftruck road export from " + f.description);
    std::printf("wrote %s: %s\n", text::printable_line(*out).c_str(), f.description.c_str());
    return 0;
}

int road_iso8608(const std::vector<std::string>& args) {
    const std::vector<OptionSpec> table = {
        {"class", true, false, "A..H", "ISO 8608 road class (required)"},
        {"length-m", true, false, "L", "length of the road, m (required)"},
        {"spacing-m", true, false, "S", "sample spacing, m (default 0.05)"},
        {"seed", true, false, "N", "seed of the random phases, a whole number (required)"},
        {"out", true, false, "FILE.csv", "where the profile goes (required)"},
        {"second-out", true, false, "FILE.csv", "also write a second, partly correlated wheel track"},
        {"correlation", true, false, "R",
         "correlation of the second track with the first, 0..1 (default 0.5)"},
        {"help", false, false, "", "show this help"}};
    const ParsedOptions options = parse_options("road iso8608", table, args);
    if (options.has("help")) {
        std::printf("usage: halftruck road iso8608 --class C --length-m L --seed N --out road.csv\n\n%s",
                    options_help(table).c_str());
        return 0;
    }
    const auto road_class = options.value("class");
    if (!road_class || road_class->size() != 1)
        throw InputError("road iso8608: --class " +
                         (road_class ? text::quote(*road_class) : std::string("")) +
                         (road_class ? ": expected one letter A to H" : "is required"));
    const auto length = options.number("length-m");
    if (!length) throw InputError("road iso8608: --length-m is required");
    const double spacing = options.number("spacing-m").value_or(0.05);
    const auto seed_text = options.value("seed");
    if (!seed_text) throw InputError("road iso8608: --seed is required");
    char* end = nullptr;
    errno = 0;
    const unsigned long long seed = std::strtoull(seed_text->c_str(), &end, 10);
    if (seed_text->empty() || *end != '\0' || errno == ERANGE || (*seed_text)[0] == '-')
        throw InputError("road iso8608: --seed " + text::quote(*seed_text) + ": expected a whole number");
    const auto out = options.value("out");
    if (!out) throw InputError("road iso8608: --out FILE.csv is required");
    const char c =
        static_cast<char>((*road_class)[0] >= 'a' ? (*road_class)[0] - 'a' + 'A' : (*road_class)[0]);
    const double correlation = options.number("correlation").value_or(0.5);
    if (options.has("correlation") && !options.has("second-out"))
        throw InputError("road iso8608: --correlation needs --second-out");
    const RoadProfile first = iso8608_profile(c, *length, spacing, seed);
    std::optional<RoadProfile> second;
    if (options.has("second-out"))
        second = iso8608_second_track(first, c, *length, spacing, seed, correlation);
    char comment[200];
    std::snprintf(comment, sizeof comment,
                  "ISO 8608 class %c, %g m at %g m, seed %llu (halftruck road iso8608)", c, *length, spacing,
                  seed);
    write_road_csv(*out, first, comment);
    std::printf("wrote %s: %s\n", text::printable_line(*out).c_str(), comment);
    if (second) {
        std::snprintf(comment, sizeof comment,
                      "ISO 8608 class %c, %g m at %g m, seed %llu, second track, correlation %g", c, *length,
                      spacing, seed, correlation);
        write_road_csv(*options.value("second-out"), *second, comment);
        std::printf("wrote %s: %s\n", text::printable_line(*options.value("second-out")).c_str(), comment);
    }
    return 0;
}

int road_compose(const std::vector<std::string>& args) {
    const std::vector<OptionSpec> table = {
        {"out", true, false, "ROUTE.csv", "where the route goes (required)"},
        {"help", false, false, "", "show this help"}};
    if (!args.empty() && args.front() == "--help") {
        std::printf(
            "usage: halftruck road compose SPEC --out ROUTE.csv\n\nLays segments end to end, one a line of "
            "SPEC:\n"
            "  spacing S | flat L | bump H L | trapezoid H L R | pothole D L R | iso8608 CLASS L SEED |\n"
            "  file PATH [track-v=V] [band=V1:V2] [detrend] [envelope-m=L]   (see docs/replay.md)\n\n%s",
            options_help(table).c_str());
        return 0;
    }
    const std::string path = file_argument(args, "compose");
    const ParsedOptions options = parse_options("road compose", table, {args.begin() + 1, args.end()});
    const auto out = options.value("out");
    if (!out) throw InputError("road compose: --out ROUTE.csv is required");
    const ComposedRoute route = read_route_spec(path);
    std::string comment = "composed by halftruck road compose from " + text::quote_name(path) +
                          "; stretches (from_m to_m: segment):";
    for (const RouteStretch& s : route.stretches)
        comment += "\n" + text::format_label(s.from_m) + " " + text::format_label(s.to_m) + ": " + s.text;
    write_road_csv(*out, route.profile, comment);
    std::printf("wrote %s: %zu samples at %g m, %g m long\n", text::printable_line(*out).c_str(),
                route.profile.distance_m.size(), route.spacing_m, route.profile.distance_m.back());
    for (const RouteStretch& s : route.stretches)
        std::printf("  %9.2f %9.2f  %s\n", s.from_m, s.to_m, text::printable_line(s.text).c_str());
    return 0;
}

}  // namespace

int road_command(const std::vector<std::string>& args) {
    const std::string sub = args.empty() ? "" : args.front();
    const std::vector<std::string> rest =
        args.empty() ? args : std::vector<std::string>(args.begin() + 1, args.end());
    if (sub == "info") return road_info(rest);
    if (sub == "export") return road_export(rest);
    if (sub == "iso8608") return road_iso8608(rest);
    if (sub == "compose") return road_compose(rest);
    if (sub == "iri") return road_iri_command(rest);
    if (sub.empty())
        throw InputError(
            "road: give a sub-command: info, export, iri, iso8608 or compose (see 'halftruck road --help')");
    if (sub == "--help") {
        std::printf(
            "usage: halftruck road info|export|iri|iso8608|compose ...\n\n"
            "  info FILE        format, length, spacing, lateral range, elevation statistics, missing "
            "values, IRI\n"
            "  export FILE      a wheel track (or band mean) of a .crg, a channel of an .erd, or a .csv as a "
            "CSV "
            "profile\n"
            "  iri FILE         the International Roughness Index per segment (CSV, JSON, plot)\n"
            "  iso8608          an ISO 8608 random road of class A to H\n"
            "  compose SPEC     a route of segments end to end (bumps, potholes, ISO 8608, road files)\n");
        return 0;
    }
    throw InputError("road: unknown sub-command " + text::quote(sub) +
                     " (info, export, iri, iso8608, compose)");
}

}  // namespace halftruck::host
