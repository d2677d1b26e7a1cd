// Detrending and contact-patch enveloping of recorded profiles.
#include "road/profile_preparation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "input_error_message.hpp"

namespace halftruck::host {
namespace {

RoadProfile sampled(double spacing, int count, double (*f)(double)) {
    RoadProfile p;
    for (int i = 0; i < count; ++i) {
        p.distance_m.push_back(spacing * i);
        p.elevation_m.push_back(f(spacing * i));
    }
    return p;
}

TEST(Detrend, RemovesGradeAndOffsetButKeepsTheUnevenness) {
    // 3 % grade, 2 m offset, and a 1 cm ripple of 2 m wavelength over whole periods.
    RoadProfile p = sampled(0.01, 10001, [](double x) { return 2.0 + 0.03 * x + 0.01 * std::sin(M_PI * x); });
    detrend(p);
    double max_error = 0.0;
    for (std::size_t i = 0; i < p.distance_m.size(); ++i)
        max_error =
            std::max(max_error, std::fabs(p.elevation_m[i] - 0.01 * std::sin(M_PI * p.distance_m[i])));
    // A sine over whole periods still correlates slightly with x (it is not
    // orthogonal to a line): the fitted line takes ~1e-4 m of it, not the grade.
    EXPECT_LT(max_error, 5e-4);
}

TEST(Envelope, AveragesOverThePatchExactly) {
    // A sine of wavelength w averaged over a patch L is attenuated by sinc(L/w).
    const double wavelength = 1.0, patch = 0.25;
    RoadProfile p = sampled(0.001, 20001, [](double x) { return 0.01 * std::sin(2.0 * M_PI * x); });
    envelope(p, patch);
    const double gain = std::sin(M_PI * patch / wavelength) / (M_PI * patch / wavelength);
    // Away from the ends, the exact moving average of the interpolated sine; the
    // linear interpolation at 1 mm spacing errs by (2 pi dx)^2/8 ~ 5e-6 relative.
    for (std::size_t i = 1000; i < 19000; i += 37)
        ASSERT_NEAR(p.elevation_m[i], gain * 0.01 * std::sin(2.0 * M_PI * p.distance_m[i]), 1e-7) << i;
}

TEST(Envelope, FillsANarrowDipTheTireBridges) {
    RoadProfile p;
    for (int i = 0; i <= 100; ++i) {
        p.distance_m.push_back(0.01 * i);
        p.elevation_m.push_back(i >= 48 && i <= 52 ? -0.02 : 0.0);  // a 4 cm wide, 2 cm deep crack
    }
    envelope(p, 0.2);
    // The patch sees 4 to 5 cm of crack in 20 cm: about a quarter of its depth.
    EXPECT_GT(p.elevation_m[50], -0.0055);
    EXPECT_LT(p.elevation_m[50], -0.0040);
    EXPECT_DOUBLE_EQ(p.elevation_m[0], 0.0);
}

TEST(Envelope, RefusesABadPatchLength) {
    RoadProfile p = sampled(0.1, 10, [](double) { return 0.0; });
    EXPECT_THAT(testing::input_error_message([&] { envelope(p, 0.0); }),
                ::testing::HasSubstr("--envelope-m 0"));
    EXPECT_THAT(testing::input_error_message([&] { envelope(p, NAN); }),
                ::testing::HasSubstr("--envelope-m"));
}

}  // namespace
}  // namespace halftruck::host
