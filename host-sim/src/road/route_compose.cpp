#include "road/route_compose.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string_view>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "road/iso8608_road.hpp"
#include "road/road_file.hpp"

namespace halftruck::host {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr long kMinBumpSpacings = 4;

std::vector<std::string> words_of(std::string_view line) {
    std::vector<std::string> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) words.emplace_back(line.substr(start, i - start));
    }
    return words;
}

std::string directory_prefix_of(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// Interpolated profile height at u metres past its first sample.
double profile_height(const RoadProfile& p, double u) {
    const auto& d = p.distance_m;
    const double x = d.front() + u;
    auto hi = std::upper_bound(d.begin(), d.end(), x);
    if (hi == d.begin()) return 0.0;
    if (hi == d.end()) return p.elevation_m.back() - p.elevation_m.front();
    const std::size_t k = static_cast<std::size_t>(hi - d.begin());
    const double t = (x - d[k - 1]) / (d[k] - d[k - 1]);
    return p.elevation_m[k - 1] + t * (p.elevation_m[k] - p.elevation_m[k - 1]) - p.elevation_m.front();
}

class Composer {
public:
    Composer(const std::string& spec_path, std::size_t max_samples)
        : path_(spec_path), max_samples_(max_samples) {}

    void line(std::string_view raw, std::size_t number) {
        at_ = path_ + ":" + std::to_string(number);
        const std::string_view no_comment = raw.substr(0, raw.find('#'));
        const std::vector<std::string> w = words_of(no_comment);
        if (w.empty()) return;
        const std::string& kind = w[0];
        const std::string text(text::trim(no_comment));
        if (kind == "spacing") {
            expect(w, 2, "spacing S");
            if (!route_.profile.distance_m.empty())
                throw InputError(at_ + ": 'spacing' must come before the first segment");
            route_.spacing_m = number_at(w, 1, "spacing");
            if (!(route_.spacing_m >= 0.001) || route_.spacing_m > 1.0)
                throw InputError(at_ + ": spacing " + w[1] + ": expected 0.001 to 1 m");
            return;
        }
        if (kind == "flat") {
            expect(w, 2, "flat L");
            append(kind, text, length_at(w, 1), [](double) { return 0.0; });
        } else if (kind == "bump") {
            expect(w, 3, "bump H L");
            const double h = height_at(w, 1), l = length_at(w, 2);
            // Drawn by straight lines between samples, a half-sine of n spacings
            // is off by up to h (pi / n)^2 / 8: with fewer than 4, by more than
            // 10 % of its height (with 1, it vanishes).
            const long spacings = std::lround(l / route_.spacing_m);
            if (spacings < kMinBumpSpacings)
                throw InputError(at_ + ": " + text + ": " + std::to_string(spacings) +
                                 (spacings == 1 ? " spacing" : " spacings") +
                                 "; a half-sine needs at least " + std::to_string(kMinBumpSpacings) +
                                 " to be drawn within 10 % of its height");
            append(kind, text, l, [=](double u) { return h * std::sin(kPi * u / l); });
        } else if (kind == "trapezoid" || kind == "pothole") {
            expect(w, 4, kind + (kind == "pothole" ? " D L R" : " H L R"));
            const double given = height_at(w, 1);
            // A pothole's depth is measured down: a negative one would silently
            // build a raised plateau (a trapezoid takes either sign).
            if (kind == "pothole" && !(given > 0.0))
                throw InputError(at_ + ": pothole depth " + w[1] +
                                 ": must be greater than zero (a depth is measured down; a raised plateau "
                                 "is 'trapezoid " +
                                 text::format_label(std::fabs(given)) + " " + w[2] + " " + w[3] + "')");
            const double h = (kind == "pothole" ? -1.0 : 1.0) * given;
            const double l = length_at(w, 2), r = number_at(w, 3, "ramp");
            if (!(r >= 0.0) || !(2.0 * r <= l))
                throw InputError(at_ + ": ramp " + w[3] + ": must satisfy 0 <= R <= L/2");
            // The corners on samples: then the samples draw the shape exactly.
            if (r == 0.0)
                throw InputError(at_ +
                                 ": ramp 0: a vertical step cannot be sampled; the shortest ramp at "
                                 "this spacing is " +
                                 text::format_number(route_.spacing_m) + " m");
            whole_spacings(r, w[3], "ramp");
            append(kind, text, l, [=](double u) {
                if (u < r) return h * u / r;
                if (u > l - r) return h * (l - u) / r;
                return h;
            });
        } else if (kind == "iso8608") {
            expect(w, 4, "iso8608 CLASS L SEED");
            if (w[1].size() != 1)
                throw InputError(at_ + ": iso8608 class " + text::quote(w[1]) + ": one letter A to H");
            const char c = static_cast<char>(w[1][0] >= 'a' ? w[1][0] - 'a' + 'A' : w[1][0]);
            const double l = length_at(w, 2);
            char* end = nullptr;
            errno = 0;
            const unsigned long long seed = std::strtoull(w[3].c_str(), &end, 10);
            if (*end != '\0' || errno == ERANGE || w[3][0] == '-')
                throw InputError(at_ + ": iso8608 seed " + text::quote(w[3]) + ": expected a whole number");
            room_for(l);  // before the road is made, not after
            RoadProfile p;
            try {
                p = iso8608_profile(c, l, route_.spacing_m, seed);
            } catch (const InputError& e) {
                throw InputError(at_ + ": " + e.what());
            }
            append(kind, text, p.distance_m.back(), [&p](double u) { return profile_height(p, u); });
        } else if (kind == "file") {
            if (w.size() < 2)
                throw InputError(at_ +
                                 ": expected 'file PATH [track-v=V] [band=V1:V2] [channel=NAME|N] [detrend] "
                                 "[envelope-m=L]'");
            RoadFileOptions options;
            for (std::size_t i = 2; i < w.size(); ++i) option(w[i], options);
            const std::string file = w[1][0] == '/' ? w[1] : directory_prefix_of(path_) + w[1];
            RoadFile f;
            try {
                f = read_road_file(file, options);
            } catch (const InputError& e) {
                throw InputError(at_ + ": " + e.what());
            }
            const double l = f.profile.distance_m.back() - f.profile.distance_m.front();
            // Resampled at the spacing, the file's end lands on the nearest
            // sample: one shorter than half a spacing would leave none.
            if (l < 0.5 * route_.spacing_m)
                throw InputError(at_ + ": file " + text::quote(file) + " is " + text::format_number(l) +
                                 " m long, less than half the spacing (" +
                                 text::format_number(route_.spacing_m) +
                                 " m): it would vanish from the route");
            append(kind, text, l, [&f](double u) { return profile_height(f.profile, u); });
        } else {
            throw InputError(at_ + ": unknown segment " + text::quote(kind) +
                             " (spacing, flat, bump, trapezoid, pothole, iso8608, file)");
        }
    }

    ComposedRoute finish() {
        if (route_.profile.distance_m.size() < 2)
            throw InputError(path_ + ": no segments: a route needs at least one (e.g. 'flat 100')");
        return std::move(route_);
    }

private:
    void expect(const std::vector<std::string>& w, std::size_t n, const std::string& form) const {
        if (w.size() != n)
            throw InputError(at_ + ": expected '" + form + "', got " + std::to_string(w.size() - 1) +
                             " values");
    }
    double number_at(const std::vector<std::string>& w, std::size_t i, const char* what) const {
        double v = 0.0;
        if (const char* problem = text::parse_number(w[i], v))
            throw InputError(at_ + ": " + what + " " + text::quote(w[i]) + " " + problem);
        return v;
    }
    double length_at(const std::vector<std::string>& w, std::size_t i) const {
        const double l = number_at(w, i, "length");
        if (!(l >= route_.spacing_m) || l > 1e6)
            throw InputError(at_ + ": length " + w[i] +
                             ": expected at least the spacing and at most 1000 km");
        whole_spacings(l, w[i], "length");
        return l;
    }
    // A length cut to the nearest sample would cut the shape off its level
    // (a bump 0.08 3.52 at 0.05 m ended 1.4 mm up).
    void whole_spacings(double v, const std::string& word, const char* what) const {
        const double s = route_.spacing_m;
        const double n = v / s;
        if (std::fabs(n - std::round(n)) <= 1e-6) return;
        throw InputError(at_ + ": " + what + " " + word + ": not a whole number of spacings (" +
                         text::format_number(s) + " m): " + text::format_label(std::floor(n) * s) + " or " +
                         text::format_label(std::ceil(n) * s) + " would be");
    }
    double height_at(const std::vector<std::string>& w, std::size_t i) const {
        const double h = number_at(w, i, "height");
        if (std::fabs(h) > 10.0) throw InputError(at_ + ": height " + w[i] + ": more than 10 m");
        return h;
    }
    void option(const std::string& word, RoadFileOptions& o) const {
        const auto eq = word.find('=');
        const std::string key = word.substr(0, eq);
        const std::string value = eq == std::string::npos ? "" : word.substr(eq + 1);
        double v = 0.0;
        if (key == "detrend" && eq == std::string::npos) {
            o.detrend = true;
        } else if ((key == "track-v" || key == "envelope-m") && !text::parse_number(value, v)) {
            (key == "track-v" ? o.track_v_m : o.envelope_m) = v;
        } else if (key == "band" && eq != std::string::npos) {
            o.band_v_m = parse_band(value);
        } else if (key == "channel" && eq != std::string::npos && !value.empty()) {
            o.channel = value;
        } else {
            throw InputError(at_ + ": file option " + text::quote(word) +
                             ": expected track-v=V, band=V1:V2, channel=NAME|N, detrend or envelope-m=L");
        }
    }

    // The route's samples with a segment of length_m more must stay within max_samples_.
    void room_for(double length_m) const {
        const double have =
            route_.profile.distance_m.empty() ? 1.0 : static_cast<double>(route_.profile.distance_m.size());
        if (have + length_m / route_.spacing_m > static_cast<double>(max_samples_) + 0.5)
            throw InputError(at_ + ": the route would pass " +
                             text::format_number(static_cast<double>(max_samples_)) + " samples");
    }

    // Samples after the segment's start up to its end, continuing from the last height.
    void append(const std::string& kind, const std::string& text, double length_m,
                const std::function<double(double)>& height) {
        // Shapes that return to their start level: flat, bump, trapezoid, pothole.
        const bool ends_level = kind != "iso8608" && kind != "file";
        auto& d = route_.profile.distance_m;
        auto& z = route_.profile.elevation_m;
        if (d.empty()) {
            d.push_back(0.0);
            z.push_back(0.0);
        }
        const double s = route_.spacing_m;
        const std::size_t first = d.size() - 1;  // the index of the segment's start
        const double z0 = z.back();
        const auto n = static_cast<std::size_t>(std::llround(length_m / s));
        if (first + n > max_samples_)
            throw InputError(at_ + ": the route would pass " +
                             text::format_number(static_cast<double>(max_samples_)) + " samples");
        for (std::size_t i = 1; i <= n; ++i) {
            // The last sample is the segment's end: exactly there, and exactly
            // at the shape's end level (a half-sine's sin(pi) is not quite 0).
            const double u = i == n ? length_m : std::min(static_cast<double>(i) * s, length_m);
            d.push_back(static_cast<double>(first + i) * s);
            z.push_back(z0 + (i == n && ends_level ? 0.0 : height(u)));
        }
        route_.stretches.push_back(
            {kind, text, static_cast<double>(first) * s, static_cast<double>(first + n) * s});
    }

    std::string path_;
    std::size_t max_samples_;
    std::string at_;
    ComposedRoute route_;
};

}  // namespace

ComposedRoute compose_route(const std::string& spec_text, const std::string& spec_path,
                            std::size_t max_samples) {
    Composer composer(spec_path, max_samples);
    text::LineReader lines(spec_text);
    std::string_view line;
    std::size_t number = 0;
    while (lines.next(line, number)) composer.line(line, number);
    return composer.finish();
}

ComposedRoute read_route_spec(const std::string& spec_path) {
    return compose_route(text::read_file(spec_path), spec_path);
}

}  // namespace halftruck::host
