// ISO 8608 random roads: the PSD of each class, reproducibility, bad input.
#include "road/iso8608_road.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <utility>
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

// The road as it was made before the inverse FFT: one sinusoid per frequency
// line k / L over every sample, A_k = sqrt(2 G(n_k) / L), the phases from the
// same SplitMix64 stream, relative to the first sample.
std::vector<double> sum_of_sinusoids(char road_class, double length_m, double spacing_m, std::uint64_t seed) {
    std::uint64_t state = seed;
    const auto next = [&state] {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    };
    const auto count = static_cast<std::size_t>(std::llround(length_m / spacing_m)) + 1;
    std::vector<double> z(count, 0.0);
    const double dn = 1.0 / length_m;
    for (long k = static_cast<long>(std::ceil(0.011 / dn));; ++k) {
        const double n = static_cast<double>(k) * dn;
        if (n > 2.83 || n >= 0.5 / spacing_m) break;
        const double a = std::sqrt(2.0 * iso8608_psd(road_class, n) * dn);
        const double phase = 2.0 * M_PI * static_cast<double>(next() >> 11) * 0x1.0p-53;
        for (std::size_t i = 0; i < count; ++i)
            z[i] += a * std::cos(2.0 * M_PI * n * static_cast<double>(i) * spacing_m + phase);
    }
    const double base = z.front();
    for (double& v : z) v -= base;
    return z;
}

TEST(Iso8608Road, TheInverseFftGivesTheRoadTheSinusoidsGaveForTheSameSeed) {
    for (const auto& [length, spacing] :
         {std::pair{100.0, 0.1}, std::pair{250.0, 0.05}, std::pair{60.0, 0.25}}) {
        const RoadProfile p = iso8608_profile('D', length, spacing, 9);
        const std::vector<double> direct = sum_of_sinusoids('D', length, spacing, 9);
        ASSERT_EQ(p.elevation_m.size(), direct.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < direct.size(); ++i)
            worst = std::max(worst, std::fabs(p.elevation_m[i] - direct[i]));
        // Rounding only: class D's elevations are decimetres; the direct sum's
        // cosines of arguments up to 2e3 rad lose ~1e-13 each over ~600 lines.
        EXPECT_LT(worst, 1e-10) << length << " m at " << spacing << " m";
    }
}

TEST(Iso8608Road, ARoadOfHundredsOfKilometresHasItsLinesVarianceExactly) {
    const double length = 200e3, spacing = 0.05;  // 4 million samples
    const RoadProfile p = iso8608_profile('B', length, spacing, 1);
    ASSERT_EQ(p.elevation_m.size(), 4'000'001u);
    EXPECT_EQ(p.elevation_m.back(), p.elevation_m.front());  // periodic over its length
    // Parseval over one period: the variance is the sum of the lines' G(n) dn.
    const std::size_t m = p.elevation_m.size() - 1;
    double mean = 0.0, var = 0.0, expected = 0.0;
    for (std::size_t i = 0; i < m; ++i) mean += p.elevation_m[i] / static_cast<double>(m);
    for (std::size_t i = 0; i < m; ++i)
        var += (p.elevation_m[i] - mean) * (p.elevation_m[i] - mean) / static_cast<double>(m);
    for (long k = static_cast<long>(std::ceil(0.011 * length));
         k <= static_cast<long>(std::floor(2.83 * length)); ++k)
        expected += iso8608_psd('B', static_cast<double>(k) / length) / length;
    EXPECT_NEAR(var / expected, 1.0, 1e-9);
}

TEST(Iso8608Road, ALengthNotAWholeNumberOfSpacingsPutsTheLinesOnTheSamplesPeriod) {
    const RoadProfile p = iso8608_profile('C', 100.03, 0.1, 2);
    ASSERT_EQ(p.elevation_m.size(), 1001u);  // 0 to 100 m
    const std::vector<double> same_on_100 = sum_of_sinusoids('C', 100.0, 0.1, 2);
    for (std::size_t i = 0; i < same_on_100.size(); ++i) EXPECT_NEAR(p.elevation_m[i], same_on_100[i], 1e-10);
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
