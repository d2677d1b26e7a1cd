// sin, cos, sqrt and log10 for Fixed<F>, in integer arithmetic only (no libm, no
// floating point), each with a bounded number of steps. Error bounds, tested
// against double over the whole input range (tests/core/fixed_math_test.cpp),
// in units of the result's resolution 2^-F ("ulp"):
//   sqrt:      at most 0.5 ulp (correctly rounded)
//   sin, cos:  at most 0.5 ulp + 2^-27 + |angle| 2^-30 (a Q30 polynomial after range
//              reduction by a Q30 2/pi, whose rounding grows with the angle; below
//              1/8 rad a shorter series in 32-bit products, within 0.5 ulp + 2^-28)
//   log10:     at most 0.5 ulp + 2^-26 (log2 by repeated squaring in Q30); where
//              the result is beyond the format (inputs below 0.01 in Q30, below
//              1e-8 in Q28) it saturates at kMinRaw through the overflow policy
#pragma once

#include <cstdint>

#include "halftruck/fixed_point/fixed_point.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {
namespace fixed_detail {

constexpr int kQ = 30;                                // working precision of the kernels
constexpr std::int64_t kOne = std::int64_t{1} << kQ;  // 1.0 in Q30
constexpr std::int64_t kHalfPi = 1686629713;          // pi/2 in Q30
constexpr std::int64_t kTwoOverPi = 683565276;        // 2/pi in Q30
constexpr std::int64_t kLog10Of2 = 323228497;         // log10(2) in Q30

// a >> shift, rounded to nearest (ties away from zero), never shifting a negative.
constexpr std::int64_t shift_round(std::int64_t a, int shift) {
    if (shift <= 0) return a;
    const bool negative = a < 0;
    const std::uint64_t m = negative ? 0 - static_cast<std::uint64_t>(a) : static_cast<std::uint64_t>(a);
    const std::uint64_t r = (m + (std::uint64_t{1} << (shift - 1))) >> shift;
    return negative ? -static_cast<std::int64_t>(r) : static_cast<std::int64_t>(r);
}

// Product of two Q30 values of magnitude below 4: fits in 64 bits.
constexpr std::int64_t mul_q30(std::int64_t a, std::int64_t b) {
    return shift_round(a * b, kQ);
}

// The same for values below 2 in magnitude (they fit 32 bits): one 32x32->64
// multiply, which a Cortex-M3 does in one instruction, where 64x64 needs a call.
constexpr std::int64_t mul_q30_small(std::int64_t a, std::int64_t b) {
    return shift_round(std::int64_t{static_cast<std::int32_t>(a)} * static_cast<std::int32_t>(b), kQ);
}

// 1/n in Q30, rounded: the series' divisions become multiplications.
constexpr std::int64_t inverse_q30(std::int64_t n) {
    return (kOne + n / 2) / n;
}

// sin and cos of x in Q30, |x| <= pi/4 + a little: Taylor terms through x^9 and
// x^10, whose next terms are below 2^-30 there.
// Every operand is below 1 in magnitude (|x| < 0.8, x2 < 0.65, each bracket in
// (0, 1]), so every product is one 32x32->64 multiply.
constexpr void sin_cos_q30(std::int64_t x, std::int64_t& s, std::int64_t& c) {
    const std::int64_t x2 = mul_q30_small(x, x);
    // Horner, with 1/(k(k+1)) factors: sin = x(1 - x2/6(1 - x2/20(1 - x2/42(1 - x2/72))))
    std::int64_t p = kOne - mul_q30_small(x2, inverse_q30(72));
    p = kOne - mul_q30_small(mul_q30_small(x2, p), inverse_q30(42));
    p = kOne - mul_q30_small(mul_q30_small(x2, p), inverse_q30(20));
    p = kOne - mul_q30_small(mul_q30_small(x2, p), inverse_q30(6));
    s = mul_q30_small(x, p);
    // cos = 1 - x2/2(1 - x2/12(1 - x2/30(1 - x2/56(1 - x2/90))))
    std::int64_t q = kOne - mul_q30_small(x2, inverse_q30(90));
    q = kOne - mul_q30_small(mul_q30_small(x2, q), inverse_q30(56));
    q = kOne - mul_q30_small(mul_q30_small(x2, q), inverse_q30(30));
    q = kOne - mul_q30_small(mul_q30_small(x2, q), inverse_q30(12));
    c = kOne - shift_round(mul_q30_small(x2, q), 1);
}

template <int F, typename O>
Fixed<F, O> from_q30(std::int64_t v) {
    return Fixed<F, O>::from_raw(static_cast<std::int32_t>(shift_round(v, kQ - F)));
}

// Products of Q30 magnitudes below 2 (32 bits), rounded: one 32x32->64 multiply.
constexpr std::uint32_t mul_u30(std::uint32_t a, std::uint32_t b) {
    return static_cast<std::uint32_t>((std::uint64_t{a} * b + (std::uint64_t{1} << 29)) >> 30);
}

// Small angles, |x| < 1/8 rad (a truck's pitch, so nearly every evaluation of
// the model): sin = x (1 - x2/6 (1 - x2/20)), cos = 1 - x2/2 (1 - x2/12 (1 - x2/30)),
// whose next terms (x^7/5040, x^8/40320) are below 2^-33 there. Magnitudes in
// Q30 below 2^30 (x < 2^27, x2 < 2^24, each bracket in (0, 1]): 32-bit products
// with one rounding each, so within 2^-28 before the final rounding to F bits,
// inside the bound the general path states. False (nothing written) otherwise.
template <int F, typename O>
bool small_sin_cos(Fixed<F, O> angle, Fixed<F, O>& sin_out, Fixed<F, O>& cos_out) {
    constexpr std::uint32_t limit = F >= 3 ? std::uint32_t{1} << (F - 3) : 0;  // 1/8 rad
    const std::int32_t raw = angle.raw();
    const std::uint32_t m =
        raw < 0 ? static_cast<std::uint32_t>(-std::int64_t{raw}) : static_cast<std::uint32_t>(raw);
    if (!(m < limit)) return false;
    constexpr std::uint32_t one = std::uint32_t{1} << 30;
    const std::uint32_t x = m << (30 - F);  // < 2^27
    const std::uint32_t x2 = mul_u30(x, x);
    std::uint32_t p = one - mul_u30(x2, (one + 10) / 20);
    p = one - mul_u30(mul_u30(x2, p), (one + 3) / 6);
    const std::uint32_t sin_m = mul_u30(x, p);
    std::uint32_t q = one - mul_u30(x2, (one + 15) / 30);
    q = one - mul_u30(mul_u30(x2, q), (one + 6) / 12);
    const std::uint32_t cos_m = one - ((mul_u30(x2, q) + 1) >> 1);
    constexpr int shift = 30 - F;
    const auto to_f = [](std::uint32_t v) {
        return static_cast<std::int32_t>(
            shift > 0 ? (v + (std::uint32_t{1} << (shift > 0 ? shift - 1 : 0))) >> shift : v);
    };
    const std::int32_t s = to_f(sin_m);
    sin_out = Fixed<F, O>::from_raw(raw < 0 ? -s : s);
    cos_out = Fixed<F, O>::from_raw(to_f(cos_m));
    return true;
}

template <int F, typename O>
void sin_cos(Fixed<F, O> angle, Fixed<F, O>& sin_out, Fixed<F, O>& cos_out) {
    if (small_sin_cos(angle, sin_out, cos_out)) return;
    // Quarter turns: angle * 2/pi in Q(F+30); |raw| < 2^31 and 2/pi < 2^30, so < 2^61.
    const std::int64_t turns = std::int64_t{angle.raw()} * kTwoOverPi;
    const std::int64_t quadrant = shift_round(turns, F + kQ);                    // nearest whole quarter turn
    const std::int64_t rest = turns - quadrant * (std::int64_t{1} << (F + kQ));  // |rest| <= 1/2 quarter turn
    const std::int64_t x = mul_q30_small(shift_round(rest, F), kHalfPi);         // back to radians, Q30
    std::int64_t s = 0, c = 0;
    sin_cos_q30(x, s, c);
    const int q = static_cast<int>(quadrant & 3);  // two's complement & 3 is the quadrant mod 4
    const std::int64_t sin_q30 = q == 0 ? s : q == 1 ? c : q == 2 ? -s : -c;
    const std::int64_t cos_q30 = q == 0 ? c : q == 1 ? -s : q == 2 ? -c : s;
    sin_out = from_q30<F, O>(sin_q30);
    cos_out = from_q30<F, O>(cos_q30);
}

template <int F, typename O>
Fixed<F, O> sqrt(Fixed<F, O> x) {
    if (x.raw() < 0) {
        O::overflow("sqrt of a negative", x.to_double(), 0.0);
        return Fixed<F, O>();
    }
    // sqrt(r / 2^F) = sqrt(r 2^F) / 2^F: the integer root of r << F is the result's raw value.
    const std::uint64_t n = static_cast<std::uint64_t>(x.raw()) << F;  // < 2^61
    std::uint64_t root = 0, rem = n;
    for (std::uint64_t bit = std::uint64_t{1} << 62; bit != 0; bit >>= 2) {
        if (bit > n) continue;
        if (rem >= root + bit) {
            rem -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
    }
    if (rem > root) ++root;  // n - root^2 > root means n is nearer (root + 1)^2
    return Fixed<F, O>::from_raw(static_cast<std::int32_t>(root));
}

template <int F, typename O>
Fixed<F, O> log10(Fixed<F, O> x) {
    if (x.raw() <= 0) {
        O::overflow("log10 of a value <= 0", x.to_double(), 0.0);
        return Fixed<F, O>::from_raw(Fixed<F, O>::kMinRaw);
    }
    // x = 2^e m with m in [1, 2): e from the highest set bit, m in Q30.
    const auto r = static_cast<std::uint64_t>(x.raw());
    int msb = 0;
    while ((r >> (msb + 1)) != 0) ++msb;  // at most 30 steps
    std::uint64_t m = msb <= kQ ? r << (kQ - msb) : r >> (msb - kQ);
    // log2(m) bit by bit: square m; past 2, halve it and that bit of the result is 1.
    std::int64_t frac = 0;
    for (int bit = 1; bit <= kQ; ++bit) {
        m = (m * m + (std::uint64_t{1} << (kQ - 1))) >> kQ;  // m < 2: m*m < 2^62
        if (m >= (std::uint64_t{2} << kQ)) {
            m >>= 1;
            frac |= std::int64_t{1} << (kQ - bit);
        }
    }
    const std::int64_t log2_q30 = (std::int64_t{msb} - F) * kOne + frac;  // |.| < 31 * 2^30
    // log2 * log10(2), rounded as mul_q30 would, but the product is split: it
    // reaches 30 * 2^30 * 2^28.3 > 2^63 for the small inputs of a format with 27
    // or more fraction bits. The result (|.| < 9.1 in Q30) saturates where the
    // format cannot hold it (below 0.01 in Q30, below 10^-8 in Q28).
    const bool negative = log2_q30 < 0;
    const auto mag = static_cast<std::uint64_t>(negative ? -log2_q30 : log2_q30);     // < 2^35
    const std::uint64_t whole = (mag >> kQ) * static_cast<std::uint64_t>(kLog10Of2);  // < 2^34
    const std::uint64_t part =
        ((mag & (kOne - 1)) * static_cast<std::uint64_t>(kLog10Of2) + (std::uint64_t{1} << (kQ - 1))) >>
        kQ;  // < 2^29
    const auto log10_q30 = static_cast<std::int64_t>(whole + part);
    return Fixed<F, O>::from_wide_raw(negative ? -log10_q30 : log10_q30, kQ, "log10");
}

}  // namespace fixed_detail

template <int F, typename O>
struct ScalarTraits<Fixed<F, O>> {
    using T = Fixed<F, O>;
    static constexpr const char* name = "fixed";
    using position = RoadPosition;  // no double arithmetic on an FPU-less target
    static constexpr double max_value = T::kMax;
    static T from_double(double v) { return T::from_double(v); }
    static constexpr double to_double(T v) { return v.to_double(); }
    static T sin(T v) {
        T s, c;
        fixed_detail::sin_cos(v, s, c);
        return s;
    }
    static T cos(T v) {
        T s, c;
        fixed_detail::sin_cos(v, s, c);
        return c;
    }
    static T sqrt(T v) { return fixed_detail::sqrt(v); }
    static T log10(T v) { return fixed_detail::log10(v); }
};

}  // namespace halftruck
