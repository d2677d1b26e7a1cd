// ISO 8608 random roads: the PSD of each class, reproducibility, bad input.
#include "iso8608_road.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "input_error_message.hpp"

namespace halftruck::host {
namespace {

using testing::input_error_message;

// One-sided PSD estimate at n = k / L from the periodogram of the samples.
double periodogram(const RoadProfile& p, double n) {
    std::complex<double> sum = 0.0;
    const double dx = p.distance_m[1] - p.distance_m[0];
    const std::size_t count = p.distance_m.size() - 1;  // whole periods: drop the closing sample
    for (std::size_t i = 0; i < count; ++i)
        sum += p.elevation_m[i] * std::polar(1.0, -2.0 * M_PI * n * p.distance_m[i]);
    const double length = static_cast<double>(count) * dx;
    return 2.0 * std::norm(sum) * dx * dx / length;
}

TEST(Iso8608Road, PsdInOctaveBandsMatchesEachClass) {
    const double length = 200.0;
    for (char c = 'A'; c <= 'H'; ++c) {
        const RoadProfile p = iso8608_profile(c, length, 0.05, 42);
        // Octave bands from 0.05 to 2 cycle/m, estimated on the lines k / L.
        for (double lo = 0.05; lo < 2.0; lo *= 2.0) {
            const double hi = std::min(2.0 * lo, 2.0);
            double measured = 0.0, expected = 0.0;
            for (double k = std::ceil(lo * length); k < hi * length; k += 1.0) {
                measured += periodogram(p, k / length);
                expected += iso8608_psd(c, k / length);
            }
            // The bar the issue sets is +-30 %; lines on the estimate's own grid
            // carry exactly their variance, so only the removed mean and rounding
            // separate the two.
            EXPECT_NEAR(measured / expected, 1.0, 0.3) << "class " << c << " band " << lo << " to " << hi;
        }
    }
}

TEST(Iso8608Road, ClassesScaleByFourInPsd) {
    EXPECT_DOUBLE_EQ(iso8608_gd_n0('A'), 16e-6);
    EXPECT_DOUBLE_EQ(iso8608_gd_n0('C'), 256e-6);
    EXPECT_DOUBLE_EQ(iso8608_gd_n0('H'), 262144e-6);
    EXPECT_DOUBLE_EQ(iso8608_psd('B', 0.2), 64e-6 / 4.0);  // (n/n0)^-2 at n = 2 n0
}

TEST(Iso8608Road, SeedReproducesTheProfileAndAnotherSeedDoesNot) {
    const RoadProfile a = iso8608_profile('C', 100.0, 0.1, 7);
    const RoadProfile b = iso8608_profile('C', 100.0, 0.1, 7);
    const RoadProfile c = iso8608_profile('C', 100.0, 0.1, 8);
    ASSERT_EQ(a.elevation_m.size(), 1001u);
    EXPECT_EQ(a.elevation_m, b.elevation_m);  // bit for bit
    EXPECT_NE(a.elevation_m, c.elevation_m);
    EXPECT_EQ(a.elevation_m.front(), 0.0);  // relative to the first sample
    EXPECT_DOUBLE_EQ(a.distance_m.back(), 100.0);
}

TEST(Iso8608Road, BadInputIsRefusedWithItsValue) {
    EXPECT_THAT(input_error_message([] { iso8608_profile('I', 100.0, 0.1, 1); }),
                ::testing::HasSubstr("'I'"));
    EXPECT_THAT(input_error_message([] { iso8608_profile('A', -1.0, 0.1, 1); }), ::testing::HasSubstr("-1"));
    EXPECT_THAT(input_error_message([] { iso8608_profile('A', 100.0, 0.0, 1); }),
                ::testing::HasSubstr("--spacing-m 0"));
    EXPECT_THAT(input_error_message([] { iso8608_profile('A', 1e9, 1e-3, 1); }),
                ::testing::HasSubstr("at most"));
}

}  // namespace
}  // namespace halftruck::host
