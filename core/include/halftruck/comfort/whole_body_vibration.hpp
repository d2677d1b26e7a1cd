// The measures of ISO 2631-1:1997 on a frequency-weighted acceleration, beside
// the RCL: the overall weighted RMS aw (6.4.1), the running RMS with linear
// integration over tau = 1 s and its maximum, the MTVV (6.3.1), the vibration
// dose value VDV = (integral of aw^4 dt)^(1/4) in m/s^1.75 (6.3.2), the crest
// factor (peak |aw| / aw, 6.2.1) and the comfort reaction of Annex C.
//
// The running RMS is the RCL's ring buffer (running_rms.hpp) fed the weighted
// samples; the sums of squares and of fourth powers are RunSum's (exact 64-bit
// in fixed point, blocked and compensated in float). The limit test, like the
// RCL's, compares the window's sum of squares with entries x A_limit^2.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/comfort/comfort_metric.hpp"
#include "halftruck/comfort/frequency_weighting.hpp"
#include "halftruck/comfort/running_rms.hpp"
#include "halftruck/scalar/quantities.hpp"
#include "halftruck/scalar/run_sum.hpp"

namespace halftruck {

// ISO 2631-1 Annex C's comfort reactions to the overall weighted RMS. The
// annex's bands overlap (0.315-0.63, 0.5-1, 0.8-1.6, 1.25-2.5 m/s^2, above 2):
// a value is named by the most severe band it lies in, so each band starts at
// its own lower bound: below 0.315 not uncomfortable, from 0.315 a little, from
// 0.5 fairly, from 0.8 uncomfortable, from 1.25 very, from 2 extremely.
enum class ComfortReaction {
    not_uncomfortable,
    a_little_uncomfortable,
    fairly_uncomfortable,
    uncomfortable,
    very_uncomfortable,
    extremely_uncomfortable,
};

inline constexpr double kComfortReactionLowerMps2[] = {0.315, 0.5, 0.8, 1.25, 2.0};

constexpr const char* comfort_reaction_name(ComfortReaction r) {
    switch (r) {
        case ComfortReaction::not_uncomfortable:
            return "not_uncomfortable";
        case ComfortReaction::a_little_uncomfortable:
            return "a_little_uncomfortable";
        case ComfortReaction::fairly_uncomfortable:
            return "fairly_uncomfortable";
        case ComfortReaction::uncomfortable:
            return "uncomfortable";
        case ComfortReaction::very_uncomfortable:
            return "very_uncomfortable";
        case ComfortReaction::extremely_uncomfortable:
            return "extremely_uncomfortable";
    }
    return "unknown";
}

constexpr ComfortReaction comfort_reaction_of(double aw_mps2) {
    int index = 0;
    for (double lower : kComfortReactionLowerMps2)
        if (aw_mps2 >= lower) ++index;
    return static_cast<ComfortReaction>(index);
}

// a^4 in the square type. Fixed point: a^2 rounded to Q16 (32 bits, up to
// 32768 (m/s^2)^2, so |a| up to 181 m/s^2; beyond, it saturates and counts), its
// square formed exactly in 64 bits (Q32) and rounded into the square format.
template <typename Sq, typename A>
Sq fourth_power_of(A a) {
    const A s = a * a;
    return s * s;
}
template <typename Sq, int FA, typename O>
Sq fourth_power_of(Fixed<FA, O> a) {
    const Fixed<16, O> s = Fixed<16, O>::from_wide_raw(wide_product(a.raw(), a.raw()), 2 * FA, "a^2");
    return Sq::from_wide_raw(wide_product(s.raw(), s.raw()), 32, "a^4");
}

template <typename S, std::size_t Capacity>
class WholeBodyVibration {
public:
    using G = typename Quantities<S>::accel;
    using Sq = typename Quantities<S>::square;

    // The weighting at the step dt_s, and a running RMS of window_entries entries
    // (tau / (dt block_samples)), each the mean square of block_samples steps.
    WeightingStatus initialize(const WeightingParams& w, double dt_s, std::size_t window_entries,
                               std::size_t block_samples = 1) {
        ready_ = false;
        const WeightingStatus status = filter_.initialize(w, dt_s);
        if (status != WeightingStatus::ok) return status;
        if (!rms_.initialize(window_entries, block_samples)) return WeightingStatus::bad_step;
        dt_s_ = dt_s;
        ready_ = true;
        reset();
        return WeightingStatus::ok;
    }

    void reset() {
        filter_.reset();
        rms_.reset();
        squares_ = RunSum<Sq>{};
        fourths_ = RunSum<Sq>{};
        peak_abs_ = lit<G>(0.0);
        max_window_sum_ = lit<Sq>(0.0);
        samples_ = 0;
        last_ = lit<G>(0.0);
    }

    // One sample of the unweighted acceleration; returns the weighted one.
    G push(G acc) {
        if (!ready_) return lit<G>(0.0);
        const G aw = filter_.step(acc);
        last_ = aw;
        squares_.add(square_of<Sq>(aw));
        fourths_.add(fourth_power_of<Sq>(aw));
        const G magnitude = abs_of(aw);
        if (magnitude > peak_abs_) peak_abs_ = magnitude;
        ++samples_;
        if (rms_.push(aw)) {
            const Sq sum = rms_.sum_of_squares();
            if (sum > max_window_sum_) max_window_sum_ = sum;
        }
        return aw;
    }

    bool ready() const { return ready_; }
    std::uint64_t samples() const { return samples_; }
    G weighted() const { return last_; }  // the last weighted sample
    const RunningRms<S, Capacity>& running() const { return rms_; }
    const FrequencyWeighting<S>& filter() const { return filter_; }

    // The window's sum of squares now and at its largest (compare them with
    // entries x A^2: no square root per sample).
    Sq window_sum() const { return rms_.sum_of_squares(); }
    Sq max_window_sum() const { return max_window_sum_; }

    // For reports, in double.
    double aw_mps2() const {
        return samples_ > 0 ? __builtin_sqrt(as_double(squares_.value()) / static_cast<double>(samples_))
                            : 0.0;
    }
    double running_rms_mps2() const { return rms_.rms(); }
    double mtvv_mps2() const {
        return __builtin_sqrt(as_double(max_window_sum_) / static_cast<double>(rms_.window_entries()));
    }
    double vdv_mps175() const { return __builtin_sqrt(__builtin_sqrt(as_double(fourths_.value()) * dt_s_)); }
    double peak_mps2() const { return as_double(peak_abs_); }
    double crest_factor() const {
        const double aw = aw_mps2();
        return aw > 0.0 ? peak_mps2() / aw : 0.0;
    }
    ComfortReaction comfort_reaction() const { return comfort_reaction_of(aw_mps2()); }

private:
    FrequencyWeighting<S> filter_{};
    RunningRms<S, Capacity> rms_{};
    RunSum<Sq> squares_{};
    RunSum<Sq> fourths_{};
    G peak_abs_ = lit<G>(0.0);
    G last_ = lit<G>(0.0);
    Sq max_window_sum_ = lit<Sq>(0.0);
    std::uint64_t samples_ = 0;
    double dt_s_ = 0.001;
    bool ready_ = false;
};

}  // namespace halftruck
