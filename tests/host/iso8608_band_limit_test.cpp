// ISO 8608 roads at a coarse spacing: only frequency lines the spacing can
// carry (below its Nyquist frequency, 1 / (2 spacing)) are summed, so no line
// above it folds back onto the band below and every band keeps the class's
// variance.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>

#include "road/iso8608_road.hpp"

namespace halftruck::host {
namespace {

// The variance the profile carries on the lines k / L with lo <= k / L < hi:
// a discrete Fourier transform over whole periods (the closing sample dropped),
// 2 |X_k|^2 / N^2 per line, as a cosine of amplitude A carries A^2 / 2.
double band_variance(const RoadProfile& p, double length_m, double lo, double hi) {
    const std::size_t n = p.distance_m.size() - 1;
    double variance = 0.0;
    for (double k = std::ceil(lo * length_m); k < hi * length_m; k += 1.0) {
        std::complex<double> sum = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            sum += p.elevation_m[i] *
                   std::polar(1.0, -2.0 * M_PI * k * static_cast<double>(i) / static_cast<double>(n));
        variance += 2.0 * std::norm(sum) / (static_cast<double>(n) * static_cast<double>(n));
    }
    return variance;
}

double class_variance(char road_class, double length_m, double lo, double hi) {
    double variance = 0.0;
    for (double k = std::ceil(lo * length_m); k < hi * length_m; k += 1.0)
        variance += iso8608_psd(road_class, k / length_m) / length_m;
    return variance;
}

TEST(Iso8608BandLimit, ABandBelowNyquistKeepsTheClassVarianceAtCoarseSpacing) {
    // 0.25 m: Nyquist 2 cycle/m, inside the standard's band (to 2.83).
    const double length_m = 500.0, spacing_m = 0.25;
    for (const std::uint64_t seed : {1ull, 7ull, 2026ull}) {
        const RoadProfile p = iso8608_profile('C', length_m, spacing_m, seed);
        for (const auto& [lo, hi] : {std::pair{1.4, 2.0}, std::pair{1.0, 1.4}, std::pair{0.2, 0.4}}) {
            // 1e-6: the lines sit on the transform's own grid, so a band holds
            // exactly its lines' variance but for rounding; a line folded from
            // above Nyquist adds tens of percent.
            EXPECT_NEAR(band_variance(p, length_m, lo, hi) / class_variance('C', length_m, lo, hi), 1.0, 1e-6)
                << "seed " << seed << ", " << lo << " to " << hi << " cycle/m";
        }
    }
}

}  // namespace
}  // namespace halftruck::host
