// Our own Q-format fixed point: 32-bit storage, FracBits fraction bits in the
// type, 64-bit intermediates, round to nearest (ties away from zero), and an
// overflow policy chosen at compile time. No operation has undefined behaviour:
// no signed overflow, no shift of a negative value, no out-of-range conversion.
//
// The range is two's complement's, [kMinRaw, kMaxRaw] = [-2^31, 2^31 - 1] in raw
// units, as CMSIS's q31_t: a sum is a 32-bit add and its overflow test, two
// instructions on Arm (a symmetric range needed a test for -2^31 in every sum,
// 370 instructions a model step on the M3), and the negation of -2^31 is the
// one negation that saturates. A saturated result sits exactly on a rail, where
// saturated() sees it (the core keeps no global counter: the caller counts).
#pragma once

#include <cstdint>

namespace halftruck {

// Saturate: clamp to the nearest rail and go on.
struct SaturateOnOverflow {
    static constexpr bool traps = false;
    static void overflow(const char* /*operation*/, double /*a*/, double /*b*/) {}
};

// Saturate and count: Counter::add() is called at each saturation. The counter
// belongs to the caller (a host harness, an ECU's diagnostic memory): the core
// itself keeps no state outside its objects.
template <typename Counter>
struct CountSaturations {
    static constexpr bool traps = false;
    static void overflow(const char* /*operation*/, double /*a*/, double /*b*/) { Counter::add(); }
};

// Trap (for tests): Handler::overflow(operation, a, b) is called at the first
// overflow, with the operation and its operands, and must not return normally
// (a test's handler prints and aborts, so the place is on the stack).
template <typename Handler>
struct TrapOnOverflow {
    static constexpr bool traps = true;
    static void overflow(const char* operation, double a, double b) { Handler::overflow(operation, a, b); }
};

// a b in 64 bits, from two 32-bit values. On Arm both first pass through an
// empty asm statement, so that GCC sees two 32-bit values and emits one smull:
// where an operand is also needed sign-extended (a saturating sum's result),
// it built a 64 x 64 product instead (three multiplies and an add), 220
// instructions in a model step on the M3. The value is the same either way.
inline std::int64_t wide_product(std::int32_t a, std::int32_t b) {
#if defined(__arm__)
    __asm__("" : "+r"(a), "+r"(b));
#endif
    return std::int64_t{a} * b;
}

template <int FracBits, typename Overflow = SaturateOnOverflow>
class Fixed {
    static_assert(FracBits >= 0 && FracBits <= 30, "0 to 30 fraction bits in 32-bit storage");

public:
    static constexpr int kFracBits = FracBits;
    static constexpr std::int32_t kMaxRaw = INT32_MAX;
    static constexpr std::int32_t kMinRaw = INT32_MIN;
    static constexpr double kScale = static_cast<double>(std::int64_t{1} << FracBits);
    static constexpr double kMax = static_cast<double>(kMaxRaw) / kScale;
    static constexpr double kResolution = 1.0 / kScale;

    constexpr Fixed() = default;

    static constexpr Fixed from_raw(std::int32_t raw) { return Fixed(raw); }

    // Round to nearest; NaN and values beyond the range saturate (NaN to zero).
    static Fixed from_double(double v) {
        const double scaled = v * kScale;
        if (!(scaled == scaled)) return overflowed("from_double(NaN)", v, 0.0, 0);
        if (scaled >= static_cast<double>(kMaxRaw)) {
            if (scaled >= static_cast<double>(kMaxRaw) + 0.5) return overflowed("from_double", v, 0.0, 1);
            return Fixed(kMaxRaw);
        }
        if (scaled <= static_cast<double>(kMinRaw)) {
            if (scaled <= static_cast<double>(kMinRaw) - 0.5) return overflowed("from_double", v, 0.0, -1);
            return Fixed(kMinRaw);
        }
        const double rounded = scaled < 0.0 ? scaled - 0.5 : scaled + 0.5;  // then truncate toward zero
        return Fixed(static_cast<std::int32_t>(rounded));
    }

    // A 64-bit value with frac_bits fraction bits (a product, or another
    // format's raw value), rounded to nearest into this format.
    static Fixed from_wide_raw(std::int64_t value, int frac_bits, const char* operation) {
        const bool negative = value < 0;
        const std::uint64_t magnitude =
            negative ? 0 - static_cast<std::uint64_t>(value) : static_cast<std::uint64_t>(value);
        std::uint64_t result = 0;
        if (frac_bits > FracBits) {
            const int shift = frac_bits - FracBits;
            // magnitude + half cannot wrap: magnitude <= 2^63 and half < 2^62.
            const std::uint64_t rounded = magnitude + (std::uint64_t{1} << (shift - 1));
            // Beyond kMaxRaw when rounded >= 2^(31 + shift): tested before the
            // shift, on the high word alone; never from a shift of 33 on. Of
            // those, a negative result of exactly -2^31 is kMinRaw.
            if (shift < 33 && (rounded >> (shift < 33 ? 31 + shift : 63)) != 0)
                return beyond_max(rounded >> shift, negative, operation, wide_value(value, frac_bits), 0.0);
            result = rounded >> shift;
        } else {
            const int shift = FracBits - frac_bits;
            if (magnitude > (static_cast<std::uint64_t>(kMaxRaw) >> shift))
                return beyond_max(magnitude > (std::uint64_t{1} << 31) ? magnitude : magnitude << shift,
                                  negative, operation, wide_value(value, frac_bits), 0.0);
            result = magnitude << shift;
        }
        const auto r = static_cast<std::int32_t>(result);
        return Fixed(negative ? -r : r);
    }

    constexpr double to_double() const { return static_cast<double>(raw_) / kScale; }
    constexpr std::int32_t raw() const { return raw_; }
    // On a rail: the result of an overflow (or a value exactly at the range's end).
    constexpr bool saturated() const { return raw_ == kMaxRaw || raw_ == kMinRaw; }

    // A sum beyond the range is a 32-bit sum that overflows: both operands of
    // one sign, the sign of a. The same results as forming it in 64 bits.
    friend Fixed operator+(Fixed a, Fixed b) {
        std::int32_t sum = 0;
        if (__builtin_add_overflow(a.raw_, b.raw_, &sum))
            return overflowed("+", a.to_double(), b.to_double(), a.raw_ >= 0 ? 1 : -1);
        return Fixed(sum);
    }
    // The same for a - b: beyond the range upwards when a >= 0 (0 - -2^31 too).
    friend Fixed operator-(Fixed a, Fixed b) {
        std::int32_t difference = 0;
        if (__builtin_sub_overflow(a.raw_, b.raw_, &difference))
            return overflowed("-", a.to_double(), b.to_double(), a.raw_ >= 0 ? 1 : -1);
        return Fixed(difference);
    }
    // -(-2^31) is beyond the range: it saturates at kMaxRaw (as CMSIS's __QSUB(0, x)).
    friend Fixed operator-(Fixed a) {
        if (a.raw_ == kMinRaw) return overflowed("negation", a.to_double(), 0.0, 1);
        return Fixed(-a.raw_);
    }

    friend Fixed operator*(Fixed a, Fixed b) {
        // |a b| <= 2^62: the product fits; round by magnitude so no negative is shifted.
        const std::int64_t product = wide_product(a.raw_, b.raw_);
        const bool negative = product < 0;
        const std::uint64_t magnitude =
            negative ? 0 - static_cast<std::uint64_t>(product) : static_cast<std::uint64_t>(product);
        const std::uint64_t half = FracBits > 0 ? std::uint64_t{1} << (FracBits - 1) : 0;
        const std::uint64_t scaled = (magnitude + half) >> FracBits;
        return from_magnitude(scaled, negative, "*", a, b);
    }

    friend Fixed operator/(Fixed a, Fixed b) {
        if (b.raw_ == 0) {
            if (a.raw_ == 0) return overflowed("0/0", 0.0, 0.0, 0);
            return overflowed("/0", a.to_double(), 0.0, a.raw_ > 0 ? 1 : -1);
        }
        const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
        const std::uint64_t num = magnitude_of(a.raw_) << FracBits;  // <= 2^61
        const std::uint64_t den = magnitude_of(b.raw_);
        return from_magnitude((num + den / 2) / den, negative, "/", a, b);
    }

    Fixed& operator+=(Fixed b) { return *this = *this + b; }
    Fixed& operator-=(Fixed b) { return *this = *this - b; }
    Fixed& operator*=(Fixed b) { return *this = *this * b; }

    friend constexpr bool operator==(Fixed a, Fixed b) { return a.raw_ == b.raw_; }
    friend constexpr bool operator!=(Fixed a, Fixed b) { return a.raw_ != b.raw_; }
    friend constexpr bool operator<(Fixed a, Fixed b) { return a.raw_ < b.raw_; }
    friend constexpr bool operator>(Fixed a, Fixed b) { return a.raw_ > b.raw_; }
    friend constexpr bool operator<=(Fixed a, Fixed b) { return a.raw_ <= b.raw_; }
    friend constexpr bool operator>=(Fixed a, Fixed b) { return a.raw_ >= b.raw_; }

private:
    explicit constexpr Fixed(std::int32_t raw) : raw_(raw) {}

    static constexpr std::uint64_t magnitude_of(std::int32_t raw) {
        return raw < 0 ? static_cast<std::uint64_t>(-std::int64_t{raw}) : static_cast<std::uint64_t>(raw);
    }

    static Fixed overflowed(const char* operation, double a, double b, int sign) {
        Overflow::overflow(operation, a, b);
        return Fixed(sign > 0 ? kMaxRaw : sign < 0 ? kMinRaw : 0);
    }

    // A wide value as a double, for the overflow policy only: an FPU-less ECU pays for it only on overflow.
    static double wide_value(std::int64_t value, int frac_bits) {
        return static_cast<double>(value) / static_cast<double>(std::uint64_t{1} << frac_bits);
    }

    static Fixed from_magnitude(std::uint64_t magnitude, bool negative, const char* operation, Fixed a,
                                Fixed b) {
        if (magnitude > static_cast<std::uint64_t>(kMaxRaw))
            return beyond_max(magnitude, negative, operation, a.to_double(), b.to_double());
        const auto value = static_cast<std::int32_t>(magnitude);
        return Fixed(negative ? -value : value);
    }

    // A magnitude above kMaxRaw: -2^31 exactly is kMinRaw, anything else beyond
    // the range (off the fast path: the common case pays nothing for the end).
    static Fixed beyond_max(std::uint64_t magnitude, bool negative, const char* operation, double a,
                            double b) {
        if (negative && magnitude == std::uint64_t{1} << 31) return Fixed(kMinRaw);
        return overflowed(operation, a, b, negative ? -1 : 1);
    }

    std::int32_t raw_ = 0;
};

}  // namespace halftruck
