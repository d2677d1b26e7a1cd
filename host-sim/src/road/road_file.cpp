#include "road/road_file.hpp"

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "io/utf8_text.hpp"
#include "road/erd_profile.hpp"
#include "road/opencrg/opencrg_reader.hpp"
#include "road/profile_preparation.hpp"
#include "road/profile_text.hpp"

namespace halftruck::host {

namespace {

std::string ending_of(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.rfind('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot);
    for (char& c : e) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return e;
}

}  // namespace

bool is_opencrg_file(const std::string& path) {
    return ending_of(path) == ".crg";
}

bool is_erd_file(const std::string& path) {
    return ending_of(path) == ".erd";
}

bool is_profile_text_file(const std::string& path) {
    return ending_of(path) == ".txt";
}

std::pair<double, double> parse_band(const std::string& text) {
    const auto colon = text.find(':');
    double v1 = 0.0, v2 = 0.0;
    if (colon == std::string::npos || text::parse_number(text.substr(0, colon), v1) ||
        text::parse_number(text.substr(colon + 1), v2))
        throw InputError("--band " + text::quote(text) + ": expected V1:V2 in metres, e.g. -0.2:0.2");
    if (!(v1 < v2)) throw InputError("--band " + text::quote(text) + ": V1 must be less than V2");
    return {v1, v2};
}

RoadFile read_road_file(const std::string& path, const RoadFileOptions& options) {
    const std::string ending = ending_of(path);
    RoadFile road;
    if (ending != ".crg" && (options.track_v_m || options.band_v_m))
        throw InputError(text::quote(path) + ": --track-v and --band apply to OpenCRG (.crg) files only");
    if (ending != ".erd" && ending != ".txt" && options.channel)
        throw InputError(text::quote(path) +
                         ": --channel applies to profilometer files (.erd, and .txt exports) only");
    if (ending == ".erd") {
        const ErdFile erd = read_erd(path);
        const std::size_t c = erd_channel_index(erd, options.channel);
        road.profile = erd_profile(erd, options.channel);
        road.description = "ERD " + text::quote_name(path) + " channel " + std::to_string(c + 1) + " " +
                           text::quote(erd.names[c]) + (erd.binary ? " (binary data)" : "");
    } else if (ending == ".txt") {
        const ProfileText t = read_profile_text(path);
        std::size_t c = 0;
        road.profile = profile_text_channel(t, options.channel, &c);
        road.description = "text export " + text::quote_name(path) + " column " + std::to_string(c + 2) +
                           " " + text::quote(t.names[c]);
    } else if (ending == ".csv") {
        road.profile = read_road_csv(path);
        road.description = "profile " + text::quote_name(path);
    } else if (ending == ".crg") {
        if (options.track_v_m && options.band_v_m)
            throw InputError("give either --track-v or --band, not both");
        const CrgSurface surface = read_crg(path);
        // A track beyond the scanned width would only repeat its edge: a mistake, not a road.
        const auto inside = [&](double v, const char* option) {
            if (v < surface.v_m.front() - 1e-9 || v > surface.v_m.back() + 1e-9)
                throw InputError(text::quote(path) + ": " + option + " " + text::format_number(v) +
                                 " m lies outside the surface's lateral range " +
                                 text::format_label(surface.v_m.front()) + " to " +
                                 text::format_label(surface.v_m.back()) + " m");
        };
        if (options.band_v_m) {
            inside(options.band_v_m->first, "--band");
            inside(options.band_v_m->second, "--band");
        } else {
            inside(options.track_v_m.value_or(0.0), "--track-v");
        }
        if (options.band_v_m) {
            road.profile = crg_band_mean(surface, options.band_v_m->first, options.band_v_m->second);
            road.description = "OpenCRG " + text::quote_name(path) +
                               " mean of v = " + text::format_label(options.band_v_m->first) + " to " +
                               text::format_label(options.band_v_m->second) + " m";
        } else {
            const double v = options.track_v_m.value_or(0.0);  // the reference line unless told
            road.profile = crg_track(surface, v);
            road.description =
                "OpenCRG " + text::quote_name(path) + " track v = " + text::format_label(v) + " m";
        }
    } else {
        throw InputError(text::quote(path) + ": unknown road file type " + text::quote(ending) +
                         " (expected .csv, .crg, .erd or .txt)");
    }
    if (options.detrend) {
        detrend(road.profile);
        road.description += ", detrended";
    }
    if (options.envelope_m) {
        envelope(road.profile, *options.envelope_m);
        road.description += ", enveloped over " + text::format_label(*options.envelope_m) + " m";
    }
    if (options.follow_grade) {
        road.run_out_grade = follow_grade(road.profile);
        road.description += ", on its run-up grade";
    }
    const auto& x = road.profile.distance_m;
    road.description += ": " + std::to_string(x.size()) + " samples from " + text::format_label(x.front()) +
                        " m to " + text::format_label(x.back()) + " m";
    return road;
}

}  // namespace halftruck::host
