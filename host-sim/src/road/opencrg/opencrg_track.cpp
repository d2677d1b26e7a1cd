// Longitudinal profiles from an OpenCRG surface, evaluated as the OpenCRG C API
// evaluates z(u, v) on the grid: grid value (missing ones replaced), plus the
// reference line's elevation, plus banking times v.
#include <algorithm>
#include <cmath>
#include <limits>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "road/opencrg/opencrg_reader.hpp"

namespace halftruck::host {
namespace {

constexpr double kBorderTolerance = 1e-9;  // m; v this close to a long section is on it
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_complete(const CrgSurface& s) {
    const bool ok =
        s.rows >= 2 && s.cols >= 2 && s.v_m.size() == s.cols && s.elevation_m.size() == s.rows * s.cols &&
        (s.slope.empty() || s.slope.size() == s.rows) && (s.bank.empty() || s.bank.size() == s.rows);
    if (!ok) throw InputError(s.source_name + ": not a complete OpenCRG surface");
}

// The reference line's elevation per row, as the C API's calcRefLineZ: the
// slope integrated along u from REFERENCE_LINE_START_Z; with an END_Z, also
// backwards from it and the two blended so that both ends hold.
std::vector<double> reference_z(const CrgSurface& s) {
    const std::size_t n = s.rows;
    std::vector<double> z(n, s.z_start_m);
    if (s.slope.empty() && s.constant_slope == 0.0) return z;
    const auto rise = [&s](std::size_t i) {  // over the segment from row i-1 to row i
        return (s.slope.empty() ? s.constant_slope : s.slope[i]) * s.u_increment_m;
    };
    if (!s.has_z_end) {
        for (std::size_t i = 0; i + 1 < n; ++i) z[i + 1] = z[i] + rise(i + 1);
        return z;
    }
    std::vector<double> back(n);
    back[n - 1] = s.z_end_m;
    for (std::size_t i = n - 1; i > 0; --i) back[i - 1] = back[i] - rise(i);
    for (std::size_t i = 0; i + 2 < n; ++i) {
        const double f = static_cast<double>(i) / static_cast<double>(n - 1);
        z[i + 1] = (1.0 - f) * (z[i] + rise(i + 1)) + f * back[i + 1];
    }
    z[n - 1] = s.z_end_m;
    return z;
}

// One row with missing values replaced as GRID_NAN_MODE says: 2 (keep last)
// by the nearest valid value towards the right (lower v), else towards the
// left; 1 by zero; both plus GRID_NAN_OFFSET. 0 leaves them NaN.
void filled_row(const CrgSurface& s, std::size_t row, std::vector<double>& out) {
    const double* z = &s.elevation_m[row * s.cols];
    out.assign(z, z + s.cols);
    if (s.grid_nan_mode == 0) return;
    std::vector<bool> missing(s.cols);
    for (std::size_t c = 0; c < s.cols; ++c) missing[c] = std::isnan(out[c]);
    if (s.grid_nan_mode == 1) {
        for (double& x : out)
            if (std::isnan(x)) x = 0.0;
    } else {
        double last = kNaN;
        for (double& x : out) {
            if (std::isnan(x))
                x = last;
            else
                last = x;
        }
        for (std::size_t c = s.cols; c-- > 0;) {  // NaN still only at the right border
            if (std::isnan(out[c]))
                out[c] = last;
            else
                last = out[c];
        }
        if (std::isnan(out[0]))
            throw InputError(s.source_name + ": data row " + std::to_string(row + 1) +
                             " (u = " + text::format_number(s.u_at(row)) +
                             " m) has no valid elevation: every long section is NaN");
    }
    for (std::size_t c = 0; c < s.cols; ++c)
        if (missing[c]) out[c] += s.grid_nan_offset_m;
}

[[noreturn]] void no_value(const CrgSurface& s, std::size_t row, double v) {
    throw InputError(s.source_name + ": no elevation at u = " + text::format_number(s.u_at(row)) +
                     " m, v = " + text::format_number(v) +
                     " m: a missing value, which $ROAD_CRG_MODS GRID_NAN_MODE = 0 keeps missing");
}

// v inside [lo, hi] as BORDER_MODE_V 3 (repeat) or 4 (reflect) maps it.
double wrapped(double v, double lo, double hi, int mode) {
    const double width = hi - lo;
    double t = std::fmod(v - lo, 2.0 * width);
    if (t < 0.0) t += 2.0 * width;
    if (mode == 3) return lo + std::fmod(t, width);
    return t <= width ? lo + t : hi - (t - width);
}

double bank_at(const CrgSurface& s, std::size_t row) {
    return s.bank.empty() ? s.constant_bank : s.bank[row];
}

RoadProfile empty_profile(const CrgSurface& s) {
    RoadProfile p;
    p.distance_m.reserve(s.rows);
    p.elevation_m.reserve(s.rows);
    return p;
}

void check_finite(const CrgSurface& s, double v, const char* what) {
    if (!std::isfinite(v))
        throw InputError(s.source_name + ": " + what + " " + text::format_number(v) +
                         " is not a finite number");
}

}  // namespace

RoadProfile crg_track(const CrgSurface& s, double v_m) {
    check_complete(s);
    check_finite(s, v_m, "track v");
    const double lo = s.v_m.front(), hi = s.v_m.back();
    const bool outside = v_m < lo - kBorderTolerance || v_m > hi + kBorderTolerance;
    if (outside && s.border_mode_v == 0)
        throw InputError(s.source_name + ": track v = " + text::format_number(v_m) +
                         " m is beyond the long sections (v = " + text::format_number(lo) + " to " +
                         text::format_number(hi) +
                         " m), where $ROAD_CRG_OPTS BORDER_MODE_V = 0 gives no value");
    const bool wraps = outside && (s.border_mode_v == 3 || s.border_mode_v == 4);
    const double v = wraps ? wrapped(v_m, lo, hi, s.border_mode_v) : std::clamp(v_m, lo, hi);
    // The two long sections around v, and where v lies between them.
    std::size_t j = static_cast<std::size_t>(std::upper_bound(s.v_m.begin(), s.v_m.end(), v) - s.v_m.begin());
    j = std::clamp<std::size_t>(j, 1, s.cols - 1) - 1;
    double f = std::clamp((v - s.v_m[j]) / (s.v_m[j + 1] - s.v_m[j]), 0.0, 1.0);
    if (std::fabs(v - s.v_m[j]) <= kBorderTolerance) f = 0.0;
    if (std::fabs(v - s.v_m[j + 1]) <= kBorderTolerance) f = 1.0;

    const std::vector<double> zref = reference_z(s);
    RoadProfile p = empty_profile(s);
    std::vector<double> row;
    for (std::size_t r = 0; r < s.rows; ++r) {
        double z = s.border_offset_v_m;  // BORDER_MODE_V = 1 beyond the border: the offset alone
        if (!outside || s.border_mode_v != 1) {
            filled_row(s, r, row);
            const double grid = f == 0.0   ? row[j]
                                : f == 1.0 ? row[j + 1]
                                           : (1.0 - f) * row[j] + f * row[j + 1];
            if (std::isnan(grid)) no_value(s, r, v);
            // Banking at the track's own v (beyond the border: where it is queried).
            z = grid + zref[r] + bank_at(s, r) * (wraps ? v : std::clamp(v_m, lo, hi)) +
                (outside && !wraps ? s.border_offset_v_m : 0.0);
        }
        p.distance_m.push_back(static_cast<double>(r) * s.u_increment_m);
        p.elevation_m.push_back(z);
    }
    return p;
}

RoadProfile crg_band_mean(const CrgSurface& s, double v1_m, double v2_m) {
    check_complete(s);
    check_finite(s, v1_m, "band v1");
    check_finite(s, v2_m, "band v2");
    if (v1_m > v2_m)
        throw InputError(s.source_name + ": band v = " + text::format_number(v1_m) + " to " +
                         text::format_number(v2_m) + " m: v1 must not exceed v2");
    const auto first = std::lower_bound(s.v_m.begin(), s.v_m.end(), v1_m - kBorderTolerance) - s.v_m.begin();
    const auto last = std::upper_bound(s.v_m.begin(), s.v_m.end(), v2_m + kBorderTolerance) - s.v_m.begin();
    if (first >= last)
        throw InputError(
            s.source_name + ": no long section lies in the band v = " + text::format_number(v1_m) + " to " +
            text::format_number(v2_m) + " m (they are at v = " + text::format_number(s.v_m.front()) + " to " +
            text::format_number(s.v_m.back()) + " m)");
    const auto b = static_cast<std::size_t>(first), e = static_cast<std::size_t>(last);
    const double count = static_cast<double>(e - b);
    double v_mean = 0.0;
    for (std::size_t c = b; c < e; ++c) v_mean += s.v_m[c] / count;

    const std::vector<double> zref = reference_z(s);
    RoadProfile p = empty_profile(s);
    std::vector<double> row;
    for (std::size_t r = 0; r < s.rows; ++r) {
        filled_row(s, r, row);
        double sum = 0.0;
        for (std::size_t c = b; c < e; ++c) {
            if (std::isnan(row[c])) no_value(s, r, s.v_m[c]);
            sum += row[c];
        }
        p.distance_m.push_back(static_cast<double>(r) * s.u_increment_m);
        p.elevation_m.push_back(sum / count + zref[r] + bank_at(s, r) * v_mean);
    }
    return p;
}

double crg_elevation_at(const CrgSurface& s, double u_m, double v_m) {
    check_complete(s);
    const double ru = (u_m - s.u_start_m) / s.u_increment_m;
    const double last = static_cast<double>(s.rows - 1);
    if (!(ru >= -1e-9 && ru <= last + 1e-9) || !(v_m >= s.v_m.front() - kBorderTolerance) ||
        !(v_m <= s.v_m.back() + kBorderTolerance))
        throw InputError(s.source_name + ": u = " + text::format_number(u_m) +
                         " m, v = " + text::format_number(v_m) + " m lies outside the grid");
    const auto r0 = static_cast<std::size_t>(std::clamp(std::floor(ru), 0.0, last - 1.0));
    const double fu = std::clamp(ru - static_cast<double>(r0), 0.0, 1.0);
    const double v = std::clamp(v_m, s.v_m.front(), s.v_m.back());
    std::size_t j = static_cast<std::size_t>(std::upper_bound(s.v_m.begin(), s.v_m.end(), v) - s.v_m.begin());
    j = std::clamp<std::size_t>(j, 1, s.cols - 1) - 1;
    const double fv = std::clamp((v - s.v_m[j]) / (s.v_m[j + 1] - s.v_m[j]), 0.0, 1.0);
    const std::vector<double> zref = reference_z(s);
    std::vector<double> row;
    double z[2];
    for (std::size_t k = 0; k < 2; ++k) {
        const std::size_t r = r0 + k;
        filled_row(s, r, row);
        const double a = fv == 1.0 ? 0.0 : (1.0 - fv) * row[j];
        const double b = fv == 0.0 ? 0.0 : fv * row[j + 1];
        if ((fv != 1.0 && std::isnan(row[j])) || (fv != 0.0 && std::isnan(row[j + 1]))) no_value(s, r, v);
        z[k] = a + b + zref[r] + bank_at(s, r) * v;
    }
    return fu == 0.0 ? z[0] : fu == 1.0 ? z[1] : (1.0 - fu) * z[0] + fu * z[1];
}

}  // namespace halftruck::host
