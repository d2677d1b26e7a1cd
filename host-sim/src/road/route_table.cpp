#include "road/route_table.hpp"

#include <algorithm>
#include <cmath>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "ride/host_fixed.hpp"

namespace halftruck::host {

namespace {

bool evenly_spaced(const std::vector<double>& x) {
    const std::size_t n = x.size();
    const double step = (x.back() - x.front()) / static_cast<double>(n - 1);
    for (std::size_t i = 0; i < n; ++i)
        if (std::fabs(x[i] - (x.front() + step * static_cast<double>(i))) > 1e-9 * step) return false;
    return step > 0.0;
}

// Linear interpolation of the profile at x (inside it).
double elevation_at(const RoadProfile& p, double x) {
    const auto& d = p.distance_m;
    auto hi = std::upper_bound(d.begin(), d.end(), x);
    if (hi == d.begin()) return p.elevation_m.front();
    if (hi == d.end()) return p.elevation_m.back();
    const std::size_t k = static_cast<std::size_t>(hi - d.begin());
    const double t = (x - d[k - 1]) / (d[k] - d[k - 1]);
    return p.elevation_m[k - 1] + t * (p.elevation_m[k] - p.elevation_m[k - 1]);
}

}  // namespace

RouteTable& RouteTable::operator=(const RouteTable& other) {
    counts_ = other.counts_;
    route_ = other.route_;
    route_.counts = counts_.data();
    max_error_m_ = other.max_error_m_;
    return *this;
}

RouteTable RouteTable::from_profile(const RoadProfile& profile, const std::string& source_name,
                                    double spacing_m) {
    if (profile.distance_m.size() < 2) throw InputError(source_name + ": a route needs at least two samples");
    std::vector<double> z;
    double step = spacing_m;
    if (evenly_spaced(profile.distance_m)) {
        z = profile.elevation_m;
        step = (profile.distance_m.back() - profile.distance_m.front()) /
               static_cast<double>(profile.distance_m.size() - 1);
    } else {
        if (!std::isfinite(spacing_m) || !(spacing_m > 0.0))
            throw InputError(source_name + ": route spacing " + text::format_number(spacing_m) +
                             " m: must be greater than zero");
        const double length = profile.distance_m.back() - profile.distance_m.front();
        const double n = std::floor(length / spacing_m + 1e-9) + 1.0;
        if (n < 2.0 || n > 1e8)
            throw InputError(source_name + ": " + text::format_number(length) + " m at " +
                             text::format_number(spacing_m) + " m makes " + text::format_number(n) +
                             " route samples (2 to 1e8)");
        for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
            z.push_back(
                elevation_at(profile, profile.distance_m.front() + spacing_m * static_cast<double>(i)));
    }
    const auto [lo, hi] = std::minmax_element(z.begin(), z.end());
    const double base = 0.5 * (*lo + *hi);
    const double half_range = 0.5 * (*hi - *lo);
    double quantum = 0.0;
    for (double q : kRouteQuantaM) {
        if (half_range / q <= 32767.0) {
            quantum = q;
            break;
        }
    }
    if (quantum == 0.0)
        throw InputError(source_name + ": elevations from " + text::format_number(*lo) + " to " +
                         text::format_number(*hi) + " m span more than 16-bit counts of " +
                         text::format_number(kRouteQuantaM[std::size(kRouteQuantaM) - 1] * 1000.0) +
                         " mm can hold (327 m); detrend the profile (--detrend) or cut it");
    RouteTable table;
    table.counts_.reserve(z.size());
    for (double v : z) {
        const double c = std::round((v - base) / quantum);
        table.counts_.push_back(static_cast<std::int16_t>(std::clamp(c, -32767.0, 32767.0)));
        table.max_error_m_ = std::max(table.max_error_m_, std::fabs(base + quantum * c - v));
    }
    table.route_.counts = table.counts_.data();
    table.route_.count = table.counts_.size();
    table.route_.spacing_m = step;
    table.route_.quantum_m = quantum;
    table.route_.base_elevation_m = base;
    table.route_.begin_m = profile.distance_m.front();
    return table;
}

RoadProfile RouteTable::profile() const {
    RoadProfile p;
    for (std::size_t i = 0; i < route_.count; ++i) {
        p.distance_m.push_back(route_.begin_m + route_.spacing_m * static_cast<double>(i));
        p.elevation_m.push_back(route_.elevation_m(i));
    }
    return p;
}

void RouteTable::check_fits_fixed_point() const {
    const double first = route_.elevation_m(0);
    double largest = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < route_.count; ++i) {
        const double rise = std::fabs(route_.elevation_m(i) - first);
        if (rise > largest) {
            largest = rise;
            at = i;
        }
    }
    const double x = route_.begin_m + route_.spacing_m * static_cast<double>(at);
    require_fixed_point_height(largest, "route: the elevation at x = " + text::format_number(x) + " m lies " +
                                            text::format_number(largest) + " m from the first sample's");
}

}  // namespace halftruck::host
