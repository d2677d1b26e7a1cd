// log10, sqrt, sin and cos in every fixed-point format the core instantiates
// (Quantities<FixedScalar<>>: 17, 19, 22, 25, 27, 28 and 30 fraction bits),
// over each format's whole positive range, against double, under each overflow
// policy: saturating never wraps, counting counts every saturation and nothing
// else, trapping stops at one. Runs under UBSan (the product in log10 once
// overflowed 64 bits for 27 or more fraction bits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "halftruck/fixed_point/fixed_math.hpp"
#include "halftruck/scalar/quantities.hpp"

namespace halftruck {
namespace {

struct Saturations {
    static inline std::uint64_t count = 0;
    static void add() { ++count; }
};
using Counting = CountSaturations<Saturations>;

// Each format of the family with overflow policy O, as a list.
template <typename... Formats>
struct FormatList {};
template <typename O>
using CoreFormats =
    FormatList<typename Quantities<FixedScalar<O>>::length, typename Quantities<FixedScalar<O>>::ratio,
               typename Quantities<FixedScalar<O>>::velocity, typename Quantities<FixedScalar<O>>::accel,
               typename Quantities<FixedScalar<O>>::stiffness,
               typename Quantities<FixedScalar<O>>::coefficient, typename Quantities<FixedScalar<O>>::time>;

template <typename Check, typename... Formats>
void for_each_format(FormatList<Formats...>, Check check) {
    (check(Formats()), ...);
}

// Raw values across the whole positive range: every one up to 4096, each power
// of two with its neighbours, and uniform ones (most of them large).
std::vector<std::int32_t> positive_raws(int seed) {
    std::vector<std::int32_t> raws;
    for (std::int32_t r = 1; r <= 4096; ++r) raws.push_back(r);
    for (int k = 12; k <= 31; ++k) {
        const std::int64_t p = std::int64_t{1} << k;
        for (std::int64_t r = p - 2; r <= p + 2; ++r)
            if (r <= INT32_MAX) raws.push_back(static_cast<std::int32_t>(r));
    }
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::int32_t> uniform(1, INT32_MAX);
    std::uniform_real_distribution<double> exponent(0.0, 31.0);  // log-uniform: every octave alike
    for (int i = 0; i < 40000; ++i) {
        raws.push_back(uniform(rng));
        raws.push_back(static_cast<std::int32_t>(std::min(std::exp2(exponent(rng)), 2147483647.0)));
    }
    return raws;
}

// The bound fixed_math.hpp states for log10, in the result's units.
template <typename T>
double log10_bound() {
    return 0.5 * T::kResolution + std::ldexp(1.0, -26);
}

template <typename T>
void check_log10_counting() {
    const double bound = log10_bound<T>();
    std::uint64_t expected_saturations = 0;
    Saturations::count = 0;
    for (const std::int32_t raw : positive_raws(T::kFracBits)) {
        const T x = T::from_raw(raw);
        const double exact = std::log10(x.to_double());
        const std::uint64_t before = Saturations::count;
        const T y = ScalarTraits<T>::log10(x);
        const bool counted = Saturations::count != before;
        if (exact < -T::kMax - bound) {
            // Beyond the format: on the lower rail, never wrapped to a positive value, and counted.
            ASSERT_EQ(y.raw(), T::kMinRaw) << "Q" << T::kFracBits << " log10(" << x.to_double() << ")";
            ASSERT_TRUE(counted) << "Q" << T::kFracBits << " log10(" << x.to_double() << ")";
            ++expected_saturations;
        } else {
            ASSERT_LE(std::fabs(y.to_double() - exact), bound)
                << "Q" << T::kFracBits << " log10(" << x.to_double() << ") = " << y.to_double();
            if (exact > -T::kMax + bound) {
                ASSERT_FALSE(counted) << "Q" << T::kFracBits << " " << x.to_double();
            }
        }
    }
    ::testing::Test::RecordProperty("log10_saturations_q" + std::to_string(T::kFracBits),
                                    std::to_string(expected_saturations));
}

TEST(FixedMathFormats, Log10WithinItsBoundOrCountedOnTheRailInEveryCoreFormat) {
    for_each_format(CoreFormats<Counting>(), [](auto format) { check_log10_counting<decltype(format)>(); });
}

TEST(FixedMathFormats, Log10SaturatesInsteadOfWrappingInEveryCoreFormat) {
    for_each_format(CoreFormats<SaturateOnOverflow>(), [](auto format) {
        using T = decltype(format);
        const double bound = log10_bound<T>();
        for (const std::int32_t raw : positive_raws(T::kFracBits + 50)) {
            const T x = T::from_raw(raw);
            const double exact = std::max(std::log10(x.to_double()), -T::kMax);
            ASSERT_LE(std::fabs(ScalarTraits<T>::log10(x).to_double() - exact), bound)
                << "Q" << T::kFracBits << " log10(" << x.to_double() << ")";
        }
    });
}

TEST(FixedMathFormats, Log10OfTheSmallestValueOfEachFormat) {
    // log10(2^-F): -5.1 in Q17 ... -9.03 in Q30, which Q28 (+-8) and Q30 (+-2) cannot hold.
    EXPECT_NEAR(ScalarTraits<Fixed<27>>::log10(Fixed<27>::from_raw(1)).to_double(), -27 * std::log10(2.0),
                1e-7);
    EXPECT_EQ(ScalarTraits<Fixed<28>>::log10(Fixed<28>::from_raw(1)).raw(), INT32_MIN);
    EXPECT_EQ(ScalarTraits<Fixed<30>>::log10(Fixed<30>::from_raw(1)).raw(), INT32_MIN);
    EXPECT_NEAR(ScalarTraits<Fixed<30>>::log10(Fixed<30>::from_double(0.011)).to_double(), std::log10(0.011),
                1e-8);
}

struct AbortWithOperation {
    static void overflow(const char* operation, double a, double /*b*/) {
        std::fprintf(stderr, "fixed-point overflow in '%s' of %g\n", operation, a);
        std::abort();
    }
};

TEST(FixedMathFormatsDeathTest, Log10BeyondTheFormatTraps) {
    using Trapping = Fixed<30, TrapOnOverflow<AbortWithOperation>>;
    EXPECT_DEATH((void)ScalarTraits<Trapping>::log10(Trapping::from_double(0.001)), "overflow in 'log10'");
    EXPECT_NEAR(ScalarTraits<Trapping>::log10(Trapping::from_double(0.5)).to_double(), std::log10(0.5), 1e-8);
}

TEST(FixedMathFormats, SqrtIsCorrectlyRoundedAndNeverSaturatesInEveryCoreFormat) {
    for_each_format(CoreFormats<Counting>(), [](auto format) {
        using T = decltype(format);
        Saturations::count = 0;
        for (const std::int32_t raw : positive_raws(T::kFracBits + 100)) {
            const T x = T::from_raw(raw);
            const double exact = std::sqrt(x.to_double()) * T::kScale;
            ASSERT_LE(std::fabs(static_cast<double>(ScalarTraits<T>::sqrt(x).raw()) - exact), 0.5 + 1e-6)
                << "Q" << T::kFracBits << " sqrt(" << x.to_double() << ")";
        }
        EXPECT_EQ(Saturations::count, 0u) << "Q" << T::kFracBits;
    });
}

TEST(FixedMathFormats, SinCosWithinTheirBoundAndNeverSaturateInEveryCoreFormat) {
    for_each_format(CoreFormats<Counting>(), [](auto format) {
        using T = decltype(format);
        Saturations::count = 0;
        std::mt19937_64 rng(T::kFracBits + 300);
        std::uniform_int_distribution<std::int32_t> uniform(-INT32_MAX, INT32_MAX);
        for (int i = 0; i < 100000; ++i) {
            const T angle = T::from_raw(i < 2000 ? i - 1000 : uniform(rng));
            const double x = angle.to_double();
            const double bound =
                0.5 * T::kResolution + std::ldexp(1.0, -27) + std::fabs(x) * std::ldexp(1.0, -30);
            ASSERT_LE(std::fabs(ScalarTraits<T>::sin(angle).to_double() - std::sin(x)), bound)
                << "Q" << T::kFracBits << " sin " << x;
            ASSERT_LE(std::fabs(ScalarTraits<T>::cos(angle).to_double() - std::cos(x)), bound)
                << "Q" << T::kFracBits << " cos " << x;
        }
        EXPECT_EQ(Saturations::count, 0u) << "Q" << T::kFracBits;
    });
}

}  // namespace
}  // namespace halftruck
