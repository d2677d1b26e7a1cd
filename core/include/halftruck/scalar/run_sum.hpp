// The sum of every square of a run (its overall RCL): up to 2e9 terms. A plain
// float sum of 10^7 squares loses about 1 % of them (each addition rounds to
// the sum's ulp, which grows with it; 0.46 dB over 60 km at 5 km/h). So float
// sums in blocks: 1024 squares in a plain float (relative error below 2^-14
// even if every rounding went one way), then each block into the total with
// Neumaier's compensation (the part of each addition that rounding drops is
// kept in a second float). Blocks, not compensation alone: a square is far
// below the total's ulp late in a run, and the dropped parts would then sum to
// as much as the total. Double and fixed point (a 64-bit FixedSum, exact) sum
// plainly, bit for bit as before.
#pragma once

#include <cstdint>

#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

template <typename Sq>
class RunSum {
public:
    void add(Sq v) { sum_ = sum_ + v; }
    Sq value() const { return sum_; }

private:
    Sq sum_ = lit<Sq>(0.0);
};

template <>
class RunSum<float> {
public:
    static constexpr std::uint32_t kBlockTerms = 1024;

    void add(float v) {
        block_ += v;
        if (++terms_ < kBlockTerms) return;
        const float t = total_ + block_;
        // Neumaier: of the two operands, the smaller lost its low bits to t.
        if (__builtin_fabsf(total_) >= __builtin_fabsf(block_))
            lost_ += (total_ - t) + block_;
        else
            lost_ += (block_ - t) + total_;
        total_ = t;
        block_ = 0.0f;
        terms_ = 0;
    }
    float value() const { return total_ + (lost_ + block_); }

private:
    float block_ = 0.0f;  // the squares since the last whole block
    float total_ = 0.0f;  // the whole blocks
    float lost_ = 0.0f;   // what rounding dropped from total_ (it stays small)
    std::uint32_t terms_ = 0;
};

}  // namespace halftruck
