// RCL in dB and the comfort classes of the paper's Table 1 (spec section 10).
#include "halftruck/comfort/ride_comfort.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace halftruck {
namespace {

TEST(RideComfort, RclOfKnownAccelerations) {
    EXPECT_DOUBLE_EQ(rcl_db_of_rms(1e-6), 0.0);
    EXPECT_NEAR(rcl_db_of_rms(1.0), 120.0, 1e-12);
    // The comfort limit: 113 dB is 10^(113/20) micro-m/s^2 = 0.4467 m/s^2.
    EXPECT_NEAR(std::sqrt(mean_square_at_db(113.0)), 0.44668359215096315, 1e-15);
    EXPECT_NEAR(rcl_db_of_mean_square(0.25), rcl_db_of_rms(0.5), 1e-12);
}

TEST(RideComfort, ClassBoundariesExactlyAtTheirLevels) {
    EXPECT_EQ(comfort_class_of_db(102.999999), ComfortClass::very_comfortable);
    EXPECT_EQ(comfort_class_of_db(103.0), ComfortClass::comfortable);
    EXPECT_EQ(comfort_class_of_db(107.999999), ComfortClass::comfortable);
    EXPECT_EQ(comfort_class_of_db(108.0), ComfortClass::medium);
    EXPECT_EQ(comfort_class_of_db(112.999999), ComfortClass::medium);
    EXPECT_EQ(comfort_class_of_db(113.0), ComfortClass::uncomfortable);
    EXPECT_EQ(comfort_class_of_db(117.999999), ComfortClass::uncomfortable);
    EXPECT_EQ(comfort_class_of_db(118.0), ComfortClass::very_uncomfortable);
    EXPECT_EQ(comfort_class_of_db(-HUGE_VAL), ComfortClass::very_comfortable);  // no motion at all
}

TEST(RideComfort, SquaredThresholdTestAgreesWithDbTest) {
    // Exactly at each boundary's mean square, and on both sides.
    for (double lower : kComfortClassLowerDb) {
        const double ms = mean_square_at_db(lower);
        EXPECT_EQ(comfort_class_of_mean_square(ms), comfort_class_of_db(lower)) << lower;
        EXPECT_EQ(comfort_class_of_mean_square(ms * (1 - 1e-9)), comfort_class_of_db(lower - 1e-6)) << lower;
    }
    // Random levels from 80 to 140 dB: the two tests agree except within rounding
    // of a boundary (1e-9 dB), where the logarithm itself is not exact.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> level(80.0, 140.0);
    for (int i = 0; i < 100000; ++i) {
        const double ms = mean_square_at_db(level(rng));
        const double db = rcl_db_of_mean_square(ms);
        bool near_boundary = false;
        for (double lower : kComfortClassLowerDb) near_boundary |= std::fabs(db - lower) < 1e-9;
        if (!near_boundary) {
            ASSERT_EQ(comfort_class_of_mean_square(ms), comfort_class_of_db(db)) << db;
        }
    }
}

}  // namespace
}  // namespace halftruck
