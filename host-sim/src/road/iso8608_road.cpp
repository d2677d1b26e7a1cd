#include "road/iso8608_road.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "road/real_inverse_fft.hpp"

namespace halftruck::host {

namespace {

constexpr double kN0 = 0.1;      // cycle/m
constexpr double kNMin = 0.011;  // cycle/m
constexpr double kNMax = 2.83;   // cycle/m
constexpr double kMaxRoadSamples = 5e7;

using Spectrum = RealInverseFft;

// SplitMix64: a tiny, fully specified generator, so a seed means the same road
// everywhere (std's distributions are not specified bit for bit).
std::uint64_t next_random(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

}  // namespace

double iso8608_gd_n0(char road_class) {
    if (road_class < 'A' || road_class > 'H')
        throw InputError(std::string("ISO 8608 class '") + road_class + "': expected one of A to H");
    return 16e-6 * std::pow(4.0, road_class - 'A');
}

double iso8608_psd(char road_class, double n) {
    const double ratio = n / kN0;
    return iso8608_gd_n0(road_class) / (ratio * ratio);
}

RoadProfile iso8608_profile(char road_class, double length_m, double spacing_m, std::uint64_t seed) {
    iso8608_gd_n0(road_class);  // validates the class
    if (!std::isfinite(length_m) || !(length_m > 0.0))
        throw InputError("--length-m " + text::format_number(length_m) +
                         ": must be finite and greater than zero");
    if (!std::isfinite(spacing_m) || !(spacing_m > 0.0) || spacing_m > length_m)
        throw InputError("--spacing-m " + text::format_number(spacing_m) +
                         ": must be greater than zero and at most the length");
    const double samples = std::floor(length_m / spacing_m + 1e-9) + 1.0;
    if (samples > kMaxRoadSamples)
        throw InputError("--length-m " + text::format_number(length_m) + " at --spacing-m " +
                         text::format_number(spacing_m) + " makes " + text::format_number(samples) +
                         " samples (at most 5e7)");
    // The profile is periodic over its M = samples - 1 spacings, its lines on
    // the grid k / (M spacing): k / L itself when L is a whole number of
    // spacings. Amplitude sqrt(2 G_d(n) dn) each, so the variance per line is
    // G_d(n) dn.
    const auto count = static_cast<std::size_t>(samples);
    const std::size_t intervals = count - 1;
    const double whole = std::round(length_m / spacing_m);
    const double period_m = std::fabs(length_m / spacing_m - whole) <= 1e-9 * whole
                                ? length_m
                                : static_cast<double>(intervals) * spacing_m;
    const double dn = 1.0 / period_m;
    const long first = static_cast<long>(std::ceil(kNMin / dn));
    // Only lines the spacing can carry: at or above its Nyquist frequency
    // 1 / (2 spacing) (k >= M / 2) a line's samples fold onto a line below and
    // add to its variance (at 0.25 m by 30 to 90 % above 1.4 cycle/m).
    long last = static_cast<long>(std::floor(kNMax / dn));
    while (last >= first && 2 * static_cast<std::size_t>(last) >= intervals) --last;
    // One inverse real FFT of the line spectrum, X_k = A_k e^(i phi_k) / 2, so
    // that sample i is sum_k A_k cos(2 pi k i / M + phi_k): O(M log M) where
    // one sinusoid per line over every sample was O(M^2). The phases come in
    // line order from the seed, as before.
    Spectrum spectrum(intervals);
    std::uint64_t state = seed;
    for (long k = first; k <= last; ++k) {
        const double n = static_cast<double>(k) * dn;
        const double amplitude = std::sqrt(2.0 * iso8608_psd(road_class, n) * dn);
        const double phase = 2.0 * M_PI * static_cast<double>(next_random(state) >> 11) * 0x1.0p-53;
        spectrum.set(static_cast<std::size_t>(k), 0.5 * amplitude * std::cos(phase),
                     0.5 * amplitude * std::sin(phase));
    }
    RoadProfile profile;
    profile.distance_m.resize(count);
    for (std::size_t i = 0; i < count; ++i) profile.distance_m[i] = static_cast<double>(i) * spacing_m;
    profile.elevation_m = spectrum.inverse();
    profile.elevation_m.push_back(profile.elevation_m.front());  // periodic: sample M is sample 0
    const double base = profile.elevation_m.front();
    for (double& z : profile.elevation_m) z -= base;
    return profile;
}

RoadProfile iso8608_second_track(const RoadProfile& first, char road_class, double length_m, double spacing_m,
                                 std::uint64_t seed, double correlation) {
    if (!std::isfinite(correlation) || correlation < 0.0 || correlation > 1.0)
        throw InputError("--correlation " + text::format_number(correlation) + ": must be from 0 to 1");
    std::uint64_t state = seed ^ 0x5EC0D7AC4ull;  // a different, still reproducible, stream
    RoadProfile other = iso8608_profile(road_class, length_m, spacing_m, next_random(state));
    const double mix = std::sqrt(1.0 - correlation * correlation);
    for (std::size_t i = 0; i < other.elevation_m.size(); ++i)
        other.elevation_m[i] = correlation * first.elevation_m[i] + mix * other.elevation_m[i];
    return other;
}

}  // namespace halftruck::host
