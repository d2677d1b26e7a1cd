// The road under W wheels at once (host only): RoadSource::at() for each lane's
// wheel, its operations in its order, written as selects over the lanes so the
// compiler vectorises them (a profile's samples from each wheel's kept cell). Flat roads,
// half-sine and trapezoid obstacles, and evenly spaced profiles (the ISO 8608
// roads, recorded surveys); a route or an unevenly spaced profile is left to
// each lane's own at() (together() false). A half-sine's sine and cosine come
// from lane_trig.hpp: the core's own in float, so float lanes see the core's
// road bit for bit; within an ulp of libm's in double.
#pragma once

#include <cstdint>

#include "halftruck/road/road_source.hpp"
#include "lanes/lane_trig.hpp"

namespace halftruck::host {

// A position along the road in metres, as RoadSource converts it (positions
// in lanes are finite: never the NaN and infinity codes of RoadPosition).
inline double lane_metres(double x) {
    return x;
}
inline double lane_metres(RoadPosition x) {
    return static_cast<double>(x.units()) * (1.0 / RoadPosition::kUnitsPerM);  // exact: a power of two
}

// a or b, both evaluated: no branch in a loop over lanes (GCC 12 keeps a
// loop with || scalar).
inline bool either(bool a, bool b) {
    return (static_cast<int>(a) | static_cast<int>(b)) != 0;
}

template <typename S, int W>
class LaneRoadLookup {
public:
    using P = Position<S>;
    using L = typename Quantities<S>::length;
    using C = typename Quantities<S>::coefficient;
    using R = typename Quantities<S>::ratio;

    void setup(const RoadSource<S>& road) {
        kind_ = road.kind();
        shape_ = road.shape();
        const P longest_local = P(8.0);  // RoadSource::fits_length
        fits_ =
            kind_ == RoadKind::trapezoid ? shape_.ramp_m <= longest_local : shape_.length_m <= longest_local;
        const std::size_t n = shape_.distance_m.size();
        together_ = kind_ == RoadKind::flat || kind_ == RoadKind::half_sine || kind_ == RoadKind::trapezoid ||
                    (kind_ == RoadKind::profile && shape_.inverse_spacing > 0.0 && n >= 2 && n < (1u << 30));
        // Evenly spaced samples lie within 1e-9 of the spacing of their places,
        // so every span is shorter than 8 m (RoadSource's short formula) when
        // the spacing is, with this margin; otherwise each lane chooses.
        short_spans_ =
            together_ && kind_ == RoadKind::profile && 1.0 / shape_.inverse_spacing < 8.0 * (1.0 - 1e-6);
    }

    // Whether at() takes these lanes together.
    bool together() const { return together_; }

    // The profile's cell each lane's wheel was last in (one for the front
    // wheels, one for the rear): a wheel moves millimetres a step, a cell is
    // centimetres, so most lookups find their cell here instead of gathering
    // it. The cell of a position is unique (d[k] <= x < d[k+1]), so the samples
    // are the core's either way. Empty at first; kept across runs of one road
    // (a new road needs new cells).
    struct Cells {
        alignas(64) double d_lo[W], d_hi[W];
        alignas(64) L e_lo[W], e_hi[W];
        Cells() {
            for (int l = 0; l < W; ++l) {
                d_lo[l] = __builtin_huge_val();  // no position lies in [inf, -inf)
                d_hi[l] = -__builtin_huge_val();
                e_lo[l] = e_hi[l] = lit<L>(0.0);
            }
        }
    };

    // The elevation and slope under the wheels at x[0..W).
    [[gnu::always_inline]] inline void at(const P* x, L* elevation, C* slope, Cells& cells) const {
        switch (kind_) {
            case RoadKind::half_sine:
                return fits_ ? half_sine<true>(x, elevation, slope) : half_sine<false>(x, elevation, slope);
            case RoadKind::trapezoid:
                return fits_ ? trapezoid<true>(x, elevation, slope) : trapezoid<false>(x, elevation, slope);
            case RoadKind::profile:
                return short_spans_ ? profile<true>(x, elevation, slope, cells)
                                    : profile<false>(x, elevation, slope, cells);
            case RoadKind::flat:
            case RoadKind::route:  // not together(): the caller looks each lane up
                break;
        }
        for (int l = 0; l < W; ++l) {
            elevation[l] = lit<L>(0.0);
            slope[l] = lit<C>(0.0);
        }
    }

private:
    using Shape = typename RoadSource<S>::Shape;

    static double ratio(P a, P b) { return lane_metres(a) / lane_metres(b); }  // RoadSource::ratio_of

    template <bool Fits>
    [[gnu::always_inline]] inline void half_sine(const P* x, L* elevation, C* slope) const {
        const Shape s = shape_;
        // Most of a run is before or after the hump: with every wheel off it,
        // the road is flat there and the sines are not needed.
        int on = 0;
        for (int l = 0; l < W; ++l) {
            const P u = x[l] - s.start_m;
            on |= either(u<P(0), u> s.length_m) ? 0 : 1;
        }
        if (on == 0) {
            for (int l = 0; l < W; ++l) {
                elevation[l] = lit<L>(0.0);
                slope[l] = lit<C>(0.0);
            }
            return;
        }
        alignas(64) R phase[W], sin_phase[W], cos_phase[W];
        for (int l = 0; l < W; ++l) {
            const P u = x[l] - s.start_m;
            phase[l] = Fits ? mul<R>(s.wavenumber, span_in<L>(u))
                            : lit<R>(3.14159265358979323846 * ratio(u, s.length_m));
        }
        lane_sin_cos_reduced<W>(phase, sin_phase, cos_phase);
        for (int l = 0; l < W; ++l) {
            const P u = x[l] - s.start_m;
            const bool off = either(u<P(0), u> s.length_m);
            elevation[l] = off ? lit<L>(0.0) : mul<L>(s.height_m, sin_phase[l]);
            slope[l] = off ? lit<C>(0.0) : mul<C>(s.slope_scale, cos_phase[l]);
        }
    }

    template <bool Fits>
    [[gnu::always_inline]] inline R ramp_fraction(const Shape& s, P u) const {
        return Fits ? div<R>(span_in<L>(u), s.ramp_length) : lit<R>(ratio(u, s.ramp_m));
    }

    template <bool Fits>
    [[gnu::always_inline]] inline void trapezoid(const P* x, L* elevation, C* slope) const {
        const Shape s = shape_;
        for (int l = 0; l < W; ++l) {
            const P u = x[l] - s.start_m;
            const bool off = either(u<P(0), u> s.length_m);
            const bool rising = u < s.ramp_m;
            const bool falling = u > s.length_m - s.ramp_m;
            // A zero ramp divides by zero here, in a value neither edge takes.
            const L up = mul<L>(s.height_m, ramp_fraction<Fits>(s, u));
            const L down = mul<L>(s.height_m, ramp_fraction<Fits>(s, s.length_m - u));
            elevation[l] = off ? lit<L>(0.0) : rising ? up : falling ? down : s.height_m;
            slope[l] = off ? lit<C>(0.0) : rising ? s.slope_scale : falling ? -s.slope_scale : lit<C>(0.0);
        }
    }

    // RoadSource::profile_at_m for evenly spaced samples: the index directly,
    // nudged by one each way as there (for a wheel that left its cell), then
    // the cell's interpolation.
    template <bool ShortSpans>
    [[gnu::always_inline]] inline void profile(const P* x, L* elevation, C* slope, Cells& c) const {
        const Shape s = shape_;
        const double* d = s.distance_m.data();
        const L* e = s.elevation_m.data();
        const auto n = static_cast<std::int32_t>(s.distance_m.size());
        const double first = d[0], last_m = d[n - 1];
        const L base = e[0];
        const L last = e[n - 1] - base;
        const bool level_out = s.end_grade == 0.0;
        alignas(64) double x_at[W];
        alignas(64) std::int64_t moved[W];  // as wide as a position: the loop vectorises
        for (int l = 0; l < W; ++l) {
            x_at[l] = lane_metres(x[l]);
            const bool inside = (x_at[l] > first) & (x_at[l] < last_m);
            const bool in_cell = (c.d_lo[l] <= x_at[l]) & (x_at[l] < c.d_hi[l]);
            moved[l] = (inside & !in_cell) ? 1 : 0;
        }
        for (int l = 0; l < W; ++l) {
            if (!moved[l]) continue;
            const double u = (x_at[l] - first) * s.inverse_spacing;
            std::int32_t k = u <= 0.0 ? 0 : static_cast<std::int32_t>(u);
            if (k > n - 2) k = n - 2;
            if (k > 0 && x_at[l] < d[k]) --k;
            if (k + 2 < n && !(x_at[l] < d[k + 1])) ++k;
            c.d_lo[l] = d[k];
            c.d_hi[l] = d[k + 1];
            c.e_lo[l] = e[k];
            c.e_hi[l] = e[k + 1];
        }
        const double* d_lo = c.d_lo;
        const double* d_hi = c.d_hi;
        const L* e_lo = c.e_lo;
        const L* e_hi = c.e_hi;
        for (int l = 0; l < W; ++l) {
            const double x_m = x_at[l];
            const double span = d_hi[l] - d_lo[l];
            const L rise = e_hi[l] - e_lo[l];
            L inside_elevation;
            C inside_slope;
            {
                const L dx = lit<L>(span);
                const L along = lit<L>(x_m - d_lo[l]);
                inside_elevation = e_lo[l] - base + mul<L>(rise, div<R>(along, dx));
                inside_slope = div<C>(rise, dx);
            }
            if (!ShortSpans && !(span <= 8.0)) {
                const R fraction = lit<R>((x_m - d_lo[l]) / span);
                inside_elevation = e_lo[l] - base + mul<L>(rise, fraction);
                inside_slope = lit<C>(ScalarTraits<L>::to_double(rise) / span);
            }
            // Beyond the last sample: level, or the run-out grade for kRunOutM.
            const double past = x_m - last_m;
            const bool far = !(past < RoadSource<S>::kRunOutM);
            const double run_m = far ? RoadSource<S>::kRunOutM : past;
            const L out_elevation = level_out ? last : last + lit<L>(s.end_grade * run_m);
            const C out_slope = far ? lit<C>(0.0) : level_out ? lit<C>(0.0) : lit<C>(s.end_grade);
            const bool before = !(x_m > first);
            const bool after = !(x_m < last_m);
            elevation[l] = before ? lit<L>(0.0) : after ? out_elevation : inside_elevation;
            slope[l] = before ? lit<C>(0.0) : after ? out_slope : inside_slope;
        }
    }

    RoadKind kind_ = RoadKind::flat;
    Shape shape_{};
    bool fits_ = false, short_spans_ = false, together_ = true;
};

}  // namespace halftruck::host
