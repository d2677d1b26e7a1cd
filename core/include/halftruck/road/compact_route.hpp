// A route's road profile in caller-owned memory, as an ECU holds it in flash:
// 16-bit elevation counts at a fixed spacing, elevation = base + quantum * count.
//
// Why this form: 2 bytes a sample (a 5 km route at 5 cm is 200 kB of flash, a
// quarter of float distance/elevation pairs); a 0.1 mm quantum keeps the
// quantisation noise (0.1 mm / sqrt(12), about 0.03 mm RMS) far below the
// roughness of an ISO 8608 class A road (about 2 mm RMS over 0.01-2.8 cycles/m);
// a 5 cm spacing resolves a speed bump's 0.3 m ramp and a tire's contact patch.
// The distance of sample i is begin + i * spacing: no distance table, and a
// lookup is one division, never a search.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

struct CompactRoute {
    const std::int16_t* counts = nullptr;  // caller-owned, `count` samples
    std::size_t count = 0;
    double spacing_m = 0.05;
    double quantum_m = 1e-4;  // metres per count
    double base_elevation_m = 0.0;
    double begin_m = 0.0;  // distance of the first sample

    double end_m() const { return begin_m + spacing_m * static_cast<double>(count - 1); }
    double elevation_m(std::size_t i) const { return base_elevation_m + quantum_m * counts[i]; }
};

// The quanta a host builder may pick, smallest first (0.1 mm to 5 mm).
inline constexpr double kRouteQuantaM[] = {1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3};

enum class RouteStatus {
    ok,
    no_samples,            // null table or fewer than two samples
    spacing_not_positive,  // spacing must be finite and > 0
    quantum_not_positive,  // quantum must be finite and > 0
    origin_not_finite,     // base elevation or begin not finite
};

constexpr const char* describe(RouteStatus s) {
    switch (s) {
        case RouteStatus::ok:
            return "ok";
        case RouteStatus::no_samples:
            return "a route needs at least two samples";
        case RouteStatus::spacing_not_positive:
            return "the route's spacing must be finite and greater than zero";
        case RouteStatus::quantum_not_positive:
            return "the route's quantum must be finite and greater than zero";
        case RouteStatus::origin_not_finite:
            return "the route's base elevation and begin must be finite";
    }
    return "unknown";
}

// O(1): the samples are integers, so there is nothing in them to check.
inline RouteStatus check_route(const CompactRoute& r) {
    if (r.counts == nullptr || r.count < 2) return RouteStatus::no_samples;
    if (!is_finite(r.spacing_m) || !(r.spacing_m > 0.0)) return RouteStatus::spacing_not_positive;
    if (!is_finite(r.quantum_m) || !(r.quantum_m > 0.0)) return RouteStatus::quantum_not_positive;
    if (!is_finite(r.base_elevation_m) || !is_finite(r.begin_m)) return RouteStatus::origin_not_finite;
    if (!is_finite(r.end_m())) return RouteStatus::spacing_not_positive;
    return RouteStatus::ok;
}

// Height and slope of the route at x (metres along it), linearly interpolated
// between samples, in double: the caller subtracts its reference and narrows
// once. Before the first sample and after the last the nearest segment is
// extended (callers clip to a window inside the route). P is the position type.
struct RouteHeight {
    double elevation_m;  // relative to the base elevation
    double slope;        // dr/dx of the segment
};

template <typename P>
RouteHeight route_height_at(const CompactRoute& r, P x_m) {
    // Index and fraction in double; neighbouring counts differ by an integer.
    const double u = static_cast<double>(x_m - P(r.begin_m)) / r.spacing_m;
    std::size_t k = u <= 0.0 ? 0 : static_cast<std::size_t>(u);
    if (k > r.count - 2) k = r.count - 2;
    const double along = u - static_cast<double>(k);
    const std::int32_t c0 = r.counts[k];
    const std::int32_t step = static_cast<std::int32_t>(r.counts[k + 1]) - c0;
    return {r.quantum_m * (static_cast<double>(c0) + along * static_cast<double>(step)),
            r.quantum_m * static_cast<double>(step) / r.spacing_m};
}

}  // namespace halftruck
