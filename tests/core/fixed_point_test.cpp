// The fixed-point type against exact arithmetic: rounding, saturation, the trap
// policy, and no undefined behaviour anywhere in its range (this suite runs
// under UBSan with -fno-sanitize-recover).
#include "halftruck/fixed_point/fixed_point.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "halftruck/scalar/quantities.hpp"

namespace halftruck {
namespace {

using Q16 = Fixed<16>;

// The raw value a correctly rounded result would have (ties away from zero).
double round_away(double v) {
    return v < 0 ? -std::floor(-v + 0.5) : std::floor(v + 0.5);
}

TEST(FixedPoint, ConversionRoundsToNearestTiesAwayFromZero) {
    EXPECT_EQ(Q16::from_double(1.0).raw(), 65536);
    EXPECT_EQ(Q16::from_double(0.5 / 65536).raw(), 1);  // a tie rounds away from zero
    EXPECT_EQ(Q16::from_double(-0.5 / 65536).raw(), -1);
    EXPECT_EQ(Q16::from_double(0.49 / 65536).raw(), 0);
    EXPECT_EQ(Q16::from_double(-1.25).raw(), -81920);
    EXPECT_DOUBLE_EQ(Q16::from_double(3.25).to_double(), 3.25);
}

TEST(FixedPoint, OutOfRangeConversionsSaturateOnTheRails) {
    EXPECT_EQ(Q16::from_double(1e9).raw(), INT32_MAX);
    EXPECT_EQ(Q16::from_double(-1e9).raw(), INT32_MIN);  // the range is two's complement's, as q31_t
    EXPECT_TRUE(Q16::from_double(1e9).saturated());
    EXPECT_EQ(Q16::from_double(NAN).raw(), 0);
    EXPECT_EQ(Q16::from_double(HUGE_VAL).raw(), INT32_MAX);
    EXPECT_EQ(Q16::from_raw(INT32_MIN).raw(), INT32_MIN);
    EXPECT_TRUE(Q16::from_raw(INT32_MIN).saturated());  // the lower rail
    EXPECT_FALSE(Q16::from_double(32767.0).saturated());
}

TEST(FixedPoint, ArithmeticIsCorrectlyRoundedAgainstExactValues) {
    std::mt19937_64 rng(1);
    std::uniform_int_distribution<std::int32_t> raw(-(1 << 24), 1 << 24);  // |x| < 256
    for (int i = 0; i < 200000; ++i) {
        const Q16 a = Q16::from_raw(raw(rng)), b = Q16::from_raw(raw(rng));
        // Sums and differences are exact; products and quotients are exact in
        // double here (|a b| < 2^48 raw units, 53-bit mantissa) before rounding.
        ASSERT_EQ((a + b).raw(), a.raw() + b.raw());
        ASSERT_EQ((a - b).raw(), a.raw() - b.raw());
        const double product = static_cast<double>(a.raw()) * b.raw() / 65536.0;
        if (std::fabs(product) < INT32_MAX) {
            ASSERT_EQ((a * b).raw(), round_away(product)) << a.raw() << " " << b.raw();
        }
        if (b.raw() != 0) {
            const double quotient = static_cast<double>(a.raw()) * 65536.0 / b.raw();
            // A quotient within 1e-6 of a tie may round either way in double: skip those.
            const double frac = std::fabs(quotient - std::trunc(quotient));
            if (std::fabs(quotient) < INT32_MAX && std::fabs(frac - 0.5) > 1e-6) {
                ASSERT_EQ((a / b).raw(), round_away(quotient)) << a.raw() << " / " << b.raw();
            }
        }
    }
}

TEST(FixedPoint, OverflowSaturatesEveryOperation) {
    const Q16 big = Q16::from_double(30000.0), two = Q16::from_double(2.0);
    EXPECT_EQ((big + big).raw(), INT32_MAX);
    EXPECT_EQ((-big - big).raw(), INT32_MIN);
    EXPECT_EQ((big * two).raw(), INT32_MAX);
    EXPECT_EQ((big * -two).raw(), INT32_MIN);
    EXPECT_EQ((big / Q16::from_double(0.5)).raw(), INT32_MAX);
    EXPECT_EQ((big / Q16()).raw(), INT32_MAX);  // division by zero: the rail of the dividend's sign
    EXPECT_EQ((-big / Q16()).raw(), INT32_MIN);
    EXPECT_EQ((Q16() / Q16()).raw(), 0);
    const Q16 rail = Q16::from_raw(INT32_MAX);
    EXPECT_EQ((-rail).raw(), -INT32_MAX);
    EXPECT_EQ((rail * rail).raw(), INT32_MAX);
    const Q16 lowest = Q16::from_raw(INT32_MIN);
    EXPECT_EQ((-lowest).raw(), INT32_MAX);  // the one negation beyond the range
    EXPECT_EQ((lowest * lowest).raw(), INT32_MAX);
    EXPECT_EQ((lowest / Q16::from_double(-1.0)).raw(), INT32_MAX);
    EXPECT_EQ((lowest / Q16::from_double(1.0)).raw(), INT32_MIN);
}

// Sums by a 32-bit add with an overflow test, products rounded and tested
// before the shift: the results (and each saturation counted once) are those
// of the 64-bit arithmetic they replaced, at the ends of the range too: a sum
// or a product of exactly -2^31 is inside it (two's complement's range), as is
// a rounded product of exactly 2^31 - 1; one more on either side is beyond.
struct FixedTally {
    static inline int count = 0;
    static void add() { ++count; }
};
using CountedFixed = Fixed<16, CountSaturations<FixedTally>>;

std::int32_t saturated_raw(std::int64_t v) {
    return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : static_cast<std::int32_t>(v);
}

bool beyond_range(std::int64_t v) {
    return v > INT32_MAX || v < INT32_MIN;
}

TEST(FixedPoint, SumsAndProductsSaturateExactlyAtTheRangesEnds) {
    const std::int32_t edges[] = {0,
                                  1,
                                  -1,
                                  2,
                                  -2,
                                  1 << 30,
                                  -(1 << 30),
                                  INT32_MAX,
                                  -INT32_MAX,
                                  INT32_MIN,
                                  INT32_MAX - 1,
                                  -INT32_MAX + 1,
                                  (1 << 30) + 1,
                                  -(1 << 30) - 1,
                                  12345,
                                  -67890};
    for (std::int32_t x : edges)
        for (std::int32_t y : edges) {
            const CountedFixed a = CountedFixed::from_raw(x), b = CountedFixed::from_raw(y);
            for (int op = 0; op < 2; ++op) {
                const std::int64_t exact = op == 0 ? std::int64_t{x} + y : std::int64_t{x} - y;
                FixedTally::count = 0;
                const CountedFixed r = op == 0 ? a + b : a - b;
                ASSERT_EQ(r.raw(), saturated_raw(exact)) << x << (op == 0 ? " + " : " - ") << y;
                ASSERT_EQ(FixedTally::count, beyond_range(exact) ? 1 : 0)
                    << x << (op == 0 ? " + " : " - ") << y;
            }
        }
    // Products of every shift the core uses (a 64-bit value of 17..60 fraction
    // bits into Q16), at the rounded result's last value in range and the first beyond.
    for (int bits = 17; bits <= 60; ++bits) {
        const int shift = bits - 16;
        const std::uint64_t half = std::uint64_t{1} << (shift - 1);
        const std::uint64_t top =
            shift < 33 ? (std::uint64_t{1} << (31 + shift)) - half : 0;  // rounds to 2^31
        // top rounds to 2^31 (-2^31 for a negative value: the last in range), next to 2^31 + 1.
        const std::uint64_t next = shift < 33 ? top + (std::uint64_t{1} << shift) : 0;
        for (const std::uint64_t m :
             {top - 1, top, top + 1, next, std::uint64_t{1} << 62, std::uint64_t{12345}}) {
            if (m == 0 || m > (std::uint64_t{1} << 62)) continue;
            for (const int sign : {1, -1}) {
                const std::int64_t v = sign * static_cast<std::int64_t>(m);
                const std::int64_t rounded = sign * static_cast<std::int64_t>((m + half) >> shift);
                FixedTally::count = 0;
                ASSERT_EQ(CountedFixed::from_wide_raw(v, bits, "*").raw(), saturated_raw(rounded))
                    << v << " in Q" << bits;
                ASSERT_EQ(FixedTally::count, beyond_range(rounded) ? 1 : 0) << v << " in Q" << bits;
            }
        }
    }
    // -2^15 is Q16's last value: exact (rounded to it from within half an ulp), and then beyond.
    for (const double v : {-32768.0, -32768.0 - 0.4 / 65536, -32768.0 - 0.5 / 65536, -32769.0}) {
        FixedTally::count = 0;
        ASSERT_EQ(CountedFixed::from_double(v).raw(), INT32_MIN) << v;
        ASSERT_EQ(FixedTally::count, v <= -32768.0 - 0.5 / 65536 ? 1 : 0) << v;
    }
    // Widened (fewer fraction bits than Q16): -2^15 in Q0 is -2^31 exactly; one more is beyond.
    for (const std::int64_t v : {std::int64_t{-32768}, std::int64_t{-32769}, std::int64_t{32767},
                                 std::int64_t{32768}, -(std::int64_t{1} << 40)}) {
        FixedTally::count = 0;
        ASSERT_EQ(CountedFixed::from_wide_raw(v, 0, "convert").raw(), saturated_raw(v * 65536)) << v;
        ASSERT_EQ(FixedTally::count, beyond_range(v * 65536) ? 1 : 0) << v;
    }
}

TEST(FixedPoint, ExtremesOfEveryFormatStayDefined) {
    // The widest products and quotients of each format: UBSan would stop here on
    // a signed overflow or a shift of a negative value.
    const auto probe = [](auto zero) {
        using T = decltype(zero);
        const T values[] = {T::from_raw(INT32_MAX), T::from_raw(-INT32_MAX), T::from_raw(INT32_MIN),
                            T::from_raw(1),         T::from_raw(-1),         T()};
        for (T a : values)
            for (T b : values) {
                (void)(a + b), (void)(a - b), (void)(a * b), (void)(a / b), (void)(-a);
            }
    };
    probe(Fixed<0>());
    probe(Fixed<16>());
    // Between formats, the widest shift div takes (32 bits): -2^31 in Q0 over
    // the least Q2 into Q30 is 2^63 before the saturation, which must stay defined.
    EXPECT_EQ((div<Fixed<30>>(Fixed<0>::from_raw(INT32_MIN), Fixed<2>::from_raw(1))).raw(), INT32_MIN);
    EXPECT_EQ((div<Fixed<30>>(Fixed<0>::from_raw(INT32_MIN), Fixed<2>::from_raw(-1))).raw(), INT32_MAX);
    probe(Fixed<24>());
    probe(Fixed<30>());
}

struct AbortWithPlace {
    static void overflow(const char* operation, double a, double b) {
        std::fprintf(stderr, "fixed-point overflow in '%s' of %g and %g\n", operation, a, b);
        std::abort();
    }
};

TEST(FixedPointDeathTest, TrapPolicyStopsAtTheFirstOverflowSayingWhere) {
    using Trapping = Fixed<16, TrapOnOverflow<AbortWithPlace>>;
    const Trapping big = Trapping::from_double(30000.0);
    EXPECT_DEATH((void)(big * Trapping::from_double(2.0)), "overflow in '\\*' of 30000 and 2");
    EXPECT_DEATH((void)(big + big), "overflow in '\\+' of 30000 and 30000");
    EXPECT_DEATH((void)Trapping::from_double(1e6), "from_double");
    // No overflow, no trap.
    EXPECT_EQ((big + Trapping::from_double(1.0)).to_double(), 30001.0);
}

}  // namespace
}  // namespace halftruck
