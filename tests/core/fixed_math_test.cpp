// sin, cos, sqrt, log10 of the fixed-point type against double, over the whole
// input range each is used on, with the error bounds fixed_math.hpp states.
#include "halftruck/fixed_point/fixed_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace halftruck {
namespace {

template <int F>
void check_sin_cos(double max_angle) {
    using T = Fixed<F>;
    const double ulp = T::kResolution;
    std::mt19937_64 rng(F);
    const auto limit = static_cast<std::int32_t>(std::min(max_angle / ulp, 2147483647.0));
    std::uniform_int_distribution<std::int32_t> raw(-limit, limit);
    double worst = 0.0;
    for (int i = 0; i < 300000; ++i) {
        const T angle =
            T::from_raw(i < 1000 ? i - 500 : raw(rng));  // every raw near zero, then across the range
        const double x = angle.to_double();
        const double bound = 0.5 * ulp + std::ldexp(1.0, -27) + std::fabs(x) * std::ldexp(1.0, -30);
        const double es = std::fabs(ScalarTraits<T>::sin(angle).to_double() - std::sin(x));
        const double ec = std::fabs(ScalarTraits<T>::cos(angle).to_double() - std::cos(x));
        ASSERT_LE(es, bound) << "sin " << x;
        ASSERT_LE(ec, bound) << "cos " << x;
        worst = std::max({worst, es / ulp, ec / ulp});
    }
    ::testing::Test::RecordProperty("worst_sin_cos_ulp_q" + std::to_string(F), std::to_string(worst));
}

TEST(FixedMath, SinCosWithinTheirBoundOverTheWholeRange) {
    check_sin_cos<16>(32767.0);  // every representable angle of Q15.16
    check_sin_cos<24>(127.0);
    check_sin_cos<29>(3.99);
}

template <int F>
void check_sqrt() {
    using T = Fixed<F>;
    std::mt19937_64 rng(F + 100);
    std::uniform_int_distribution<std::int32_t> raw(0, INT32_MAX);
    for (int i = 0; i < 300000; ++i) {
        const T x = T::from_raw(i < 2000 ? i : raw(rng));
        // Correctly rounded: the exact root of the raw value's real, rounded once.
        const double exact = std::sqrt(x.to_double()) * T::kScale;
        const double got = static_cast<double>(ScalarTraits<T>::sqrt(x).raw());
        ASSERT_LE(std::fabs(got - exact), 0.5 + 1e-6) << x.to_double();
    }
}

TEST(FixedMath, SqrtIsCorrectlyRounded) {
    check_sqrt<0>();
    check_sqrt<16>();
    check_sqrt<30>();
}

template <int F>
void check_log10() {
    using T = Fixed<F>;
    const double ulp = T::kResolution;
    std::mt19937_64 rng(F + 200);
    std::uniform_int_distribution<std::int32_t> raw(1, INT32_MAX);
    for (int i = 0; i < 200000; ++i) {
        const T x = T::from_raw(i < 1000 ? i + 1 : raw(rng));
        const double err = std::fabs(ScalarTraits<T>::log10(x).to_double() - std::log10(x.to_double()));
        ASSERT_LE(err, 0.5 * ulp + std::ldexp(1.0, -26)) << x.to_double();
    }
}

TEST(FixedMath, Log10WithinItsBoundFromTheSmallestToTheLargestValue) {
    check_log10<16>();
    check_log10<20>();
    check_log10<26>();
}

TEST(FixedMath, DomainErrorsSaturateInsteadOfMisbehaving) {
    using T = Fixed<16>;
    EXPECT_EQ(ScalarTraits<T>::sqrt(T::from_double(-1.0)).raw(), 0);
    EXPECT_EQ(ScalarTraits<T>::log10(T()).raw(), INT32_MIN);  // the lower rail
    EXPECT_EQ(ScalarTraits<T>::log10(T::from_double(-2.0)).raw(), INT32_MIN);
}

}  // namespace
}  // namespace halftruck
