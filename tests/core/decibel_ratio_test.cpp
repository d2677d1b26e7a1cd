// power_ratio_of_db replaces pow(10, dB/10) in the core (decibel_ratio.hpp).
#include "halftruck/scalar/decibel_ratio.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace halftruck {
namespace {

// The reference is libm's pow, correctly rounded to within an ulp on glibc.
// 8e-16 relative is four ulps: far below anything a level shows (3.5e-15 dB)
// and what the Taylor sum, the ln 10 product and the scaling can add.
constexpr double kRelative = 8e-16;

TEST(DecibelRatio, AgreesWithPowOverEveryLevelAComfortFigureTakes) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> level(-200.0, 300.0);
    for (int i = 0; i < 200000; ++i) {
        const double db = level(rng);
        const double want = std::pow(10.0, db / 10.0);
        ASSERT_NEAR(power_ratio_of_db(db) / want, 1.0, kRelative) << db;
    }
    for (double db = -100.0; db <= 250.0; db += 0.5) {
        const double want = std::pow(10.0, db / 10.0);
        ASSERT_NEAR(power_ratio_of_db(db) / want, 1.0, kRelative) << db;
    }
}

TEST(DecibelRatio, WholeTensOfDecibelsArePowersOfTenExactly) {
    for (int n = -22; n <= 22; ++n) EXPECT_EQ(power_ratio_of_db(10.0 * n), std::pow(10.0, n)) << n;
}

TEST(DecibelRatio, EdgesAreInfinityZeroAndNaN) {
    EXPECT_EQ(power_ratio_of_db(3200.0), std::numeric_limits<double>::infinity());
    EXPECT_EQ(power_ratio_of_db(-3400.0), 0.0);
    EXPECT_TRUE(std::isnan(power_ratio_of_db(std::nan(""))));
    EXPECT_EQ(power_ratio_of_db(std::numeric_limits<double>::infinity()),
              std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace halftruck
