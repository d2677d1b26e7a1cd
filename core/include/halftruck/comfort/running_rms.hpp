// The running RMS over a window of tau seconds (spec section 10), kept in a ring
// buffer whose capacity is a template parameter. Before the window has filled,
// the missing samples count as zero acceleration (the truck stood still).
//
// No drift: besides the running sum (add the new square, subtract the one that
// leaves), a fresh sum of every sample since the ring last wrapped is kept. When
// the ring wraps, that fresh sum is exactly the sum of the window, and replaces
// the running sum. Rounding therefore never builds up beyond one window's worth,
// however long the run, at O(1) work per sample.
#pragma once

#include <cstddef>

#include "halftruck/scalar/quantities.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

// Samples are accelerations of the scalar family S, squares and their sums its
// square type (64-bit in fixed point).
template <typename S, std::size_t Capacity>
class RunningRms {
    static_assert(Capacity > 0, "a window needs at least one sample");

public:
    using G = typename Quantities<S>::accel;
    using Sq = typename Quantities<S>::square;

    // window_entries = tau / (h * block_samples): how many entries the window
    // holds, 1..Capacity. With block_samples > 1 (decimation, to save memory on an
    // ECU) each entry is the mean square of that many consecutive samples.
    // Returns false, leaving the estimator unusable, when the window does not fit.
    bool initialize(std::size_t window_entries, std::size_t block_samples = 1) {
        ready_ = window_entries >= 1 && window_entries <= Capacity && block_samples >= 1;
        window_ = ready_ ? window_entries : 1;
        block_ = ready_ ? block_samples : 1;
        reset();
        return ready_;
    }

    // Back to an empty (all-zero) window.
    void reset() {
        for (std::size_t i = 0; i < window_; ++i) squares_[i] = lit<Sq>(0.0);
        next_ = 0;
        sum_ = lit<Sq>(0.0);
        fresh_ = lit<Sq>(0.0);
        count_ = 0;
        block_sum_ = lit<Sq>(0.0);
        block_fill_ = 0;
    }

    // One sample of acceleration. Returns true when the window moved (every
    // sample, or at the end of each block when decimating).
    bool push(G acc) {
        if (block_ == 1) {
            push_square(square_of<Sq>(acc));
            return ready_;
        }
        block_sum_ = block_sum_ + square_of<Sq>(acc);
        if (++block_fill_ < block_) return false;
        push_square(divided_by(block_sum_, block_));
        block_sum_ = lit<Sq>(0.0);
        block_fill_ = 0;
        return ready_;
    }

    // One squared sample, or the mean square of a block of samples.
    void push_square(Sq square) {
        if (!ready_) return;
        sum_ = sum_ + square - squares_[next_];
        fresh_ = fresh_ + square;
        squares_[next_] = square;
        ++count_;
        if (++next_ == window_) {
            next_ = 0;
            sum_ = fresh_;
            fresh_ = lit<Sq>(0.0);
        }
    }

    // Sum of the squares in the window: compare it against a squared limit
    // times the window length, with no square root or logarithm per sample.
    Sq sum_of_squares() const { return max_of(sum_, lit<Sq>(0.0)); }
    Sq mean_square() const { return divided_by(sum_of_squares(), window_); }
    // As a double: for reports; the ECU compares sums of squares instead.
    double rms() const { return __builtin_sqrt(as_double(mean_square())); }

    std::size_t window_entries() const { return window_; }
    std::size_t block_samples() const { return block_; }
    std::size_t samples_seen() const { return count_; }
    bool ready() const { return ready_; }
    static constexpr std::size_t capacity() { return Capacity; }

private:
    Sq squares_[Capacity] = {};
    std::size_t window_ = 1;
    std::size_t block_ = 1;
    std::size_t block_fill_ = 0;
    Sq block_sum_ = lit<Sq>(0.0);
    std::size_t next_ = 0;
    std::size_t count_ = 0;
    Sq sum_ = lit<Sq>(0.0);
    Sq fresh_ = lit<Sq>(0.0);
    bool ready_ = false;
};

}  // namespace halftruck
