// A distance along the road as a 64-bit integer of 2^-32 m: the position type of
// the float and fixed-point builds. Neither target has double-precision
// hardware (the M4F's FPU is single precision, the M3 has none), and a float's
// 24 bits cannot say on which side of a road's corner a truck 500 m down the road
// is. An integer can, at the cost of an add: +-2^31 m (2 147 km) at 2.3e-10 m.
//
// Set-up and reports convert explicitly from and to double: RoadPosition(x_m),
// static_cast<double>(p). NaN becomes a marker that converts back to NaN, and
// values beyond the range saturate to markers that convert back to infinities,
// so the roads' is_finite() checks still see them.
#pragma once

#include <cstdint>

#include "halftruck/fixed_point/fixed_point.hpp"

namespace halftruck {

class RoadPosition {
public:
    static constexpr int kFracBits = 32;
    static constexpr double kUnitsPerM = 4294967296.0;  // 2^32
    static constexpr std::int64_t kNan = INT64_MIN;
    static constexpr std::int64_t kInf = INT64_MAX;  // and -kInf

    constexpr RoadPosition() = default;
    explicit constexpr RoadPosition(double m) : units_(units_of(m)) {}
    static constexpr RoadPosition from_units(std::int64_t units) { return RoadPosition(units, 0); }

    explicit constexpr operator double() const {
        if (units_ == kNan) return __builtin_nan("");
        if (units_ == kInf) return __builtin_huge_val();
        if (units_ == -kInf) return -__builtin_huge_val();
        return static_cast<double>(units_) / kUnitsPerM;
    }
    constexpr std::int64_t units() const { return units_; }

    // Two's complement wrap, never undefined: positions stay far inside the range.
    friend constexpr RoadPosition operator+(RoadPosition a, RoadPosition b) {
        return from_units(static_cast<std::int64_t>(static_cast<std::uint64_t>(a.units_) +
                                                    static_cast<std::uint64_t>(b.units_)));
    }
    friend constexpr RoadPosition operator-(RoadPosition a, RoadPosition b) {
        return from_units(static_cast<std::int64_t>(static_cast<std::uint64_t>(a.units_) -
                                                    static_cast<std::uint64_t>(b.units_)));
    }
    friend constexpr RoadPosition operator-(RoadPosition a) { return RoadPosition() - a; }
    RoadPosition& operator+=(RoadPosition b) { return *this = *this + b; }
    RoadPosition& operator-=(RoadPosition b) { return *this = *this - b; }

    friend constexpr bool operator==(RoadPosition a, RoadPosition b) { return a.units_ == b.units_; }
    friend constexpr bool operator!=(RoadPosition a, RoadPosition b) { return a.units_ != b.units_; }
    friend constexpr bool operator<(RoadPosition a, RoadPosition b) { return a.units_ < b.units_; }
    friend constexpr bool operator>(RoadPosition a, RoadPosition b) { return a.units_ > b.units_; }
    friend constexpr bool operator<=(RoadPosition a, RoadPosition b) { return a.units_ <= b.units_; }
    friend constexpr bool operator>=(RoadPosition a, RoadPosition b) { return a.units_ >= b.units_; }

private:
    constexpr RoadPosition(std::int64_t units, int /*raw*/) : units_(units) {}

    static constexpr std::int64_t units_of(double m) {
        const double scaled = m * kUnitsPerM;
        if (!(scaled == scaled)) return kNan;
        if (scaled >= 9.2233720368547748e18) return kInf;  // 2^63: beyond the range
        if (scaled <= -9.2233720368547748e18) return -kInf;
        const double rounded = scaled < 0.0 ? scaled - 0.5 : scaled + 0.5;  // then truncate toward zero
        return static_cast<std::int64_t>(rounded);
    }

    std::int64_t units_ = 0;
};

// A span in a float, correctly rounded (as the double's conversion was): the
// integer's own conversion and an exact power-of-two scale, no double.
inline float position_to_float(RoadPosition span) {
    return static_cast<float>(span.units()) * (1.0f / 4294967296.0f);
}

// A span of at most 8 m in a fixed-point length (F <= 32 fraction bits), rounded.
template <int F, typename O>
Fixed<F, O> position_to_fixed(RoadPosition span) {
    constexpr int shift = RoadPosition::kFracBits - F;
    static_assert(shift > 0, "a length format finer than the position");
    // |span| <= 8 m: |units| <= 2^35, so the rounded raw value is below 2^(35 - shift) <= 2^31.
    const std::int64_t u = span.units();
    const std::int64_t raw = u < 0 ? -((-u + (std::int64_t{1} << (shift - 1))) >> shift)
                                   : (u + (std::int64_t{1} << (shift - 1))) >> shift;
    return Fixed<F, O>::from_raw(static_cast<std::int32_t>(raw));
}

// A span of the road (at most 8 m) in the length format L: one shift for fixed
// point, one int-to-float conversion for float; the double build's positions
// are doubles and convert as before.
template <typename L>
struct SpanIn;
template <>
struct SpanIn<double> {
    static double of(double span_m) { return span_m; }
    static double of(RoadPosition span) { return static_cast<double>(span); }
};
template <>
struct SpanIn<float> {
    static float of(double span_m) { return static_cast<float>(span_m); }
    static float of(RoadPosition span) { return position_to_float(span); }
};
template <int F, typename O>
struct SpanIn<Fixed<F, O>> {
    static Fixed<F, O> of(double span_m) { return Fixed<F, O>::from_double(span_m); }
    static Fixed<F, O> of(RoadPosition span) { return position_to_fixed<F, O>(span); }
};
template <typename L, typename P>
L span_in(P span) {
    return SpanIn<L>::of(span);
}

// A duration of at most 2 s in 2^-56 s: a step of 1 ms to 1e-17 of itself.
inline std::uint64_t duration_units(double dt_s) {
    const double scaled = dt_s * 72057594037927936.0;  // 2^56
    // NOLINTNEXTLINE(bugprone-incorrect-roundings): positive and bounded: +0.5 rounds.
    return scaled > 0.0 && scaled < 1.4e17 ? static_cast<std::uint64_t>(scaled + 0.5) : 0;
}

// A distance to 2^-64 m: whole units of the position and a 32-bit fraction of a
// unit. A step's distance is kept so, and the truck's position too, so that a
// run of steps ends within a unit of the double build's position (a step rounded
// to a unit would drift by up to half a unit a step, and a stage near an
// obstacle's corner would then land on its other side).
struct FineDistance {
    RoadPosition whole{};
    std::uint32_t fraction = 0;
};

// From double (set-up), rounded down to 2^-64 m.
inline FineDistance fine_distance(double m) {
    const double scaled = m * RoadPosition::kUnitsPerM;
    if (!(scaled > -9.2e18 && scaled < 9.2e18)) return {RoadPosition(m), 0};
    auto whole = static_cast<std::int64_t>(scaled);
    if (static_cast<double>(whole) > scaled) --whole;  // toward minus infinity
    const double rest = (scaled - static_cast<double>(whole)) * 4294967296.0;
    const double fraction = rest < 4294967295.0 ? rest : 4294967295.0;
    return {RoadPosition::from_units(whole), static_cast<std::uint32_t>(fraction > 0.0 ? fraction : 0.0)};
}

// x + d, the fraction carried into the units.
inline RoadPosition advanced_by(RoadPosition x, std::uint32_t& x_fraction, const FineDistance& d) {
    const std::uint64_t sum = std::uint64_t{x_fraction} + d.fraction;
    x_fraction = static_cast<std::uint32_t>(sum);
    return x + d.whole + RoadPosition::from_units(static_cast<std::int64_t>(sum >> 32));
}

// Half of a distance (the Runge-Kutta midpoint), exactly.
inline FineDistance half_of(const FineDistance& d) {
    const std::int64_t u = d.whole.units();
    const std::int64_t odd = u & 1;  // two's complement: the low bit of any sign
    return {RoadPosition::from_units((u - odd) / 2),
            static_cast<std::uint32_t>((d.fraction >> 1) | (static_cast<std::uint32_t>(odd) << 31))};
}

// Every build's positions lie on the same 2^-32 m grid: the truck steps there
// in integers (FineDistance), and the double build's road geometry (an obstacle's
// start, length and ramp, a route's window) is put on it at set-up. So the
// double, float and fixed builds compare the same numbers and take the same
// side of every corner and sample, even where a stage lands exactly on one.
inline double on_grid(double m) {
    return static_cast<double>(RoadPosition(m));
}
inline RoadPosition on_grid(RoadPosition p) {
    return p;
}
// A grid position in the build's position type.
inline void as_position(RoadPosition x, double& out) {
    out = static_cast<double>(x);
}
inline void as_position(RoadPosition x, RoadPosition& out) {
    out = x;
}

// The distance covered in a step of dt_units (duration_units()) at a speed, in
// integer arithmetic. Double positions: dt * v, as the double build always did.
inline double step_distance(double speed_mps, double dt_s) {
    return dt_s * speed_mps;
}
// Fixed point: |raw| < 2^31 times dt < 2^57 is a 96-bit product, formed from
// two 32x32->64 halves; in 2^-32 m it is that product >> (F + 24), with F - 8
// bits of fraction kept (the 32 bits dropped first are below 2^-64 m).
template <int F, typename O>
FineDistance step_distance(Fixed<F, O> speed_mps, std::uint64_t dt_units) {
    static_assert(F >= 9 && F <= 30, "a speed format of 9 to 30 fraction bits");
    constexpr int shift = F - 8;
    const std::int32_t raw = speed_mps.raw();
    const std::uint64_t m =
        raw < 0 ? static_cast<std::uint64_t>(-std::int64_t{raw}) : static_cast<std::uint64_t>(raw);
    const std::uint64_t high = m * (dt_units >> 32);         // < 2^56
    const std::uint64_t low = m * (dt_units & 0xFFFFFFFFu);  // < 2^63
    const std::uint64_t sum = high + (low >> 32);            // the product in 2^-(F + 24) m
    const auto whole = static_cast<std::int64_t>(sum >> shift);
    const auto fraction = static_cast<std::uint32_t>((sum << (32 - shift)) & 0xFFFFFFFFu);
    if (raw >= 0) return {RoadPosition::from_units(whole), fraction};
    // -(whole + fraction) = -(whole + 1) + (1 - fraction)
    if (fraction == 0) return {RoadPosition::from_units(-whole), 0};
    return {RoadPosition::from_units(-whole - 1), static_cast<std::uint32_t>(0 - fraction)};
}
// Float: the speed in 2^-24 m/s (exact for speeds above 2^-1 m/s, within 2^-25 m/s
// below; saturated at 128 m/s, 460 km/h), then as fixed point.
inline FineDistance step_distance(float speed_mps, std::uint64_t dt_units) {
    float scaled = speed_mps * 16777216.0f;
    if (!(scaled == scaled)) scaled = 0.0f;  // NaN: standing still
    const float limit = 2147483520.0f;       // the largest float below 2^31
    const float clamped = scaled > limit ? limit : scaled < -limit ? -limit : scaled;
    const std::int32_t raw = static_cast<std::int32_t>(clamped < 0.0f ? clamped - 0.5f : clamped + 0.5f);
    return step_distance(Fixed<24>::from_raw(raw), dt_units);
}

}  // namespace halftruck
