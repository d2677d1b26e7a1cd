// Straight lines through a compact route's samples, in integer counts: the
// grade a stretch of road is on, and how far a sample departs from a line.
//
// Why: a constant grade is a rigid rotation of the truck's world, so the
// comfort of a road must not depend on it. A window cut from a route is seen
// relative to the line its run-up climbs on (the chord of the 8 m before its
// start), and that grade is taken out of it; the look-ahead's scans (level
// window, clean start, onset of a feature) measure departures from such chords,
// never from the slope of one 5 cm segment (which a road's texture tilts).
// Integer arithmetic only: no double, no division per sample.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/road/compact_route.hpp"

namespace halftruck {

// A threshold in metres as route_chord departs() takes it (1/256 counts). Set-up only.
inline std::int64_t threshold_256ths(const CompactRoute& r, double metres) {
    const double t = metres / r.quantum_m * 256.0;
    if (!(t > 0.0)) return 0;
    // NOLINTNEXTLINE(bugprone-incorrect-roundings): positive and bounded: +0.5 rounds.
    return t > 1e12 ? std::int64_t{1000000000000} : static_cast<std::int64_t>(t + 0.5);
}

// 8 m at 5 cm: more than a wheelbase, so both axles start on the run-up.
inline constexpr std::size_t kRunUpSamples = 160;

// The line through samples a and b (a < b) of a route.
struct RouteChord {
    std::size_t a = 0;
    std::int64_t ca = 0;    // counts at a
    std::int64_t span = 1;  // b - a, samples
    std::int64_t rise = 0;  // counts at b - counts at a

    // The line through a with this chord's slope (the same grade, another origin).
    constexpr RouteChord through(std::size_t i, const CompactRoute& r) const {
        return RouteChord{i, r.counts[i], span, rise};
    }
    // span times the departure of sample i from the line, in counts.
    // |counts| < 2^16 and span < 2^31: below 2^48.
    std::int64_t scaled_departure(const CompactRoute& r, std::size_t i) const {
        const std::int64_t along = static_cast<std::int64_t>(i) - static_cast<std::int64_t>(a);
        return (std::int64_t{r.counts[i]} - ca) * span - rise * along;
    }
    // Whether sample i departs from the line by more than a threshold given in
    // 1/256 counts (so a 2 mm threshold on a 5 mm quantum keeps its meaning):
    // 256 times the scaled departure stays below 2^56.
    bool departs(const CompactRoute& r, std::size_t i, std::int64_t threshold_256ths) const {
        const std::int64_t d = scaled_departure(r, i) * 256;
        const std::int64_t limit = threshold_256ths * span;
        return d > limit || d < -limit;
    }
    // The grade (m/m) for a route's quantum and spacing: set-up only.
    double grade(const CompactRoute& r) const {
        return static_cast<double>(rise) * r.quantum_m / (static_cast<double>(span) * r.spacing_m);
    }
};

constexpr RouteChord chord_between(const CompactRoute& r, std::size_t a, std::size_t b) {
    return RouteChord{a, r.counts[a], static_cast<std::int64_t>(b - a),
                      std::int64_t{r.counts[b]} - std::int64_t{r.counts[a]}};
}

// The grade a window starting at sample `first` is on: the chord of the run-up
// before it; near the route's beginning, where there is none, the chord of the
// route's first 8 m (the road before a route is taken to continue its grade).
inline RouteChord run_up_chord(const CompactRoute& r, std::size_t first) {
    const std::size_t last = r.count - 1;
    if (first >= kRunUpSamples) return chord_between(r, first - kRunUpSamples, first);
    return chord_between(r, 0, kRunUpSamples < last ? kRunUpSamples : last);
}

// The grade a window ending at sample `end` (after `first`) runs out on: the
// chord of its last 8 m (or of the whole window, if it is shorter).
inline RouteChord run_out_chord(const CompactRoute& r, std::size_t first, std::size_t end) {
    const std::size_t a = end >= first + kRunUpSamples ? end - kRunUpSamples : first;
    return chord_between(r, a, end);
}

// The sample nearest to x (clipped to the route).
inline std::size_t nearest_sample(const CompactRoute& r, double x_m) {
    const double u = (x_m - r.begin_m) / r.spacing_m + 0.5;
    if (!(u > 0.0)) return 0;
    if (u >= static_cast<double>(r.count - 1)) return r.count - 1;
    return static_cast<std::size_t>(u);
}

}  // namespace halftruck
