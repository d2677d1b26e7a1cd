// The types the core computes in, one per kind of physical quantity, for each
// scalar family. For double and float every quantity is that scalar. For fixed
// point one 32-bit format cannot hold the model: a 1 ms step moves a wheel by
// micrometres, while tire forces per unsprung mass reach 10^2 to 10^3 m/s^2 and
// tire stiffness per mass 5*10^3 1/s^2. So each quantity has its own format
// (docs/fixed-point.md gives the ranges and why), and the arithmetic between
// formats names its result: mul<Out>(a, b), to<Out>(a). For double and float
// those are the plain operators, so one algorithm serves every scalar.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/fixed_point/fixed_math.hpp"
#include "halftruck/fixed_point/fixed_point.hpp"
#include "halftruck/fixed_point/fixed_sum.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

// The fixed-point family, with its overflow policy (saturate, count, trap).
template <typename Overflow = SaturateOnOverflow>
struct FixedScalar {
    using overflow_policy = Overflow;
};

// double and float: every quantity is the scalar.
template <typename S>
struct Quantities {
    using length = S;       // m: displacements, travels, levers, road heights
    using ratio = S;        // rad and plain numbers of order one: angles, sin, cos
    using velocity = S;     // m/s and rad/s, the truck's speed included
    using accel = S;        // m/s^2 and rad/s^2; forces per mass
    using stiffness = S;    // 1/s^2: stiffness per mass
    using coefficient = S;  // 1/s, 1/m, s/m, mass ratios, road slope
    using time = S;         // s: the step and its fractions
    using square = S;       // (m/s^2)^2 and their sums
};

// Fraction bits and so range and resolution of each fixed-point quantity.
template <typename O>
struct Quantities<FixedScalar<O>> {
    using length = Fixed<27, O>;       // +-16 m, 7.5e-9 m
    using ratio = Fixed<28, O>;        // +-8, 3.7e-9
    using velocity = Fixed<25, O>;     // +-64 m/s (230 km/h), 3.0e-8 m/s
    using accel = Fixed<19, O>;        // +-4096 m/s^2, 1.9e-6 m/s^2
    using stiffness = Fixed<17, O>;    // +-16384 1/s^2, 7.6e-6
    using coefficient = Fixed<22, O>;  // +-512, 2.4e-7
    using time = Fixed<30, O>;         // +-2 s, 9.3e-10 s
    using square = FixedSum<24, O>;    // +-5.5e11 (m/s^2)^2, 6.0e-8
};

template <typename O>
struct ScalarTraits<FixedScalar<O>> {
    static constexpr const char* name = "fixed";
    using position = RoadPosition;  // no double arithmetic on an FPU-less target
};

template <int F, typename O>
struct ScalarTraits<FixedSum<F, O>> {
    static constexpr double max_value = FixedSum<F, O>::kMax;
    static FixedSum<F, O> from_double(double v) { return FixedSum<F, O>::from_double(v); }
    static constexpr double to_double(FixedSum<F, O> v) { return v.to_double(); }
};

// Any quantity as a double (for reports and host-side checks).
template <typename Q>
constexpr double as_double(Q v) {
    return ScalarTraits<Q>::to_double(v);
}

// Whether a value lies inside a quantity's range (checked before converting, so
// the check itself never saturates).
template <typename Q>
constexpr bool in_range(double v) {
    return is_finite(v) && v <= ScalarTraits<Q>::max_value && v >= -ScalarTraits<Q>::max_value;
}

// a * b in the format Out.
template <typename Out, typename A, typename B>
constexpr Out mul(A a, B b) {
    return a * b;
}
template <typename Out, int FA, int FB, typename O>
Out mul(Fixed<FA, O> a, Fixed<FB, O> b) {
    return Out::from_wide_raw(wide_product(a.raw(), b.raw()), FA + FB, "*");  // |.| < 2^62
}

// a / b in the format Out (b must not be zero; fixed point saturates if it is).
template <typename Out, typename A, typename B>
constexpr Out div(A a, B b) {
    return a / b;
}
template <typename Out, int FA, int FB, typename O>
Out div(Fixed<FA, O> a, Fixed<FB, O> b) {
    // a 2^(Fo + FB - FA) / b, rounded to nearest: the numerator's shift is at most
    // 30 + 30 bits on a magnitude below 2^31, so it is formed in 64 bits only when
    // it fits; otherwise the quotient cannot fit Out either.
    constexpr int shift = Out::kFracBits + FB - FA;
    static_assert(shift >= 0 && shift <= 32, "div: formats too far apart");
    if (b.raw() == 0) return Out::from_wide_raw(a.raw() >= 0 ? INT64_MAX : -INT64_MAX, 0, "/0");
    const bool negative = (a.raw() < 0) != (b.raw() < 0);
    const auto mag = [](std::int32_t v) {
        return v < 0 ? static_cast<std::uint64_t>(-std::int64_t{v}) : static_cast<std::uint64_t>(v);
    };
    const std::uint64_t num = mag(a.raw()) << shift;  // <= 2^63 (2^31 << 32 for a = -2^31)
    const std::uint64_t den = mag(b.raw());
    // Capped below 2^63 so that it converts and negates: a quotient that large
    // is far beyond Out, which saturates it the same way.
    const std::uint64_t quotient = (num + den / 2) / den;
    const std::uint64_t q = quotient > std::uint64_t{INT64_MAX} ? std::uint64_t{INT64_MAX} : quotient;
    const std::int64_t signed_q = negative ? -static_cast<std::int64_t>(q) : static_cast<std::int64_t>(q);
    return Out::from_wide_raw(signed_q, Out::kFracBits, "/");
}

// a in the format Out.
template <typename Out, typename A>
constexpr Out to(A a) {
    return a;
}
template <typename Out, int F, typename O>
Out to(Fixed<F, O> a) {
    return Out::from_wide_raw(a.raw(), F, "convert");
}

// a * a as a square.
template <typename Sq, typename A>
Sq square_of(A a) {
    return mul<Sq>(a, a);
}

// A sum divided by a count.
template <typename S>
S divided_by(S sum, std::size_t count) {
    return sum / static_cast<S>(count);
}
template <int F, typename O>
FixedSum<F, O> divided_by(FixedSum<F, O> sum, std::size_t count) {
    return sum.divided_by(count);
}

// Sine and cosine of one angle.
template <typename R>
void sin_cos(R angle, R& s, R& c) {
    s = ScalarTraits<R>::sin(angle);
    c = ScalarTraits<R>::cos(angle);
}
// Float: no libm call (the ECU's newlib sinf and cosf cost a call and a range
// reduction each). The nearest quarter turn n, the rest r = x - n pi/2 in three
// parts (Cody and Waite: n times each part is exact for |n| < 2^15, so r is
// within an ulp or two for |x| < 5*10^4 rad; beyond, where a float's own ulp is a
// hundredth of a radian, within a few ulps of |x|), and Cephes' minimax
// polynomials of sinf and cosf on |r| <= pi/4 (within 1 ulp there).
inline void sin_cos(float angle, float& s, float& c) {
    if (!(angle - angle == 0.0f)) {  // NaN or infinite
        s = c = angle - angle;
        return;
    }
    if (angle < 0.785398163f && angle > -0.785398163f) {  // |x| < pi/4 (the truck's pitch): no reduction
        const float z = angle * angle;
        s = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * angle + angle;
        c = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z * z -
            0.5f * z + 1.0f;
        return;
    }
    const float limit = 1.0e9f;  // keeps n inside an int32
    const float x = angle > limit ? limit : angle < -limit ? -limit : angle;
    const float turns = x * 0.636619772f;  // 2 / pi
    const auto n = static_cast<std::int32_t>(turns < 0.0f ? turns - 0.5f : turns + 0.5f);
    const float fn = static_cast<float>(n);
    const float r = ((x - fn * 1.5703125f) - fn * 4.83751296997e-4f) - fn * 7.54978995489e-8f;
    const float z = r * r;
    const float sr = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * r + r;
    const float cr =
        ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z * z - 0.5f * z +
        1.0f;
    switch (static_cast<std::uint32_t>(n) & 3u) {  // the quadrant, two's complement
        case 0:
            s = sr, c = cr;
            break;
        case 1:
            s = cr, c = -sr;
            break;
        case 2:
            s = -sr, c = -cr;
            break;
        default:
            s = -cr, c = sr;
            break;
    }
}

template <int F, typename O>
void sin_cos(Fixed<F, O> angle, Fixed<F, O>& s, Fixed<F, O>& c) {
    fixed_detail::sin_cos(angle, s, c);  // one range reduction for both
}

// The Runge-Kutta update y + h6 (k1 + 2 (k2 + k3) + k4). Fixed point sums the
// slopes in 64 bits, so the weighted sum may exceed the slope's format.
template <typename Y, typename H, typename K>
Y rk4_update(Y y, H h6, K k1, K k2, K k3, K k4) {
    return y + h6 * (k1 + K(2) * (k2 + k3) + k4);
}
template <int FY, int FH, int FK, typename O>
Fixed<FY, O> rk4_update(Fixed<FY, O> y, Fixed<FH, O> h6, Fixed<FK, O> k1, Fixed<FK, O> k2, Fixed<FK, O> k3,
                        Fixed<FK, O> k4) {
    // Each raw slope is below 2^31, so the sum is below 6 * 2^31 < 2^34, and h6
    // (a fraction of a second in Q30) is below 2^29: the product is below 2^63.
    const std::int64_t sum = std::int64_t{k1.raw()} + 2 * (std::int64_t{k2.raw()} + k3.raw()) + k4.raw();
    const std::int64_t h = h6.raw();
    const bool fits = h >= 0 && h < (std::int64_t{1} << 29);
    if (!fits) return y + Fixed<FY, O>::from_wide_raw(INT64_MAX, 0, "rk4 step too long");
    return y + Fixed<FY, O>::from_wide_raw(sum * h, FH + FK, "rk4");
}

}  // namespace halftruck
