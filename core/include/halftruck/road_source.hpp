// Road elevation and slope along the road (spec section 8). One small value type
// for every kind of road, so the model steps without virtual calls or heap.
#pragma once

#include <cstddef>

#include "halftruck/compact_route.hpp"
#include "halftruck/scalar_traits.hpp"
#include "halftruck/span.hpp"

namespace halftruck {

template <typename T>
struct RoadPoint {
    T elevation_m;
    T slope;  // dr/dx, dimensionless
};

enum class RoadKind { flat, half_sine, trapezoid, profile, route };

enum class RoadStatus {
    ok,
    height_not_finite,
    length_not_positive,
    ramp_out_of_range,  // must satisfy 0 <= R <= L/2
    start_not_finite,
    profile_too_short,  // fewer than two samples
    profile_not_finite,
    profile_not_increasing,
    route_invalid,              // see check_route()
    route_window_out_of_range,  // must satisfy begin <= from < to <= end
};

constexpr const char* describe(RoadStatus s) {
    switch (s) {
        case RoadStatus::ok:
            return "ok";
        case RoadStatus::height_not_finite:
            return "height must be a finite number";
        case RoadStatus::length_not_positive:
            return "length must be finite and greater than zero";
        case RoadStatus::ramp_out_of_range:
            return "ramp must satisfy 0 <= ramp <= length/2";
        case RoadStatus::start_not_finite:
            return "start must be a finite number";
        case RoadStatus::profile_too_short:
            return "a profile needs at least two samples";
        case RoadStatus::profile_not_finite:
            return "a profile sample is not a finite number";
        case RoadStatus::profile_not_increasing:
            return "profile distances must be strictly increasing";
        case RoadStatus::route_invalid:
            return "the route's table or header is not valid";
        case RoadStatus::route_window_out_of_range:
            return "the route window must lie inside the route, from before to";
    }
    return "unknown";
}

// Everything measured along the road (x, an obstacle's start, length and ramp,
// a profile's distances) is in the scalar's position type P, and every decision
// about where on the road a wheel is gets taken there: so a float build puts a
// wheel on the same side of each corner as a double build. Heights, slopes and
// the values in between are in T.
template <typename T>
class RoadSource {
public:
    using P = Position<T>;

    static constexpr RoadSource flat() { return RoadSource(RoadKind::flat); }

    static constexpr RoadSource half_sine(T height_m, P length_m, P start_m) {
        RoadSource r(RoadKind::half_sine);
        r.height_m_ = height_m;
        r.length_m_ = length_m;
        r.start_m_ = start_m;
        return r;
    }

    static constexpr RoadSource trapezoid(T height_m, P length_m, P ramp_m, P start_m) {
        RoadSource r(RoadKind::trapezoid);
        r.height_m_ = height_m;
        r.length_m_ = length_m;
        r.ramp_m_ = ramp_m;
        r.start_m_ = start_m;
        return r;
    }

    // Samples stay owned by the caller and must outlive the road.
    // Evenly spaced samples (to 1e-9 of the spacing) are found by index, others
    // by binary search: both bounded, the first O(1).
    static RoadSource profile(Span<const P> distance_m, Span<const T> elevation_m) {
        RoadSource r(RoadKind::profile);
        r.distance_m_ = distance_m;
        r.elevation_m_ = elevation_m;
        const std::size_t n = distance_m.size();
        if (n >= 2) {
            const double first = static_cast<double>(distance_m[0]);
            const double step = (static_cast<double>(distance_m[n - 1]) - first) / static_cast<double>(n - 1);
            bool even = step > 0.0;
            for (std::size_t i = 0; even && i < n; ++i) {
                const double expected = first + step * static_cast<double>(i);
                const double x = static_cast<double>(distance_m[i]);
                even = x - expected <= 1e-9 * step && expected - x <= 1e-9 * step;
            }
            r.inverse_spacing_ = even ? 1.0 / step : 0.0;
        }
        return r;
    }

    // A window [from, to] of a compact route (caller-owned, must outlive the
    // road): inside it the route relative to its height at `from`, flat outside,
    // as a profile file cut to that stretch. The whole route: begin to end.
    static RoadSource route(const CompactRoute* route, P from_m, P to_m) {
        RoadSource r(RoadKind::route);
        r.route_ = route;
        r.start_m_ = from_m;
        r.length_m_ = to_m - from_m;
        if (route != nullptr && check_route(*route) == RouteStatus::ok)
            r.route_reference_m_ = route_height_at(*route, from_m).elevation_m;
        return r;
    }

    // Checks once, at set-up, what at() relies on; O(samples), never per step.
    RoadStatus check() const {
        switch (kind_) {
            case RoadKind::flat:
                return RoadStatus::ok;
            case RoadKind::half_sine:
            case RoadKind::trapezoid: {
                if (!finite(height_m_)) return RoadStatus::height_not_finite;
                if (!is_finite(static_cast<double>(length_m_)) || !(length_m_ > P(0)))
                    return RoadStatus::length_not_positive;
                if (!is_finite(static_cast<double>(start_m_))) return RoadStatus::start_not_finite;
                if (kind_ == RoadKind::trapezoid && (!is_finite(static_cast<double>(ramp_m_)) ||
                                                     ramp_m_ < P(0) || P(2) * ramp_m_ > length_m_))
                    return RoadStatus::ramp_out_of_range;
                return RoadStatus::ok;
            }
            case RoadKind::profile: {
                const std::size_t n = distance_m_.size();
                if (n < 2 || elevation_m_.size() != n) return RoadStatus::profile_too_short;
                for (std::size_t i = 0; i < n; ++i) {
                    if (!is_finite(static_cast<double>(distance_m_[i])) || !finite(elevation_m_[i]))
                        return RoadStatus::profile_not_finite;
                    if (i > 0 && !(distance_m_[i - 1] < distance_m_[i]))
                        return RoadStatus::profile_not_increasing;
                }
                return RoadStatus::ok;
            }
            case RoadKind::route:
                return route_check();
        }
        return RoadStatus::ok;
    }

    RoadPoint<T> at(P x_m) const {
        switch (kind_) {
            case RoadKind::flat:
                break;
            case RoadKind::half_sine:
                return half_sine_at(x_m);
            case RoadKind::trapezoid:
                return trapezoid_at(x_m);
            case RoadKind::profile:
                return profile_at(x_m);
            case RoadKind::route:
                return route_at(x_m);
        }
        return {lit<T>(0.0), lit<T>(0.0)};
    }

    // Where the road's features begin and end: for an obstacle its extent, for a
    // profile its first and last sample, for a route its window, for a flat road zero.
    P begin_m() const {
        if (kind_ == RoadKind::profile) return distance_m_[0];
        return kind_ == RoadKind::flat ? P(0) : start_m_;
    }
    P end_m() const {
        if (kind_ == RoadKind::profile) return distance_m_[distance_m_.size() - 1];
        return kind_ == RoadKind::flat ? P(0) : start_m_ + length_m_;
    }

    // Starts the truck at begin_m() (recorded roads) rather than before an obstacle.
    bool recorded() const { return kind_ == RoadKind::profile || kind_ == RoadKind::route; }
    RoadKind kind() const { return kind_; }
    T height_m() const { return height_m_; }
    P length_m() const { return length_m_; }
    P ramp_m() const { return ramp_m_; }
    P start_m() const { return start_m_; }
    std::size_t sample_count() const { return distance_m_.size(); }

private:
    explicit constexpr RoadSource(RoadKind kind) : kind_(kind) {}

    static bool finite(T v) { return is_finite(ScalarTraits<T>::to_double(v)); }

    static T narrow(P v) { return lit<T>(static_cast<double>(v)); }

    RoadPoint<T> half_sine_at(P x_m) const {
        const P u = x_m - start_m_;
        if (u < P(0) || u > length_m_) return {lit<T>(0.0), lit<T>(0.0)};
        const T k = lit<T>(3.14159265358979323846 / static_cast<double>(length_m_));  // wavenumber, rad/m
        const T phase = k * narrow(u);
        return {height_m_ * ScalarTraits<T>::sin(phase), height_m_ * k * ScalarTraits<T>::cos(phase)};
    }

    RoadPoint<T> trapezoid_at(P x_m) const {
        const P u = x_m - start_m_;
        const T zero = lit<T>(0.0);
        if (u < P(0) || u > length_m_) return {zero, zero};
        // A zero ramp is a rectangular step: the edges are jumps, stepped through.
        const T ramp = narrow(ramp_m_);
        if (u < ramp_m_) return {height_m_ * narrow(u) / ramp, height_m_ / ramp};
        if (u > length_m_ - ramp_m_) return {height_m_ * narrow(length_m_ - u) / ramp, -height_m_ / ramp};
        return {height_m_, zero};
    }

    RoadPoint<T> profile_at(P x_m) const {
        const std::size_t n = distance_m_.size();
        const T base = elevation_m_[0];  // elevations are relative to the first sample
        if (!(x_m > distance_m_[0])) return {lit<T>(0.0), lit<T>(0.0)};
        if (!(x_m < distance_m_[n - 1])) return {elevation_m_[n - 1] - base, lit<T>(0.0)};
        std::size_t lo = 0;
        std::size_t hi = n - 1;
        if (inverse_spacing_ > 0.0) {
            // Even spacing: the index directly, then nudged by one where rounding put it astray.
            const double u = static_cast<double>(x_m - distance_m_[0]) * inverse_spacing_;
            std::size_t k = u <= 0.0 ? 0 : static_cast<std::size_t>(u);
            if (k > n - 2) k = n - 2;
            if (k > 0 && x_m < distance_m_[k]) --k;
            if (k + 2 < n && !(x_m < distance_m_[k + 1])) ++k;
            lo = k;
            hi = k + 1;
        }
        // Binary search for distance[lo] <= x < distance[hi]: at most 64 halvings.
        for (int guard = 0; guard < 64 && hi - lo > 1; ++guard) {
            const std::size_t mid = lo + (hi - lo) / 2;
            if (distance_m_[mid] <= x_m)
                lo = mid;
            else
                hi = mid;
        }
        const T dx = lit<T>(static_cast<double>(distance_m_[hi] - distance_m_[lo]));
        const T slope = (elevation_m_[hi] - elevation_m_[lo]) / dx;
        const T along = lit<T>(static_cast<double>(x_m - distance_m_[lo]));
        return {elevation_m_[lo] - base + slope * along, slope};
    }

    RoadStatus route_check() const {
        if (route_ == nullptr || check_route(*route_) != RouteStatus::ok) return RoadStatus::route_invalid;
        const P from = start_m_;
        const P to = start_m_ + length_m_;
        const double slack = 1e-9 * route_->spacing_m;  // a window computed from sample indices
        if (!is_finite(static_cast<double>(from)) || !is_finite(static_cast<double>(to)) || !(from < to) ||
            static_cast<double>(from) < route_->begin_m - slack ||
            static_cast<double>(to) > route_->end_m() + slack)
            return RoadStatus::route_window_out_of_range;
        return RoadStatus::ok;
    }

    RoadPoint<T> route_at(P x_m) const {
        if (!(x_m > start_m_)) return {lit<T>(0.0), lit<T>(0.0)};
        const bool beyond = !(x_m < start_m_ + length_m_);
        const RouteHeight h = route_height_at(*route_, beyond ? start_m_ + length_m_ : x_m);
        return {lit<T>(h.elevation_m - route_reference_m_), lit<T>(beyond ? 0.0 : h.slope)};
    }

    RoadKind kind_;
    T height_m_ = lit<T>(0.0);
    P length_m_ = P(0);
    P ramp_m_ = P(0);
    P start_m_ = P(0);
    Span<const P> distance_m_{};
    Span<const T> elevation_m_{};
    double inverse_spacing_ = 0.0;         // 1 / spacing of evenly spaced samples, else 0
    const CompactRoute* route_ = nullptr;  // route: the table; its window is start_m_, length_m_
    double route_reference_m_ = 0.0;       // route: the height at the window's start
};

}  // namespace halftruck
