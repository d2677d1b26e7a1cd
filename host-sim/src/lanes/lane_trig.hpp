// Sine and cosine of W angles at once, as loops the compiler vectorises (host
// only): the pitch's (within pi/4 all at once) and the road's (a half-sine's
// phase, 0 to pi: reduced by quarter turns).
//
// Float: the core's own sin_cos (quantities.hpp), its polynomials, reduction
// and quadrants in the core's order as selects, so bit for bit the core's.
// Double: the core calls libm, which is not vector code; here Cephes' minimax
// polynomials of sin and cos on |r| <= pi/4, after the nearest quarter turn is
// taken off in three parts of pi/2 (Cody and Waite: exact for the few turns of
// a road's phase), within an ulp or so of libm's correctly rounded result. So
// a double lane's pitch and road may differ from the core's in the last bit:
// its verdicts are the core's unless a run's peak lies within about 1e-12 dB
// of the limit (tests/host/batched_limit_test.cpp).
#pragma once

#include <cstdint>

#include "halftruck/scalar/quantities.hpp"

namespace halftruck::host {

namespace lane_trig {

// Cephes' sin and cos on |x| <= pi/4, z = x^2.
[[gnu::always_inline]] inline double sin_near(double x, double z) {
    const double p =
        ((((1.58962301576546568060e-10 * z - 2.50507477628578072866e-8) * z + 2.75573136213857245213e-6) * z -
          1.98412698295895385996e-4) *
             z +
         8.33333333332211858878e-3) *
            z -
        1.66666666666666307295e-1;
    return x + x * z * p;
}
[[gnu::always_inline]] inline double cos_near(double z) {
    const double p =
        ((((-1.13585365213876817300e-11 * z + 2.08757008419747316778e-9) * z - 2.75573141792967388112e-7) *
              z +
          2.48015872888517045348e-5) *
             z -
         1.38888888888730564116e-3) *
            z +
        4.16666666666665929218e-2;
    return 1.0 - 0.5 * z + z * z * p;
}
// The core's float polynomials (quantities.hpp's sin_cos), the same operations.
[[gnu::always_inline]] inline float sin_near(float x, float z) {
    return ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * x + x;
}
[[gnu::always_inline]] inline float cos_near(float z) {
    return ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z * z -
           0.5f * z + 1.0f;
}

// The quadrant's sine and cosine from those of the rest: n mod 4 as selects.
template <typename T>
[[gnu::always_inline]] inline void quadrant(std::uint32_t n, T sr, T cr, T& s, T& c) {
    const std::uint32_t q = n & 3u;
    s = q == 0 ? sr : q == 1 ? cr : q == 2 ? -sr : -cr;
    c = q == 0 ? cr : q == 1 ? -sr : q == 2 ? -cr : sr;
}

// True when every lane's angle lies strictly within +-bound; otherwise (a NaN
// too) every lane by the core's sin_cos, and false.
template <int W, typename T>
[[gnu::always_inline]] inline bool all_within_else_core(const T* angle, T bound, T* s, T* c) {
    bool within = true;
    for (int l = 0; l < W; ++l) within &= angle[l] < bound && angle[l] > -bound;
    if (!within)
        for (int l = 0; l < W; ++l) sin_cos(angle[l], s[l], c[l]);
    return within;
}

}  // namespace lane_trig

// Each lane's pitch: within pi/4 all lanes at once, else lane by lane in the
// core's sin_cos (the truck's pitch never leaves it).
template <int W, typename T>
[[gnu::always_inline]] inline void lane_sin_cos(const T* angle, T* s, T* c) {
    // pi/4 in T: in float the core's own bound (quantities.hpp's 0.785398163f).
    constexpr T quarter_pi = static_cast<T>(0.78539816339744831);
    static_assert(static_cast<float>(0.78539816339744831) == 0.785398163f, "the core's float bound");
    if (!lane_trig::all_within_else_core<W>(angle, quarter_pi, s, c)) return;
    for (int l = 0; l < W; ++l) {
        const T z = angle[l] * angle[l];
        s[l] = lane_trig::sin_near(angle[l], z);
        c[l] = lane_trig::cos_near(z);
    }
}

// Any angle within kLaneTrigTurns radians (a road's phase is at most pi), so
// fewer than 2^20 quarter turns come off; a lane beyond, or NaN (never on a
// road the lanes run), by the core's sin_cos.
constexpr double kLaneTrigTurns = 1 << 20;

template <int W>
[[gnu::always_inline]] inline void lane_sin_cos_reduced(const double* angle, double* s, double* c) {
    if (!lane_trig::all_within_else_core<W>(angle, kLaneTrigTurns, s, c)) return;
    for (int l = 0; l < W; ++l) {
        const double x = angle[l];
        const double turns = x * 0.63661977236758134308;  // 2 / pi
        const auto n = static_cast<std::int32_t>(turns < 0.0 ? turns - 0.5 : turns + 0.5);
        const double fn = static_cast<double>(n);
        // pi/2 in three parts of 33 bits: n times each is exact for |n| < 2^20.
        const double r = ((x - fn * 1.57079632673412561417e+00) - fn * 6.07710050630396597660e-11) -
                         fn * 2.02226624871116645580e-21;
        const double z = r * r;
        lane_trig::quadrant(static_cast<std::uint32_t>(n), lane_trig::sin_near(r, z), lane_trig::cos_near(z),
                            s[l], c[l]);
    }
}

// The core's sin_cos(float) whole: within pi/4 its polynomials on the angle,
// beyond on the rest after its reduction, NaN and infinity to NaN.
template <int W>
[[gnu::always_inline]] inline void lane_sin_cos_reduced(const float* angle, float* s, float* c) {
    for (int l = 0; l < W; ++l) {
        const float a = angle[l];
        const float za = a * a;
        const float limit = 1.0e9f;
        const float x = a > limit ? limit : a < -limit ? -limit : a;
        const float turns = x * 0.636619772f;
        const float rounded = turns < 0.0f ? turns - 0.5f : turns + 0.5f;
        // NaN would make the conversion undefined: its lane takes the NaN below.
        const auto n = static_cast<std::int32_t>(rounded - rounded == 0.0f ? rounded : 0.0f);
        const float fn = static_cast<float>(n);
        const float r = ((x - fn * 1.5703125f) - fn * 4.83751296997e-4f) - fn * 7.54978995489e-8f;
        const float z = r * r;
        float sq, cq;
        lane_trig::quadrant(static_cast<std::uint32_t>(n), lane_trig::sin_near(r, z), lane_trig::cos_near(z),
                            sq, cq);
        const bool small = a < 0.785398163f && a > -0.785398163f;
        const bool finite = a - a == 0.0f;
        s[l] = !finite ? a - a : small ? lane_trig::sin_near(a, za) : sq;
        c[l] = !finite ? a - a : small ? lane_trig::cos_near(za) : cq;
    }
}

}  // namespace halftruck::host
