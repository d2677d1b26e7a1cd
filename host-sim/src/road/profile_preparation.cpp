#include "road/profile_preparation.hpp"

#include <cmath>
#include <vector>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {

void detrend(RoadProfile& profile) {
    const auto& x = profile.distance_m;
    auto& z = profile.elevation_m;
    const double n = static_cast<double>(x.size());
    if (x.size() < 2) return;
    // Centred sums keep the normal equations well conditioned over kilometres.
    double mean_x = 0.0, mean_z = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        mean_x += x[i] / n;
        mean_z += z[i] / n;
    }
    double sxx = 0.0, sxz = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxx += (x[i] - mean_x) * (x[i] - mean_x);
        sxz += (x[i] - mean_x) * (z[i] - mean_z);
    }
    const double slope = sxz / sxx;
    for (std::size_t i = 0; i < x.size(); ++i) z[i] -= mean_z + slope * (x[i] - mean_x);
}

double follow_grade(RoadProfile& profile) {
    auto& x = profile.distance_m;
    auto& z = profile.elevation_m;
    const std::size_t n = x.size();
    if (n < 2) return 0.0;
    constexpr double kChordM = 8.0;  // kRunUpSamples at 5 cm
    std::size_t a = 1;
    while (a + 1 < n && x[a] - x[0] < kChordM) ++a;
    std::size_t b = n - 2;
    while (b > 0 && x[n - 1] - x[b] < kChordM) --b;
    const double run_up = (z[a] - z[0]) / (x[a] - x[0]);
    const double run_out = (z[n - 1] - z[b]) / (x[n - 1] - x[b]) - run_up;
    const double x0 = x[0], z0 = z[0];
    for (std::size_t i = 0; i < n; ++i) z[i] -= z0 + run_up * (x[i] - x0);
    return run_out;
}

namespace {

// Integral of the piecewise-linear profile from x[0] to `at`, flat outside.
class ProfileIntegral {
public:
    explicit ProfileIntegral(const RoadProfile& p)
        : x_(p.distance_m), z_(p.elevation_m), cumulative_(x_.size(), 0.0) {
        for (std::size_t i = 1; i < x_.size(); ++i)
            cumulative_[i] = cumulative_[i - 1] + 0.5 * (z_[i] + z_[i - 1]) * (x_[i] - x_[i - 1]);
    }

    // `hint` walks forward with monotonic queries, so the whole envelope is O(n).
    double at(double where, std::size_t& hint) const {
        const std::size_t n = x_.size();
        if (where <= x_[0]) return (where - x_[0]) * z_[0];
        if (where >= x_[n - 1]) return cumulative_[n - 1] + (where - x_[n - 1]) * z_[n - 1];
        while (hint + 1 < n && x_[hint + 1] <= where) ++hint;
        const double dx = where - x_[hint];
        const double slope = (z_[hint + 1] - z_[hint]) / (x_[hint + 1] - x_[hint]);
        return cumulative_[hint] + dx * (z_[hint] + 0.5 * slope * dx);
    }

private:
    const std::vector<double>& x_;
    const std::vector<double>& z_;
    std::vector<double> cumulative_;
};

}  // namespace

void envelope(RoadProfile& profile, double patch_length_m) {
    if (!std::isfinite(patch_length_m) || !(patch_length_m > 0.0))
        throw InputError("--envelope-m " + text::format_number(patch_length_m) + ": must be finite and > 0");
    if (profile.distance_m.size() < 2) return;
    const ProfileIntegral integral(profile);
    const double half = 0.5 * patch_length_m;
    std::vector<double> smoothed(profile.elevation_m.size());
    std::size_t lo_hint = 0, hi_hint = 0;
    for (std::size_t i = 0; i < smoothed.size(); ++i) {
        const double x = profile.distance_m[i];
        const double upper = integral.at(x + half, hi_hint);
        smoothed[i] = (upper - integral.at(x - half, lo_hint)) / patch_length_m;
    }
    profile.elevation_m = std::move(smoothed);
}

}  // namespace halftruck::host
