#include "road/iri.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {

namespace {

constexpr double kMaxIriSamples = 5e7;
constexpr double kUniformTolerance = 1e-6;  // relative; a printed spacing's rounding

using Matrix5 = std::array<std::array<double, 5>, 5>;

Matrix5 multiply(const Matrix5& a, const Matrix5& b) {
    Matrix5 p{};
    for (std::size_t i = 0; i < 5; ++i)
        for (std::size_t k = 0; k < 5; ++k)
            for (std::size_t j = 0; j < 5; ++j) p[i][j] += a[i][k] * b[k][j];
    return p;
}

// exp(M t) of the quarter car with its input as a fifth, constant state:
// the top-left 4x4 is the state transition matrix, the fifth column the
// response to a slope held over the step (Sayers' ST and PR). Scaling and
// squaring with a Taylor series: the scaled matrix has a norm below 1/2, so
// 20 terms are exact to rounding.
Matrix5 transition(double dt_s) {
    using G = GoldenCar;
    Matrix5 a{};
    a[0][1] = 1.0;
    a[1][0] = -G::k2;
    a[1][1] = -G::c;
    a[1][2] = G::k2;
    a[1][3] = G::c;
    a[2][3] = 1.0;
    a[3][0] = G::k2 / G::mu;
    a[3][1] = G::c / G::mu;
    a[3][2] = -(G::k1 + G::k2) / G::mu;
    a[3][3] = -G::c / G::mu;
    a[3][4] = G::k1 / G::mu;
    double norm = 0.0;
    for (const auto& row : a) {
        double sum = 0.0;
        for (double v : row) sum += std::fabs(v);
        norm = std::max(norm, sum * dt_s);
    }
    int squarings = 0;
    double scale = dt_s;
    while (norm > 0.5) {
        norm *= 0.5;
        scale *= 0.5;
        ++squarings;
    }
    Matrix5 term{}, sum{};
    for (std::size_t i = 0; i < 5; ++i) term[i][i] = sum[i][i] = 1.0;
    for (int n = 1; n <= 20; ++n) {
        Matrix5 next = multiply(term, a);
        for (auto& row : next)
            for (double& v : row) v *= scale / n;
        term = next;
        for (std::size_t i = 0; i < 5; ++i)
            for (std::size_t j = 0; j < 5; ++j) sum[i][j] += term[i][j];
    }
    for (int s = 0; s < squarings; ++s) sum = multiply(sum, sum);
    return sum;
}

struct Uniform {
    std::vector<double> z;
    double spacing_m = 0.0;
    bool resampled = false;
};

Uniform uniform_of(const RoadProfile& p, const std::string& source) {
    const auto& x = p.distance_m;
    const std::size_t n = x.size();
    if (n < 2 || p.elevation_m.size() != n)
        throw InputError(source + ": a profile needs at least two samples for its IRI");
    std::vector<double> dx(n - 1);
    for (std::size_t i = 1; i < n; ++i) dx[i - 1] = x[i] - x[i - 1];
    const double length = x.back() - x.front();
    const double mean = length / static_cast<double>(n - 1);
    Uniform u;
    const bool uniform = std::all_of(
        dx.begin(), dx.end(), [mean](double d) { return std::fabs(d - mean) <= kUniformTolerance * mean; });
    if (uniform) {
        u.z = p.elevation_m;
        u.spacing_m = mean;
        return u;
    }
    std::nth_element(dx.begin(), dx.begin() + static_cast<long>(dx.size() / 2), dx.end());
    const double spacing = dx[dx.size() / 2];
    const double samples = std::floor(length / spacing + 1e-9) + 1.0;
    // Four times its own samples at most: a spacing that varies that much is
    // not a profile's (a gap, or samples bunched together).
    if (!(samples <= kMaxIriSamples) || !(samples <= 4.0 * static_cast<double>(n) + 1000.0))
        throw InputError(source + ": its spacing varies, and made uniform at its median spacing " +
                         text::format_number(spacing) + " m it would need " + text::format_number(samples) +
                         " samples (at most 5e7, and at most four times its own)");
    u.spacing_m = spacing;
    u.resampled = true;
    u.z.resize(static_cast<std::size_t>(samples));
    std::size_t j = 0;
    for (std::size_t i = 0; i < u.z.size(); ++i) {
        const double xi = x.front() + static_cast<double>(i) * spacing;
        while (j + 2 < n && x[j + 1] < xi) ++j;
        const double f = std::clamp((xi - x[j]) / (x[j + 1] - x[j]), 0.0, 1.0);
        u.z[i] = p.elevation_m[j] + f * (p.elevation_m[j + 1] - p.elevation_m[j]);
    }
    return u;
}

}  // namespace

IriResult road_iri(const RoadProfile& profile, const std::string& source, double segment_m) {
    using G = GoldenCar;
    if (!(segment_m >= 0.0) || !std::isfinite(segment_m))
        throw InputError(source + ": IRI segment length " + text::format_number(segment_m) +
                         " m must be a finite number greater than zero");
    const Uniform u = uniform_of(profile, source);
    const double dx = u.spacing_m;
    if (!(dx <= G::max_spacing_m))
        throw InputError(source + ": spacing " + text::format_label(dx) +
                         " m is coarser than the 0.3 m the IRI needs (ASTM E1926: the golden car's "
                         "wheel responds to wavelengths down to about 1.3 m)");
    const std::size_t n = u.z.size();
    // In doubles first: a spacing of 1e-300 m must not overflow the count.
    const double base_samples = std::max(1.0, std::round(G::base_m / dx));
    const std::size_t base =
        base_samples + 2.0 <= static_cast<double>(n) ? static_cast<std::size_t>(base_samples) : n;
    if (n < base + 2)
        throw InputError(source + ": " + std::to_string(n) + " samples at " + text::format_label(dx) +
                         " m are too few for the IRI's 250 mm moving average and one step");
    IriResult r;
    r.spacing_m = dx;
    r.resampled = u.resampled;
    r.base_samples = base;
    const std::size_t steps = n - base;  // smoothed slopes (z[i + base] - z[i]) / (base dx)
    const double base_len = static_cast<double>(base) * dx;
    // The car starts at rest on the initial slope, taken over the first 11 m
    // (or the whole profile if shorter).
    const std::size_t lead =
        static_cast<std::size_t>(std::min(static_cast<double>(n - 1), std::round(G::lead_in_m / dx)));
    const double start_slope = (u.z[lead] - u.z[0]) / (static_cast<double>(lead) * dx);
    std::array<double, 4> s{start_slope, 0.0, start_slope, 0.0};
    const Matrix5 t = transition(dx / G::speed_mps);

    const double length = static_cast<double>(n - 1) * dx;
    const std::size_t segment_count =
        segment_m > 0.0 ? static_cast<std::size_t>(std::ceil(length / segment_m - 1e-9)) : 0;
    if (segment_m > 0.0 && segment_count > static_cast<std::size_t>(kMaxIriSamples))
        throw InputError(source + ": IRI segment length " + text::format_number(segment_m) + " m makes " +
                         std::to_string(segment_count) + " segments");
    std::vector<double> seg_sum(segment_count, 0.0);
    std::vector<std::size_t> seg_steps(segment_count, 0);
    double total = 0.0;
    for (std::size_t i = 0; i < steps; ++i) {
        const double slope = (u.z[i + base] - u.z[i]) / base_len;
        std::array<double, 4> next{};
        for (std::size_t row = 0; row < 4; ++row)
            next[row] =
                t[row][0] * s[0] + t[row][1] * s[1] + t[row][2] * s[2] + t[row][3] * s[3] + t[row][4] * slope;
        s = next;
        const double stroke = std::fabs(s[0] - s[2]);
        total += stroke;
        if (segment_count) {
            const double at_m = (static_cast<double>(i) + 0.5 * static_cast<double>(base)) * dx;
            const auto k = std::min(segment_count - 1, static_cast<std::size_t>(at_m / segment_m));
            seg_sum[k] += stroke;
            ++seg_steps[k];
        }
    }
    r.iri_m_per_km = 1000.0 * total / static_cast<double>(steps);
    const double x0 = profile.distance_m.front();
    for (std::size_t k = 0; k < segment_count; ++k) {
        IriSegment seg;
        seg.from_m = x0 + static_cast<double>(k) * segment_m;
        seg.to_m = x0 + std::min(length, static_cast<double>(k + 1) * segment_m);
        if (seg_steps[k] == 0 && k + 1 == segment_count && k > 0) {
            // A remainder past the last smoothed slope: part of the segment before.
            r.segments.back().to_m = seg.to_m;
            break;
        }
        if (seg_steps[k] == 0)
            throw InputError(source + ": IRI segment " + text::format_label(seg.from_m) + " to " +
                             text::format_label(seg.to_m) + " m holds no smoothed slope (segments of " +
                             text::format_number(segment_m) + " m are shorter than the spacing)");
        seg.iri_m_per_km = 1000.0 * seg_sum[k] / static_cast<double>(seg_steps[k]);
        r.segments.push_back(seg);
    }
    return r;
}

}  // namespace halftruck::host
