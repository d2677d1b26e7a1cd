// A 64-bit fixed-point accumulator for sums of squares (the running RMS): a
// second of squared accelerations at 1 kHz holds 10^3 to 10^5 times a single
// square, more than 32 bits can carry with the resolution of one. Rules as
// Fixed's: FracBits in the type, round to nearest, the overflow policy of the
// family, no operation with undefined behaviour; its range stays symmetric
// (it is no part of a model step, whose sums the two-sided range made cheaper).
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/fixed_point/fixed_point.hpp"

namespace halftruck {

template <int FracBits, typename Overflow = SaturateOnOverflow>
class FixedSum {
    static_assert(FracBits >= 0 && FracBits <= 62, "0 to 62 fraction bits in 64-bit storage");

public:
    static constexpr int kFracBits = FracBits;
    static constexpr std::int64_t kMaxRaw = INT64_MAX;
    static constexpr double kScale = static_cast<double>(std::uint64_t{1} << FracBits);
    static constexpr double kMax = static_cast<double>(kMaxRaw) / kScale;

    constexpr FixedSum() = default;

    static FixedSum from_double(double v) {
        const double scaled = v * kScale;
        if (!(scaled == scaled)) return overflowed("from_double(NaN)", v, 0);
        // 2^63 is the first double beyond the range.
        if (scaled >= 9223372036854775808.0) return overflowed("from_double", v, 1);
        if (scaled <= -9223372036854775808.0) return overflowed("from_double", v, -1);
        const double rounded = scaled < 0.0 ? scaled - 0.5 : scaled + 0.5;
        if (rounded >= 9223372036854775808.0) return FixedSum(kMaxRaw);
        if (rounded <= -9223372036854775808.0) return FixedSum(-kMaxRaw);
        return FixedSum(static_cast<std::int64_t>(rounded));
    }

    // A 64-bit value with frac_bits fraction bits (a product of two 32-bit
    // formats), rounded into this format; only right shifts are needed here.
    static FixedSum from_wide_raw(std::int64_t value, int frac_bits, const char* operation) {
        if (frac_bits < FracBits) {
            const int shift = FracBits - frac_bits;
            const bool negative = value < 0;
            const std::uint64_t m = magnitude_of(value);
            if (m > (static_cast<std::uint64_t>(kMaxRaw) >> shift))
                return overflowed(operation, static_cast<double>(value), negative ? -1 : 1);
            const auto shifted = static_cast<std::int64_t>(m << shift);
            return FixedSum(negative ? -shifted : shifted);
        }
        return FixedSum(shift_round(value, frac_bits - FracBits));
    }

    constexpr double to_double() const { return static_cast<double>(raw_) / kScale; }
    constexpr std::int64_t raw() const { return raw_; }
    constexpr bool saturated() const { return raw_ == kMaxRaw || raw_ == -kMaxRaw; }

    friend FixedSum operator+(FixedSum a, FixedSum b) {
        if (b.raw_ > 0 && a.raw_ > kMaxRaw - b.raw_) return overflowed("+", a.to_double(), 1);
        if (b.raw_ < 0 && a.raw_ < -kMaxRaw - b.raw_) return overflowed("+", a.to_double(), -1);
        return FixedSum(a.raw_ + b.raw_);
    }
    friend FixedSum operator-(FixedSum a, FixedSum b) { return a + FixedSum(-b.raw_); }

    // The sum divided by a count (a mean): rounded to nearest.
    FixedSum divided_by(std::size_t count) const {
        if (count == 0) return overflowed("/0", to_double(), raw_ > 0 ? 1 : raw_ < 0 ? -1 : 0);
        const std::uint64_t n = count;
        const std::uint64_t q = (magnitude_of(raw_) + n / 2) / n;  // magnitude < 2^63: no wrap
        const auto v = static_cast<std::int64_t>(q);
        return FixedSum(raw_ < 0 ? -v : v);
    }

    friend constexpr bool operator==(FixedSum a, FixedSum b) { return a.raw_ == b.raw_; }
    friend constexpr bool operator!=(FixedSum a, FixedSum b) { return a.raw_ != b.raw_; }
    friend constexpr bool operator<(FixedSum a, FixedSum b) { return a.raw_ < b.raw_; }
    friend constexpr bool operator>(FixedSum a, FixedSum b) { return a.raw_ > b.raw_; }
    friend constexpr bool operator<=(FixedSum a, FixedSum b) { return a.raw_ <= b.raw_; }
    friend constexpr bool operator>=(FixedSum a, FixedSum b) { return a.raw_ >= b.raw_; }

private:
    explicit constexpr FixedSum(std::int64_t raw) : raw_(raw) {}

    static constexpr std::uint64_t magnitude_of(std::int64_t v) {
        return v < 0 ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
    }

    // v >> shift rounded to nearest (ties away from zero), on the magnitude.
    static constexpr std::int64_t shift_round(std::int64_t v, int shift) {
        if (shift == 0) return v == INT64_MIN ? -kMaxRaw : v;
        if (shift > 63) return 0;
        const std::uint64_t m = magnitude_of(v);
        const std::uint64_t r = (m >> shift) + ((m >> (shift - 1)) & 1u);  // no wrap even for m = 2^63
        const auto s = static_cast<std::int64_t>(r);
        return v < 0 ? -s : s;
    }

    static FixedSum overflowed(const char* operation, double a, int sign) {
        Overflow::overflow(operation, a, 0.0);
        return FixedSum(sign > 0 ? kMaxRaw : sign < 0 ? -kMaxRaw : 0);
    }

    std::int64_t raw_ = 0;
};

}  // namespace halftruck
