// Road elevation and slope along the road (spec section 8). One small value type
// for every kind of road, so the model steps without virtual calls or heap.
#pragma once

#include <cstddef>

#include "halftruck/base/span.hpp"
#include "halftruck/road/compact_route.hpp"
#include "halftruck/road/route_grade.hpp"
#include "halftruck/road/route_lookup.hpp"
#include "halftruck/scalar/quantities.hpp"
#include "halftruck/scalar/road_position.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

template <typename S>
struct RoadPoint {
    typename Quantities<S>::length elevation_m;
    typename Quantities<S>::coefficient slope;  // dr/dx, dimensionless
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
    height_out_of_range,        // beyond what the scalar's length format holds (fixed point)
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
        case RoadStatus::height_out_of_range:
            return "the road's heights leave the fixed-point range (+-8 m of a window's start line)";
    }
    return "unknown";
}

// Everything measured along the road (x, an obstacle's start, length and ramp,
// a route's window) is in the scalar's position type P, and every decision
// about where on the road a wheel is gets taken there: so a float build puts a
// wheel on the same side of each corner as a double build. Heights are lengths
// of the scalar family S, slopes its coefficients. Set-up takes metres as
// doubles (obstacles, profile distances); a route's window is given in P; an
// obstacle's geometry and a route's window are put on the positions' 2^-32 m
// grid (on_grid, road_position.hpp) in every build, the double one included.
template <typename S>
class RoadSource {
public:
    using P = Position<S>;
    using L = typename Quantities<S>::length;
    using C = typename Quantities<S>::coefficient;
    using R = typename Quantities<S>::ratio;

    static constexpr RoadSource flat() { return RoadSource(RoadKind::flat); }

    static constexpr RoadSource half_sine(L height_m, double length_m, double start_m) {
        RoadSource r(RoadKind::half_sine);
        r.height_m_ = height_m;
        r.length_m_ = on_grid(P(length_m));
        r.start_m_ = on_grid(P(start_m));
        // The wavenumber and h k once, here: no double arithmetic per evaluation
        // (an M4F's FPU is single precision, an M3 has none).
        const double k = length_m > 0.0 ? 3.14159265358979323846 / length_m : 0.0;
        r.wavenumber_ = in_range<C>(k) ? lit<C>(k) : lit<C>(0.0);
        r.slope_scale_ = in_range<C>(k * ScalarTraits<L>::to_double(height_m))
                             ? lit<C>(k * ScalarTraits<L>::to_double(height_m))
                             : lit<C>(0.0);
        return r;
    }

    static constexpr RoadSource trapezoid(L height_m, double length_m, double ramp_m, double start_m) {
        RoadSource r(RoadKind::trapezoid);
        r.height_m_ = height_m;
        r.length_m_ = on_grid(P(length_m));
        r.ramp_m_ = on_grid(P(ramp_m));
        r.start_m_ = on_grid(P(start_m));
        const double slope = ramp_m > 0.0 ? ScalarTraits<L>::to_double(height_m) / ramp_m : 0.0;
        r.slope_scale_ = in_range<C>(slope) ? lit<C>(slope) : lit<C>(0.0);
        r.ramp_length_ = in_range<L>(ramp_m) ? lit<L>(ramp_m) : lit<L>(0.0);
        return r;
    }

    // Samples stay owned by the caller and must outlive the road.
    // Evenly spaced samples (to 1e-9 of the spacing) are found by index, others
    // by binary search: both bounded, the first O(1).
    static RoadSource profile(Span<const double> distance_m, Span<const L> elevation_m) {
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
    // road), seen as the truck feels it: relative to the line its run-up climbs
    // on (route_grade.hpp), so a constant grade is level road and a crest a
    // gentle curve. Before `from` the road continues that line (level here);
    // beyond `to` it continues the grade it runs out on, for kRunOutM, then
    // level: no kink at either cut that the truck would never meet. The whole
    // route: begin to end. Set-up, so compiled for size ([[gnu::cold]]: soft
    // double on the ECUs; 1.6 KiB less flash on the M3 with route_extent_m()
    // and route_lookup.hpp's set-up).
    [[gnu::cold]] static RoadSource route(const CompactRoute* route, P from_m, P to_m) {
        RoadSource r(RoadKind::route);
        r.route_ = route;
        r.start_m_ = on_grid(from_m);
        r.length_m_ = on_grid(to_m) - r.start_m_;
        if (route != nullptr && check_route(*route) == RouteStatus::ok) {
            const double from = static_cast<double>(r.start_m_);
            const double to = static_cast<double>(r.start_m_ + r.length_m_);
            const std::size_t first = nearest_sample(*route, from), end = nearest_sample(*route, to);
            const RouteChord run_up = run_up_chord(*route, first);
            r.start_grade_ = run_up.grade(*route);
            if (end > first) r.end_grade_ = run_out_chord(*route, first, end).grade(*route) - r.start_grade_;
            if constexpr (integer_positions(P{})) {
                // The heights in the model's formats (route_lookup.hpp).
                r.route_grid_ = RouteGrid::of(*route);
                if (r.route_grid_.ok())
                    r.route_heights_ = RouteHeights<L, C>::of(
                        *route, r.route_grid_,
                        RouteWindow{r.start_m_, r.start_m_ + r.length_m_, run_up.rise, run_up.span,
                                    r.start_grade_, end > first, r.end_grade_});
            } else {
                r.route_reference_m_ = route_height_at(*route, r.start_m_).elevation_m;
                if (end > first) {
                    // At the route's last sample when the window ends there (or, by
                    // the window check's slack, a little beyond), as the integer
                    // grid's last cell has it.
                    const double last_m = route->end_m();
                    const double end_height = route_height_at(*route, to < last_m ? to : last_m).elevation_m;
                    r.end_height_m_ = end_height - r.route_reference_m_ - r.start_grade_ * (to - from);
                }
            }
        }
        return r;
    }

    // The largest height of a route window as route_at() gives it (the run-out
    // included), in metres: for a set-up check of the fixed-point range.
    // Integer positions: as their lookup computes it (route_lookup.hpp).
    // O(samples of the window).
    [[gnu::cold]] double route_extent_m() const {
        if (kind_ != RoadKind::route || route_ == nullptr) return 0.0;
        if constexpr (integer_positions(P{})) {
            if (!route_grid_.ok()) return __builtin_huge_val();
            return route_heights_.extent_m(*route_, route_grid_, start_m_, start_m_ + length_m_);
        } else {
            const double from = static_cast<double>(start_m_), to = from + static_cast<double>(length_m_);
            const std::size_t first = nearest_sample(*route_, from), end = nearest_sample(*route_, to);
            double most = 0.0;
            for (std::size_t i = first; i <= end; ++i) {
                const double x = route_->begin_m + route_->spacing_m * static_cast<double>(i);
                const double h =
                    route_->quantum_m * route_->counts[i] - route_reference_m_ - start_grade_ * (x - from);
                if (h > most) most = h;
                if (-h > most) most = -h;
            }
            const double out = end_height_m_ + end_grade_ * kRunOutM;
            if (out > most) most = out;
            if (-out > most) most = -out;
            return most;
        }
    }

    // How far beyond its end a route window continues its run-out grade.
    static constexpr double kRunOutM = kRouteRunOutM;

    // A profile that continues, beyond its last sample, with this grade for
    // kRunOutM, then level (the spec's profile is level beyond its last
    // sample): for a stretch seen as the monitor sees a route window, on its
    // run-up grade (the host's --follow-grade). Set-up only.
    RoadSource& with_run_out_grade(double grade) {
        if (kind_ == RoadKind::profile && is_finite(grade)) end_grade_ = grade;
        return *this;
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
                                                     ramp_m_ < P(0) || ramp_m_ + ramp_m_ > length_m_))
                    return RoadStatus::ramp_out_of_range;
                return RoadStatus::ok;
            }
            case RoadKind::profile: {
                const std::size_t n = distance_m_.size();
                if (n < 2 || elevation_m_.size() != n) return RoadStatus::profile_too_short;
                for (std::size_t i = 0; i < n; ++i) {
                    if (!is_finite(distance_m_[i]) || !finite(elevation_m_[i]))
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

    // Small enough to inline into the model's evaluation: a flat road costs a
    // comparison, a route one call; the other roads are looked up out of line.
    RoadPoint<S> at(P x_m) const {
        if (kind_ == RoadKind::flat) return {lit<L>(0.0), lit<C>(0.0)};
        if (kind_ == RoadKind::route) return route_at(x_m);
        return feature_at(x_m);
    }

    // The same, for one wheel that keeps its last cell of a route (integer
    // positions; route_lookup.hpp's RouteCellCache, caller-owned, empty at
    // first and for each new road): the same values, and where the wheel is
    // still in that cell a test, the fraction and the height instead of the
    // window's bounds and the cell's search. Other roads and the double build
    // ignore it.
    using WheelCache = RouteCellCache<L, C>;
    RoadPoint<S> at(P x_m, WheelCache& cache) const {
        if (kind_ == RoadKind::flat) return {lit<L>(0.0), lit<C>(0.0)};
        if (kind_ == RoadKind::route) return route_at(x_m, cache);
        return feature_at(x_m);
    }

    // Where the road's features begin and end: for an obstacle its extent, for a
    // profile its first and last sample, for a route its window, for a flat road zero.
    P begin_m() const {
        if (kind_ == RoadKind::profile) return P(distance_m_[0]);
        return kind_ == RoadKind::flat ? P(0) : start_m_;
    }
    P end_m() const {
        if (kind_ == RoadKind::profile) return P(distance_m_[distance_m_.size() - 1]);
        return kind_ == RoadKind::flat ? P(0) : start_m_ + length_m_;
    }

    // What at() computes from, read only: for a host-side lookup of many wheels
    // at once (host-sim's lanes) that does at()'s operations in at()'s order.
    struct Shape {
        L height_m = lit<L>(0.0);
        C wavenumber = lit<C>(0.0), slope_scale = lit<C>(0.0);
        L ramp_length = lit<L>(0.0);
        P length_m = P(0), ramp_m = P(0), start_m = P(0);
        Span<const double> distance_m{};
        Span<const L> elevation_m{};
        double inverse_spacing = 0.0, end_grade = 0.0;
    };
    Shape shape() const {
        return {height_m_, wavenumber_, slope_scale_, ramp_length_,     length_m_, ramp_m_,
                start_m_,  distance_m_, elevation_m_, inverse_spacing_, end_grade_};
    }

    // Starts the truck at begin_m() (recorded roads) rather than before an obstacle.
    bool recorded() const { return kind_ == RoadKind::profile || kind_ == RoadKind::route; }
    RoadKind kind() const { return kind_; }
    L height_m() const { return height_m_; }
    P length_m() const { return length_m_; }
    P ramp_m() const { return ramp_m_; }
    P start_m() const { return start_m_; }
    std::size_t sample_count() const { return distance_m_.size(); }

private:
    explicit constexpr RoadSource(RoadKind kind) : kind_(kind) {}

    template <typename Q>
    static bool finite(Q v) {
        return is_finite(ScalarTraits<Q>::to_double(v));
    }

    // An obstacle's local coordinate (metres from its start, at most its length)
    // in the model's length type: the one conversion out of the position type.
    L local(P u) const { return span_in<L>(u); }

    // Spans up to 8 m (half the fixed-point length range) are worked out in the
    // model's types; longer ones (rare: a long hump, sparse samples) in double.
    static bool fits_length(P span_m) { return span_m <= kLongestLocal; }
    static constexpr P kLongestLocal = P(8.0);
    static double ratio_of(P a, P b) { return static_cast<double>(a) / static_cast<double>(b); }

    R ramp_fraction(P u) const {
        if (fits_length(ramp_m_)) return div<R>(local(u), ramp_length_);
        return lit<R>(ratio_of(u, ramp_m_));
    }

    [[gnu::noinline]] RoadPoint<S> feature_at(P x_m) const {
        switch (kind_) {
            case RoadKind::flat:
                break;
            case RoadKind::half_sine:
                return half_sine_at(x_m);
            case RoadKind::trapezoid:
                return trapezoid_at(x_m);
            case RoadKind::profile:
                return profile_at(x_m);
            case RoadKind::route:  // at() looks it up
                break;
        }
        return {lit<L>(0.0), lit<C>(0.0)};
    }

    RoadPoint<S> half_sine_at(P x_m) const {
        const P u = x_m - start_m_;
        if (u < P(0) || u > length_m_) return {lit<L>(0.0), lit<C>(0.0)};
        R sin_phase, cos_phase;
        const R phase = fits_length(length_m_) ? mul<R>(wavenumber_, local(u))
                                               : lit<R>(3.14159265358979323846 * ratio_of(u, length_m_));
        sin_cos(phase, sin_phase, cos_phase);
        return {mul<L>(height_m_, sin_phase), mul<C>(slope_scale_, cos_phase)};
    }

    RoadPoint<S> trapezoid_at(P x_m) const {
        const P u = x_m - start_m_;
        const L zero = lit<L>(0.0);
        if (u < P(0) || u > length_m_) return {zero, lit<C>(0.0)};
        // A zero ramp is a rectangular step: the edges are jumps, stepped through.
        if (u < ramp_m_) return {mul<L>(height_m_, ramp_fraction(u)), slope_scale_};
        if (u > length_m_ - ramp_m_) return {mul<L>(height_m_, ramp_fraction(length_m_ - u)), -slope_scale_};
        return {height_m_, lit<C>(0.0)};
    }

    RoadPoint<S> profile_at(P x) const { return profile_at_m(static_cast<double>(x)); }

    // In double, where the samples are (a profile is the host's road, or a
    // target's test road; an ECU's road is a route).
    RoadPoint<S> profile_at_m(double x_m) const {
        const std::size_t n = distance_m_.size();
        const L base = elevation_m_[0];  // elevations are relative to the first sample
        if (!(x_m > distance_m_[0])) return {lit<L>(0.0), lit<C>(0.0)};
        if (!(x_m < distance_m_[n - 1])) {
            const L last = elevation_m_[n - 1] - base;
            if (end_grade_ == 0.0) return {last, lit<C>(0.0)};
            const double past = static_cast<double>(x_m - distance_m_[n - 1]);
            if (!(past < kRunOutM)) return {last + lit<L>(end_grade_ * kRunOutM), lit<C>(0.0)};
            return {last + lit<L>(end_grade_ * past), lit<C>(end_grade_)};
        }
        std::size_t lo = 0;
        std::size_t hi = n - 1;
        if (inverse_spacing_ > 0.0) {
            // Even spacing: the index directly, then nudged by one where rounding put it astray.
            const double u = (x_m - distance_m_[0]) * inverse_spacing_;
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
        // Differences of positions in the position type, the rest in the model's.
        const double span = distance_m_[hi] - distance_m_[lo];
        const L rise = elevation_m_[hi] - elevation_m_[lo];
        if (!(span <= 8.0)) {  // as fits_length()
            const double dx = span;
            const R fraction = lit<R>((x_m - distance_m_[lo]) / dx);
            return {elevation_m_[lo] - base + mul<L>(rise, fraction),
                    lit<C>(ScalarTraits<L>::to_double(rise) / dx)};
        }
        const L dx = lit<L>(span);
        const L along = lit<L>(x_m - distance_m_[lo]);
        return {elevation_m_[lo] - base + mul<L>(rise, div<R>(along, dx)), div<C>(rise, dx)};
    }

    RoadStatus route_check() const {
        if (route_ == nullptr || check_route(*route_) != RouteStatus::ok) return RoadStatus::route_invalid;
        if (integer_positions(start_m_) && !route_grid_.ok()) return RoadStatus::route_invalid;
        const P from = start_m_;
        const P to = start_m_ + length_m_;
        const double slack = 1e-9 * route_->spacing_m;  // a window computed from sample indices
        if (!is_finite(static_cast<double>(from)) || !is_finite(static_cast<double>(to)) || !(from < to) ||
            static_cast<double>(from) < route_->begin_m - slack ||
            static_cast<double>(to) > route_->end_m() + slack)
            return RoadStatus::route_window_out_of_range;
        return RoadStatus::ok;
    }

    // Inside the window the route relative to the line of its run-up through
    // its start; before it zero; beyond it the run-out (route()). Integer
    // positions: as a wheel's first lookup (route_moved), no cell kept.
    RoadPoint<S> route_at(double x_m) const {
        if (!(x_m > start_m_)) return {lit<L>(0.0), lit<C>(0.0)};
        const P end = start_m_ + length_m_;
        if (!(x_m < end)) return route_run_out(x_m - end);
        return route_inside(x_m);
    }
    RoadPoint<S> route_at(RoadPosition x) const {
        WheelCache none;
        return route_moved(x, none);
    }

    // Whether the build's positions are integers (and need the route's grid).
    static constexpr bool integer_positions(double) { return false; }
    static constexpr bool integer_positions(RoadPosition) { return true; }

    // The double build: in double, as the route's own lookup does.
    RoadPoint<S> route_run_out(double past) const {
        if (!(past < kRunOutM)) return {lit<L>(end_height_m_ + end_grade_ * kRunOutM), lit<C>(0.0)};
        return {lit<L>(end_height_m_ + end_grade_ * past), lit<C>(end_grade_)};
    }
    RoadPoint<S> route_inside(double x_m) const {
        const RouteHeight h = route_height_at(*route_, x_m);
        // A level run-up (most windows, every level route): no line to take out.
        if (start_grade_ == 0.0) return {lit<L>(h.elevation_m - route_reference_m_), lit<C>(h.slope)};
        const double along = x_m - start_m_;
        return {lit<L>(h.elevation_m - route_reference_m_ - start_grade_ * along),
                lit<C>(h.slope - start_grade_)};
    }
    // Integer positions: in the model's formats (route_lookup.hpp), the line
    // and the run-out included.
    RoadPoint<S> route_run_out(RoadPosition past) const {
        if (!(past < kRunOut)) return {route_heights_.far_height(), lit<C>(0.0)};
        return {route_heights_.run_out_height(split_past(past)), route_heights_.run_out_slope()};
    }
    // A wheel with a cache (at(x, cache)): still in its cell, or looked up anew.
    RoadPoint<S> route_at(double x_m, WheelCache&) const { return route_at(x_m); }
    RoadPoint<S> route_at(RoadPosition x, WheelCache& cache) const {
        const auto rem = static_cast<std::uint64_t>((x - cache.from).units());
        if (rem < cache.width) {
            const std::uint32_t f = route_grid_.fraction_inside(static_cast<std::uint32_t>(rem));
            return {route_heights_.elevation(cache.cell, f), cache.slope};
        }
        return route_moved(x, cache);
    }
    // A wheel that left its cell, or a lookup without a cache (route_at(x)):
    // looked up in full, the cell kept when it lies inside the window whole and
    // its slope is exact. Out of line: once in a few steps.
    [[gnu::noinline]] RoadPoint<S> route_moved(RoadPosition x, WheelCache& cache) const {
        if (!(x > start_m_)) return {lit<L>(0.0), lit<C>(0.0)};
        const RoadPosition end = start_m_ + length_m_;
        if (!(x < end)) return route_run_out(x - end);
        RouteGrid::CellSpan span;
        const RouteCell at = route_grid_.cell(x, span);
        const auto cell = route_heights_.cell(*route_, at.index);
        const L elevation = route_heights_.elevation(cell, at.fraction_q30);
        const C slope = route_heights_.slope(cell);
        const bool inside = span.from > start_m_ && !(span.from + RoadPosition::from_units(span.width) > end);
        cache.width = 0;
        if (inside && RouteHeights<L, C>::keeps(slope)) {
            cache.from = span.from;
            cache.width = span.width;
            cache.cell = cell;
            cache.slope = slope;
        }
        return {elevation, slope};
    }
    static constexpr P kRunOut = P(kRouteRunOutM);

    RoadKind kind_;
    L height_m_ = lit<L>(0.0);
    C wavenumber_ = lit<C>(0.0);   // half-sine: pi / length, rad/m
    C slope_scale_ = lit<C>(0.0);  // half-sine: h pi / length; trapezoid: h / ramp
    L ramp_length_ = lit<L>(0.0);  // trapezoid: the ramp in the length type
    P length_m_ = P(0);
    P ramp_m_ = P(0);
    P start_m_ = P(0);
    Span<const double> distance_m_{};
    Span<const L> elevation_m_{};
    double inverse_spacing_ = 0.0;         // 1 / spacing of evenly spaced samples, else 0
    const CompactRoute* route_ = nullptr;  // route: the table; its window is start_m_, length_m_
    double route_reference_m_ = 0.0;       // route, double positions: the height at the window's start
    double start_grade_ = 0.0;             // route: the grade of its run-up, taken out
    double end_height_m_ = 0.0;            // route, double positions: the height at its end, as seen
    double end_grade_ = 0.0;               // route, profile: the run-out grade beyond its end, as seen
    RouteGrid route_grid_{};               // route, integer positions: the sample grid
    RouteHeights<L, C> route_heights_{};   // and heights from the window's start in the model's formats
};

}  // namespace halftruck
