// The frequency weightings of ISO 2631-1:1997 (Annex A): Wk (vertical, seated),
// Wd (horizontal) and We (rotational), as a cascade of second-order sections.
//
// The analog definition (Annex A, Table A.2) is the product of
//   band limiting, high pass  Hh(s) = s^2 / (s^2 + w1 s / Q1 + w1^2)
//   band limiting, low pass   Hl(s) = w2^2 / (s^2 + w2 s / Q1 + w2^2)      Q1 = 1/sqrt(2)
//   a-v transition            Ht(s) = (w4^2 / w3) (s + w3) / (s^2 + w4 s / Q4 + w4^2)
//   upward step (Wk only)     Hs(s) = (s^2 + w5 s / Q5 + w5^2) / (s^2 + w6 s / Q6 + w6^2)
// (wi = 2 pi fi). Each factor becomes one digital section by the bilinear
// transform prewarped at the factor's own pole frequency (so each section has the
// analog's poles exactly where it matters most), designed once, in double, at
// initialisation for the model's step; the running filter is in the scalar.
//
// The running form. A 0.4 Hz high pass at 1 kHz has its poles 0.0018 from z = 1:
// written as y = b.x - a1 y1 - a2 y2, its gain at low frequency rests on
// 1 + a1 + a2 = 6.3e-6, which a float's a1 (ulp 2.4e-7) holds to 3 %. So every
// section runs as
//   y = b0 (x - x1) - b2 (x1 - x2) + zs x1 + y1 + a2 (y1 - y2) - ps y1
// with zs = b0 + b1 + b2 and ps = 1 + a1 + a2, both worked out in closed form
// without cancellation (zs = 4 n0 / A0, ps = 4 d0 / A0 of the bilinear sums), so
// the sums that set the gain below the poles are held to the scalar's relative
// precision. (Algebraically this is Direct Form I.)
//
// Fixed point: samples in the acceleration format (Q19, +-4096 m/s^2),
// coefficients b0, b2, zs in Q28 (|.| <= 4 is checked at design), a2 and ps in Q30
// (|.| < 2), and the output history y1, y2 of each section in 64 bits (Q47,
// +-65536 m/s^2, resolution 7e-15 m/s^2): the feedback products are 32 x 64 bits,
// formed as two 32 x 32 -> 64 multiplies on the magnitude. Headroom: every
// product b.dx is exact in Q47 (|b| <= 4, |dx| <= 8192 m/s^2: below 2^61 raw);
// a section's output is at most the l1 norm of its impulse response times its
// input's bound, and that norm is below 4 for every section of Wk, Wd and We at
// 1 ms (2.43 for the high pass: tests/core/frequency_weighting_test.cpp), so the
// states keep a factor 4 of headroom over any input the sample format holds; every add saturates and
// counts (the family's overflow policy), never wraps.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/base/setup_code.hpp"
#include "halftruck/scalar/quantities.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

// The parameters of a weighting (ISO 2631-1:1997, Table A.2). f3 = 0: no a-v
// transition; f5 = 0: no upward step.
struct WeightingParams {
    double f1_hz;  // band limiting, high pass
    double f2_hz;  // band limiting, low pass
    double f3_hz;  // a-v transition: zero
    double f4_hz;  // a-v transition: poles
    double q4;
    double f5_hz;  // upward step: zeros
    double q5;
    double f6_hz;  // upward step: poles
    double q6;
};

inline constexpr double kBandLimitQ = 0.70710678118654752;  // Q1 = Q2 = 1/sqrt(2): Butterworth

// Wk: vertical vibration of a seated person (z on the seat surface), health and comfort.
inline constexpr WeightingParams kWeightingWk{0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91};
// Wd: horizontal vibration (x, y on the seat surface).
inline constexpr WeightingParams kWeightingWd{0.4, 100.0, 2.0, 2.0, 0.63, 0.0, 0.0, 0.0, 0.0};
// We: rotational vibration (roll, pitch, yaw on the seat surface), in rad/s^2.
inline constexpr WeightingParams kWeightingWe{0.4, 100.0, 1.0, 1.0, 0.63, 0.0, 0.0, 0.0, 0.0};

// Table 1 of ISO 2631-1: the multiplying factor of pitch on a seat for comfort, m/rad.
inline constexpr double kPitchFactorMPerRad = 0.40;

enum class WeightingStatus {
    ok,
    bad_step,           // the step is not a positive finite number
    step_too_long,      // the 100 Hz band limit is at or above half the sampling rate
    bad_parameters,     // a frequency or Q of the weighting is not positive and finite
    coefficient_range,  // a designed coefficient does not fit the fixed-point formats
};

constexpr const char* weighting_status_name(WeightingStatus s) {
    switch (s) {
        case WeightingStatus::ok:
            return "ok";
        case WeightingStatus::bad_step:
            return "bad_step";
        case WeightingStatus::step_too_long:
            return "step_too_long";
        case WeightingStatus::bad_parameters:
            return "bad_parameters";
        case WeightingStatus::coefficient_range:
            return "coefficient_range";
    }
    return "unknown";
}

// One digital section in the running form above (double: the design).
struct WeightingSection {
    double b0, b2, zs;  // numerator: b1 = zs - b0 - b2
    double a2, ps;      // denominator 1 + a1 z^-1 + a2 z^-2: a1 = ps - 1 - a2
};

inline constexpr std::size_t kMaxWeightingSections = 4;

// The design in double: the sections of a weighting at the step dt_s into out;
// count is how many (4 for Wk, 3 for Wd and We).
struct WeightingDesign {
    WeightingStatus status = WeightingStatus::bad_parameters;
    std::size_t count = 0;
    WeightingSection sections[kMaxWeightingSections] = {};
};

namespace weighting_detail {

constexpr double kPi = 3.14159265358979323846;

constexpr bool positive(double v) {
    return is_finite(v) && v > 0.0;
}

// tan(x) for 0 < x < pi/2 (the prewarping's argument, half a pole's angle
// a step: below pi/2 wherever the design accepts the step), from the Taylor
// series of sine and cosine, without libm: an ECU's libm tangent brings its
// argument reduction for any double along (5 KiB of the M3's flash). Terms
// to x^27: the first left out is below 3e-21 of the sum at pi/2; the sums'
// rounding is a few ulps, grown by 1 / cos x in the quotient near pi/2
// (against libm's tan: within 3.6e-15 of it for x up to 1.55, a 4.9 ms step's
// band limit; a few ulps, 2e-16, at the 1 ms step's arguments).
HALFTRUCK_SETUP inline double tan_of(double x) {
    const double xx = x * x;
    double sin_sum = 0.0, cos_sum = 0.0, term_s = x, term_c = 1.0;
    for (int k = 0; k < 14; ++k) {
        sin_sum += term_s;
        cos_sum += term_c;
        term_s *= -xx / static_cast<double>((2 * k + 2) * (2 * k + 3));
        term_c *= -xx / static_cast<double>((2 * k + 1) * (2 * k + 2));
    }
    return sin_sum / cos_sum;
}

// (n2 s^2 + n1 s + n0) / (s^2 + d1 s + d0) by the bilinear transform
// s = c (1 - z^-1) / (1 + z^-1), prewarped at the poles' natural frequency.
HALFTRUCK_SETUP inline WeightingSection bilinear(double n2, double n1, double n0, double d1, double d0,
                                                 double dt_s) {
    const double wp = __builtin_sqrt(d0);
    const double c = wp / tan_of(0.5 * wp * dt_s);
    const double cc = c * c;
    const double a0 = cc + d1 * c + d0;
    WeightingSection s{};
    s.b0 = (n2 * cc + n1 * c + n0) / a0;
    s.b2 = (n2 * cc - n1 * c + n0) / a0;
    s.zs = 4.0 * n0 / a0;
    s.a2 = (cc - d1 * c + d0) / a0;
    s.ps = 4.0 * d0 / a0;
    return s;
}

}  // namespace weighting_detail

HALFTRUCK_SETUP inline WeightingDesign design_weighting(const WeightingParams& w, double dt_s) {
    using weighting_detail::bilinear;
    using weighting_detail::kPi;
    using weighting_detail::positive;
    WeightingDesign d;
    if (!positive(dt_s)) {
        d.status = WeightingStatus::bad_step;
        return d;
    }
    const bool has_transition = w.f3_hz != 0.0;
    const bool has_step = w.f5_hz != 0.0;
    if (!positive(w.f1_hz) || !positive(w.f2_hz) || !(w.f1_hz < w.f2_hz) ||
        (has_transition && (!positive(w.f3_hz) || !positive(w.f4_hz) || !positive(w.q4))) ||
        (has_step && (!positive(w.f5_hz) || !positive(w.q5) || !positive(w.f6_hz) || !positive(w.q6)))) {
        d.status = WeightingStatus::bad_parameters;
        return d;
    }
    if (!(w.f2_hz * dt_s < 0.5)) {
        d.status = WeightingStatus::step_too_long;
        return d;
    }
    const double w1 = 2.0 * kPi * w.f1_hz, w2 = 2.0 * kPi * w.f2_hz;
    d.sections[d.count++] = bilinear(1.0, 0.0, 0.0, w1 / kBandLimitQ, w1 * w1, dt_s);
    d.sections[d.count++] = bilinear(0.0, 0.0, w2 * w2, w2 / kBandLimitQ, w2 * w2, dt_s);
    if (has_transition) {
        const double w3 = 2.0 * kPi * w.f3_hz, w4 = 2.0 * kPi * w.f4_hz;
        d.sections[d.count++] = bilinear(0.0, w4 * w4 / w3, w4 * w4, w4 / w.q4, w4 * w4, dt_s);
    }
    if (has_step) {
        const double w5 = 2.0 * kPi * w.f5_hz, w6 = 2.0 * kPi * w.f6_hz;
        d.sections[d.count++] = bilinear(1.0, w5 / w.q5, w5 * w5, w6 / w.q6, w6 * w6, dt_s);
    }
    d.status = WeightingStatus::ok;
    return d;
}

// The arithmetic of a section in each scalar: samples, coefficients, the output
// history (state) and the products between them.
template <typename S>
struct WeightingArithmetic {
    using sample = typename Quantities<S>::accel;
    using coefficient = S;  // b0, b2, zs
    using feedback = S;     // a2, ps
    using state = S;        // y1, y2

    static constexpr bool fits(double /*b*/, double /*a*/) { return true; }
    static coefficient coefficient_of(double v) { return lit<S>(v); }
    static feedback feedback_of(double v) { return lit<S>(v); }
    static state product(coefficient b, sample x) { return b * x; }
    static state feedback_product(feedback a, state y) { return a * y; }
    static sample sample_of(state y) { return y; }
};

template <typename O>
struct WeightingArithmetic<FixedScalar<O>> {
    using sample = typename Quantities<FixedScalar<O>>::accel;  // Q19
    using coefficient = Fixed<28, O>;                           // +-8, checked to +-4
    using feedback = Fixed<30, O>;                              // +-2
    using state = FixedSum<47, O>;                              // +-65536 m/s^2
    static_assert(sample::kFracBits + coefficient::kFracBits == state::kFracBits, "b x is exact in Q47");

    // |b| <= 4 keeps every product b dx below 2^61 raw; |a| < 2 fits Q30.
    static constexpr bool fits(double b, double a) { return b <= 4.0 && a < 1.999999; }
    static coefficient coefficient_of(double v) { return coefficient::from_double(v); }
    static feedback feedback_of(double v) { return feedback::from_double(v); }
    static state product(coefficient b, sample x) {
        return state::from_wide_raw(wide_product(b.raw(), x.raw()), state::kFracBits, "weighting b x");
    }
    // a y in Q47: a (32 bits, Q30) times y (64 bits, Q47). With y = hi 2^32 + lo
    // (hi signed, lo unsigned), a y 2^-30 = 4 a hi + (a lo + 2^29) 2^-30, rounded
    // half up: a signed and a mixed 32 x 32 product, no magnitudes (cheaper on
    // the M3 than the magnitudes' products and negations).
    static state feedback_product(feedback a, state y) {
        const std::int64_t hi = static_cast<std::int32_t>(y.raw() >> 32);
        const std::int64_t lo = static_cast<std::int64_t>(static_cast<std::uint32_t>(y.raw()));
        const std::int64_t high = a.raw() * hi;  // |.| < 2^62
        constexpr std::int64_t kLimit = INT64_MAX >> 3;
        if (high > kLimit || high < -kLimit)  // |a y| beyond the state's range: saturate and count
            return state::from_wide_raw(high < 0 ? -INT64_MAX : INT64_MAX, state::kFracBits - 1,
                                        "weighting a y");
        const std::int64_t low = (a.raw() * lo + (std::int64_t{1} << 29)) >> 30;  // |.| < 2^33
        return state::from_wide_raw(high * 4 + low, state::kFracBits, "weighting a y");
    }
    static sample sample_of(state y) {
        return sample::from_wide_raw(y.raw(), state::kFracBits, "weighting y");
    }
};

// A weighting's coefficients in the scalar family S, designed once for a step
// (design()) and only read while filtering: one set serves any number of
// running filters of that step (WeightingHistory), so an ECU keeps one copy.
template <typename S>
class WeightingCoefficients {
public:
    using Arith = WeightingArithmetic<S>;
    using Coefficient = typename Arith::coefficient;
    using Feedback = typename Arith::feedback;
    struct Section {
        Coefficient b0, b2, zs;
        Feedback a2, ps;
    };

    // Not ready (no sections) unless the status is ok. Set-up: once per step.
    HALFTRUCK_SETUP WeightingStatus design(const WeightingParams& w, double dt_s) {
        count_ = 0;
        dt_s_ = 0.0;
        const WeightingDesign d = design_weighting(w, dt_s);
        if (d.status != WeightingStatus::ok) return d.status;
        for (std::size_t i = 0; i < d.count; ++i) {
            const WeightingSection& s = d.sections[i];
            const double b = max_of(abs_of(s.b0), max_of(abs_of(s.b2), abs_of(s.zs)));
            const double a = max_of(abs_of(s.a2), abs_of(s.ps));
            if (!Arith::fits(b, a)) return WeightingStatus::coefficient_range;
        }
        for (std::size_t i = 0; i < d.count; ++i) {
            const WeightingSection& s = d.sections[i];
            sections_[i] = {Arith::coefficient_of(s.b0), Arith::coefficient_of(s.b2),
                            Arith::coefficient_of(s.zs), Arith::feedback_of(s.a2), Arith::feedback_of(s.ps)};
        }
        count_ = static_cast<std::uint8_t>(d.count);
        dt_s_ = dt_s;
        return WeightingStatus::ok;
    }

    bool ready() const { return count_ > 0; }
    std::size_t sections() const { return count_; }
    double dt_s() const { return dt_s_; }  // the step designed for (0 when not ready)
    const Section& at(std::size_t i) const { return sections_[i]; }

    // The coefficients as the scalar holds them, back in double (for tests and
    // reports: the response the running filter really has).
    WeightingSection section(std::size_t i) const {
        const Section& c = sections_[i < count_ ? i : 0];
        return {as_double(c.b0), as_double(c.b2), as_double(c.zs), as_double(c.a2), as_double(c.ps)};
    }

private:
    Section sections_[kMaxWeightingSections] = {};
    double dt_s_ = 0.0;
    std::uint8_t count_ = 0;
};

// The state of one running weighting filter: each section's last two inputs
// and outputs, nothing else (96 bytes in fixed point, 64 in float). step()
// filters one sample with a set of coefficients, in O(sections).
template <typename S>
class WeightingHistory {
public:
    using Arith = WeightingArithmetic<S>;
    using G = typename Arith::sample;
    using State = typename Arith::state;

    // Back to rest: every section's history zero.
    void reset() {
        for (std::size_t i = 0; i < kMaxWeightingSections; ++i) hist_[i] = Section{};
    }

    // At rest as if x had always come in: where the first section is the band
    // limit's high pass (zs = 0: no output for a constant), its inputs x and
    // every output zero, so that gravity in a first reading (a measured
    // accelerometer) is not a step of 9.81 m/s^2 ringing for seconds.
    // Otherwise at rest (reset()).
    void settle(const WeightingCoefficients<S>& coefficients, G x) {
        reset();
        if (coefficients.sections() == 0 || !(as_double(coefficients.at(0).zs) == 0.0)) return;
        hist_[0].x1 = x;
        hist_[0].x2 = x;
    }

    // One sample in, the weighted sample out (zero with coefficients not ready).
    G step(const WeightingCoefficients<S>& coefficients, G x) {
        const std::size_t n = coefficients.sections();
        for (std::size_t i = 0; i < n; ++i) {
            const typename WeightingCoefficients<S>::Section& c = coefficients.at(i);
            Section& h = hist_[i];
            // The history's part first, so that only b0 (x - x1) waits for this
            // sample: the sections' chain is a subtraction, a product and a sum
            // each (the host's step pays a third of what the sum in order cost).
            const State past =
                Arith::product(c.zs, h.x1) - Arith::product(c.b2, h.x1 - h.x2) + h.y1 +
                (Arith::feedback_product(c.a2, h.y1 - h.y2) - Arith::feedback_product(c.ps, h.y1));
            const State y = Arith::product(c.b0, x - h.x1) + past;
            h.x2 = h.x1;
            h.x1 = x;
            h.y2 = h.y1;
            h.y1 = y;
            x = Arith::sample_of(y);
        }
        return n > 0 ? x : lit<G>(0.0);
    }

private:
    struct Section {  // zero: value-initialised, no code at start-up
        G x1{}, x2{};
        State y1{}, y2{};
    };
    Section hist_[kMaxWeightingSections] = {};
};

// A weighting filter running in the scalar family S that owns its
// coefficients: initialize() designs them, step() filters one sample.
template <typename S>
class FrequencyWeighting {
public:
    using G = typename WeightingHistory<S>::G;

    WeightingStatus initialize(const WeightingParams& w, double dt_s) {
        const WeightingStatus status = coefficients_.design(w, dt_s);
        reset();
        return status;
    }

    // Back to rest: every section's history zero.
    void reset() { history_.reset(); }

    // One sample in, the weighted sample out (zero while not initialised).
    G step(G x) { return history_.step(coefficients_, x); }

    bool ready() const { return coefficients_.ready(); }
    std::size_t sections() const { return coefficients_.sections(); }
    WeightingSection section(std::size_t i) const { return coefficients_.section(i); }
    const WeightingCoefficients<S>& coefficients() const { return coefficients_; }

private:
    WeightingCoefficients<S> coefficients_{};
    WeightingHistory<S> history_{};
};

}  // namespace halftruck
