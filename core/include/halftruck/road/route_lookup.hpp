// A compact route looked up from an integer position (road_position.hpp) in the
// model's own formats: the sample index and the fraction to the next sample in
// integer arithmetic, the height as counts times the quantum in the length
// format, the slope in the coefficient format. Everything that needs a division
// or a double is worked out once, at set-up; an evaluation costs a few integer
// multiplies with constant shifts and no library call (the ECUs have no
// double-precision hardware, and a Cortex-M3 shifts 64 bits by a variable
// amount in a dozen instructions).
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/fixed_point/fixed_point.hpp"
#include "halftruck/road/compact_route.hpp"
#include "halftruck/scalar/road_position.hpp"

namespace halftruck {

// Where a position falls on the route's grid: the sample at or before it and the
// fraction of the way to the next one, in Q30 (0 to 2^30).
struct RouteCell {
    std::size_t index;
    std::uint32_t fraction_q30;
};

class RouteGrid {
public:
    // Set-up (in double): the route must have passed check_route(). ok() is false
    // only for a route longer than the positions' range (2^31 m) or of 2^31
    // samples or more.
    [[gnu::cold]] static RouteGrid of(const CompactRoute& r) {
        RouteGrid g{};
        double spacing_units = r.spacing_m * RoadPosition::kUnitsPerM;
        const double length_units = static_cast<double>(r.count) * spacing_units;  // a sample of slack
        if (!(spacing_units >= 1.0 && length_units < 9.2e18 && r.count < (std::size_t{1} << 31))) return g;
        // A spacing of 0.5 m or more is measured in coarser units, so it fits 31 bits.
        while (spacing_units >= 2147483647.0) {
            ++g.unit_shift_;
            spacing_units /= 2.0;
        }
        g.begin_ = RoadPosition(r.begin_m);
        // NOLINTNEXTLINE(bugprone-incorrect-roundings): positive and below 2^32 (the loop above).
        g.spacing_ = static_cast<std::uint32_t>(spacing_units + 0.5);
        // The fast path's spacing with 16 more fraction bits, so that sample i is
        // within a unit of i times the spacing for any i: 2^32 < spacing_fine < 2^46.
        const double fine = r.spacing_m * RoadPosition::kUnitsPerM * 65536.0;
        // NOLINTNEXTLINE(bugprone-incorrect-roundings): positive and bounded: +0.5 rounds.
        g.spacing_fine_ = fine < 7.0e13 ? static_cast<std::uint64_t>(fine + 0.5) : 0;
        g.fine_recip_ = g.spacing_fine_ > (std::uint64_t{1} << 32) ? ~std::uint64_t{0} / g.spacing_fine_ : 0;
        g.last_cell_ = r.count - 2;
        // The index: (x >> index_shift) * index_recip >> 32, with x >> index_shift
        // below 2^32 and the reciprocal below 2^32 (both rounded down), is at most
        // two below the true index and never above: three corrections at most.
        // 16 (any route up to 65 km) unless the route is longer.
        const double length = length_units / static_cast<double>(std::uint64_t{1} << g.unit_shift_);
        g.index_shift_ = 16;
        while (g.index_shift_ < 31 && length >= 4294967296.0 * static_cast<double>(1u << g.index_shift_))
            ++g.index_shift_;
        const std::uint64_t index_recip = (std::uint64_t{1} << (32 + g.index_shift_)) / g.spacing_;
        if (index_recip > UINT32_MAX) return g;  // a spacing below 2^-16 m
        g.index_recip_ = static_cast<std::uint32_t>(index_recip);
        int bits = 1;  // 2^(bits - 1) <= spacing < 2^bits
        while (bits < 32 && (std::uint64_t{1} << bits) <= g.spacing_) ++bits;
        g.fraction_shift_ = 32 - bits;
        g.fraction_recip_ =
            static_cast<std::uint32_t>(((std::uint64_t{1} << (30 + bits)) + g.spacing_ / 2) / g.spacing_);
        g.fast_ = g.unit_shift_ == 0 && g.index_shift_ == 16 && g.spacing_ < (std::uint32_t{1} << 30) &&
                  g.fine_recip_ != 0 && g.fine_recip_ <= UINT32_MAX;
        g.ok_ = true;
        return g;
    }

    bool ok() const { return ok_; }

    // The positions of one cell k, for a cache: x with from <= x < from +
    // width has cell(x) == {k, fraction_inside(x - from)}. A width of 0: none.
    struct CellSpan {
        RoadPosition from{};
        std::uint32_t width = 0;
    };

    // Before the first sample: the first sample; after the last: the last, whole.
    RouteCell cell(RoadPosition x) const {
        CellSpan span;
        return cell(x, span);
    }
    // The same, and on the fast path the positions of the cell found (span,
    // else none). Cell k holds the positions whose 2^-48 m distance from the
    // first sample, rel 2^16, lies in [k spacing_fine, (k + 1) spacing_fine);
    // with rel 2^16 = k spacing_fine + rem, the positions rel - floor(rem / 2^16)
    // up to rel + ceil((spacing_fine - rem) / 2^16), exclusive; and for each
    // the remainder finish() gets is its distance from the first, as units.
    // The span stops a spacing (rounded to units) from its start, where
    // finish() says 1 (the cell's last unit, if any): below it the fraction
    // is fraction_inside()'s.
    RouteCell cell(RoadPosition x, CellSpan& span) const {
        const std::int64_t rel = (x - begin_).units();
        if (rel <= 0) return {0, 0};
        if (!fast_) return cell_far(static_cast<std::uint64_t>(rel));
        // A route under 65 km (x < 2^48 units) at a spacing under 0.25 m, in units of
        // 2^-48 m: x fits 64 bits, x >> 32 fits 32; the estimate is at most two
        // short, so at most three corrections.
        const std::uint64_t from = static_cast<std::uint64_t>(rel) << 16;
        std::uint32_t k = static_cast<std::uint32_t>((std::uint64_t{static_cast<std::uint32_t>(from >> 32)} *
                                                      static_cast<std::uint32_t>(fine_recip_)) >>
                                                     32);
        if (k > last_cell_) k = static_cast<std::uint32_t>(last_cell_);
        std::uint64_t rem = from - std::uint64_t{k} * spacing_fine_;
        for (int i = 0; i < 3 && rem >= spacing_fine_ && k < last_cell_; ++i) {
            ++k;
            rem -= spacing_fine_;
        }
        if (rem >= spacing_fine_) return {k, std::uint32_t{1} << 30};
        const std::uint64_t before = rem >> 16, after = (spacing_fine_ - rem + 0xFFFFu) >> 16;  // < 2^30
        span.from = x - RoadPosition::from_units(static_cast<std::int64_t>(before));
        span.width = static_cast<std::uint32_t>(before + after < spacing_ ? before + after : spacing_);
        return finish(k, before);
    }

    // finish()'s fraction for rem below the spacing on the fast path (span):
    // without its bound, which it never reaches there. The reciprocal is at
    // most 2^(30 + b) / spacing + 1/2 and rem at most spacing - 1, so the
    // fraction is below 2^30 (spacing - 1) / spacing + 1/2 = 2^30 - (2^30 /
    // spacing - 1/2), and spacing < 2^30.
    std::uint32_t fraction_inside(std::uint32_t rem) const {
        return static_cast<std::uint32_t>((std::uint64_t{rem << fraction_shift_} * fraction_recip_) >> 32);
    }

private:
    // The fraction: (rem << (32 - b)) * fraction_recip >> 32, with b the bits of the
    // spacing (so the shifted rem fits 32 bits) and the reciprocal 2^(30 + b) /
    // spacing in (2^30, 2^31]: rem / spacing in Q30, within 2^-29.
    // rem in position units (2^(unit_shift - 32) m).
    RouteCell finish(std::uint64_t k, std::uint64_t rem) const {
        if (rem >= spacing_) return {static_cast<std::size_t>(k), std::uint32_t{1} << 30};
        const std::uint32_t scaled = static_cast<std::uint32_t>(rem) << fraction_shift_;
        std::uint32_t f = static_cast<std::uint32_t>((std::uint64_t{scaled} * fraction_recip_) >> 32);
        if (f > (std::uint32_t{1} << 30)) f = std::uint32_t{1} << 30;
        return {static_cast<std::size_t>(k), f};
    }

    // Any other route: coarser units for spacings of 0.5 m and more, a larger
    // index shift for longer routes, in 64 bits; there the spacing is rounded to
    // a unit, so sample i is within i/2 units of i times the spacing.
    RouteCell cell_far(std::uint64_t from) const {
        from >>= unit_shift_;
        const std::uint64_t coarse = from >> index_shift_;
        std::uint64_t k = coarse > UINT32_MAX
                              ? last_cell_
                              : (std::uint64_t{static_cast<std::uint32_t>(coarse)} * index_recip_) >> 32;
        if (k > last_cell_) k = last_cell_;
        std::uint64_t rem = from - k * spacing_;
        for (int i = 0; i < 3 && rem >= spacing_ && k < last_cell_; ++i) {
            ++k;
            rem -= spacing_;
        }
        return finish(k, rem);
    }

    RoadPosition begin_{};
    std::size_t last_cell_ = 0;  // count - 2
    std::uint32_t spacing_ = 1;  // in 2^(unit_shift - 32) m
    std::uint32_t index_recip_ = 0;
    std::uint64_t spacing_fine_ = 0;  // the spacing in 2^-48 m (fast path)
    std::uint64_t fine_recip_ = 0;    // 2^64 / spacing_fine
    std::uint32_t fraction_recip_ = 0;
    int unit_shift_ = 0;
    int index_shift_ = 16;
    int fraction_shift_ = 31;  // 32 - b, 2^(b - 1) <= spacing < 2^b
    bool fast_ = false;
    bool ok_ = false;
};

// The counts at a cell: the one before and the step to the next (|step| < 2^16).
struct RouteCounts {
    std::int32_t first;
    std::int32_t step;
};
inline RouteCounts counts_at(const CompactRoute& r, RouteCell c) {
    const std::int32_t c0 = r.counts[c.index];
    return {c0, static_cast<std::int32_t>(r.counts[c.index + 1]) - c0};
}

// A route window as its lookup sees it (RoadSource::route): from and to on the
// grid, the chord of its run-up (route_grade.hpp), whose line through `from`
// is taken out of the window, and the grade it runs out on beyond `to`. Set-up
// input only.
struct RouteWindow {
    RoadPosition from{};
    RoadPosition to{};
    std::int64_t rise = 0;     // the run-up chord: counts over span samples
    std::int64_t span = 1;     // samples, >= 1
    double start_grade = 0.0;  // the same in m/m
    bool runs_out = false;     // the window's last sample lies after its first (else no run-out)
    double end_grade = 0.0;    // the run-out's grade less start_grade, m/m
};

// floor(v / 2^s), 1 <= s <= 63, without shifting a negative value: v + 2^63 in
// unsigned (exact for every v), shifted, less 2^(63 - s).
constexpr std::int64_t floor_shift(std::int64_t v, int s) {
    constexpr std::uint64_t bias = std::uint64_t{1} << 63;
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(v) + bias) >> s) -
           static_cast<std::int64_t>(bias >> s);
}

// How far beyond its end a route window continues its run-out grade
// (RoadSource::route()); level from there on.
inline constexpr double kRouteRunOutM = 150.0;

// A distance beyond a window's end, 0 <= past < 2^31 m, split into whole metres
// and a 32-bit fraction (the position's units are 2^-32 m).
struct PastSplit {
    std::int32_t metres;
    std::uint32_t fraction;
};
inline PastSplit split_past(RoadPosition past) {
    const auto u = static_cast<std::uint64_t>(past.units());
    return {static_cast<std::int32_t>(u >> 32), static_cast<std::uint32_t>(u)};
}

// Heights relative to a route window's start line (RouteWindow), and slopes,
// in the model's formats. The generic form is a floating-point scalar: the
// whole counts less the line's whole part in integers, exactly (span (c0 - ref)
// - rise (i - i0)), the fractions in the scalar.
template <typename L, typename C>
class RouteHeights {
public:
    [[gnu::cold]] static RouteHeights of(const CompactRoute& r, const RouteGrid& g, const RouteWindow& w) {
        RouteHeights h{};
        h.quantum_ = static_cast<L>(r.quantum_m);
        h.slope_per_count_ = static_cast<C>(r.quantum_m / r.spacing_m);
        const RouteCell at = g.cell(w.from);
        const RouteCounts c = counts_at(r, at);
        h.reference_counts_ = c.first;
        h.reference_fraction_ = static_cast<L>(static_cast<double>(at.fraction_q30) / 1073741824.0 * c.step);
        h.start_index_ = static_cast<std::int32_t>(at.index);
        h.start_fraction_ = static_cast<std::int32_t>(at.fraction_q30);
        // A level run-up: span 1, so the whole counts are exactly c0 - ref, as without a line.
        const bool level = w.rise == 0 || !(w.span >= 1 && w.span < (std::int64_t{1} << 31));
        h.rise_ = level ? 0 : static_cast<std::int32_t>(w.rise);
        h.span_ = level ? 1 : static_cast<std::int32_t>(w.span);
        h.inverse_span_ = static_cast<L>(1.0 / h.span_);
        h.grade_counts_ = static_cast<L>(static_cast<double>(h.rise_) / h.span_);
        h.grade_slope_ = level ? C(0) : static_cast<C>(w.start_grade);
        if (w.runs_out) {
            h.end_height_ = h.elevation(r, g.cell(w.to));
            h.end_grade_ = static_cast<L>(w.end_grade);
            h.end_slope_ = static_cast<C>(w.end_grade);
            h.far_height_ = h.run_out_height(split_past(RoadPosition(kRouteRunOutM)));
        }
        return h;
    }

    // What a cell's heights need of its samples (a lookup's cache keeps it): the
    // whole counts against the reference (or span times those against the line,
    // held), and the step to the next sample, converted to L.
    struct Cell {
        L whole;
        L step;
    };
    Cell cell(const CompactRoute& r, std::size_t index) const {
        const RouteCounts c = counts_at(r, {index, 0});
        if (rise_ == 0) return {static_cast<L>(c.first - reference_counts_), static_cast<L>(c.step)};
        // span times the whole counts against the line: |c0 - ref| < 2^16 and span
        // < 2^31, |rise| < 2^16 and i - i0 < 2^31, so below 2^48 in 64 bits; within
        // int32 (and so converted by one instruction) wherever the height is less
        // than 2^31 / span counts from the line (at 0.1 mm and 160 samples, 1.3 km);
        // beyond it is held at +-2^31.
        const std::int32_t di = static_cast<std::int32_t>(index) - start_index_;
        const std::int64_t whole =
            std::int64_t{span_} * (c.first - reference_counts_) - std::int64_t{rise_} * di;
        const std::int32_t held = whole > INT32_MAX    ? INT32_MAX
                                  : whole < -INT32_MAX ? -INT32_MAX
                                                       : static_cast<std::int32_t>(whole);
        return {static_cast<L>(held), static_cast<L>(c.step)};
    }

    // The height at a fraction of a cell inside the window.
    L elevation(const Cell& c, std::uint32_t fraction_q30) const {
        // The fraction is at most 2^30: as a signed value, one conversion with its scale.
        const L along = static_cast<L>(static_cast<std::int32_t>(fraction_q30)) *
                        static_cast<L>(1.0 / 1073741824.0) * c.step;
        const L rest = along - reference_fraction_;
        if (rise_ == 0) return (c.whole + rest) * quantum_;
        const std::int32_t df = static_cast<std::int32_t>(fraction_q30) - start_fraction_;
        const L line_rest = grade_counts_ * (static_cast<L>(df) * static_cast<L>(1.0 / 1073741824.0));
        return (c.whole * inverse_span_ + (rest - line_rest)) * quantum_;
    }
    L elevation(const CompactRoute& r, RouteCell cell) const {
        return elevation(this->cell(r, cell.index), cell.fraction_q30);
    }
    C slope(const Cell& c) const { return static_cast<C>(c.step) * slope_per_count_ - grade_slope_; }
    C slope(const CompactRoute& r, RouteCell cell) const { return slope(this->cell(r, cell.index)); }
    // Whether a cache may keep a slope for the cell's next lookups: always, in a
    // floating-point scalar.
    static constexpr bool keeps(C) { return true; }

    // The run-out, past (0 <= past < kRouteRunOutM) beyond the window's end.
    L run_out_height(PastSplit past) const {
        // past in 2^-23 m: below 150 2^23 < 2^31, one conversion.
        const std::int32_t scaled =
            static_cast<std::int32_t>((static_cast<std::uint32_t>(past.metres) << 23) | (past.fraction >> 9));
        return end_height_ + end_grade_ * (static_cast<L>(scaled) * static_cast<L>(1.0 / 8388608.0));
    }
    C run_out_slope() const { return end_slope_; }
    L far_height() const { return far_height_; }  // kRouteRunOutM and beyond

    // The largest |height| the window gives, inside it (at its samples and its
    // end) and in its run-out, in metres: a set-up check.
    [[gnu::cold]] double extent_m(const CompactRoute& r, const RouteGrid& g, RoadPosition from,
                                  RoadPosition to) const {
        const RouteCell a = g.cell(from), b = g.cell(to);
        double most = 0.0;
        const auto take = [&most](double m) {
            if (m > most) most = m;
            if (-m > most) most = -m;
        };
        for (std::size_t i = a.index + 1; i <= b.index; ++i) take(static_cast<double>(elevation(r, {i, 0})));
        take(static_cast<double>(elevation(r, b)));
        take(static_cast<double>(end_height_));
        take(static_cast<double>(far_height_));
        return most;
    }

private:
    L quantum_ = L(0);
    C slope_per_count_ = C(0);
    std::int32_t reference_counts_ = 0;  // the reference's height: whole counts
    L reference_fraction_ = L(0);        // and the rest, in counts
    std::int32_t start_index_ = 0;       // the window's start: its cell
    std::int32_t start_fraction_ = 0;
    std::int32_t rise_ = 0;  // the run-up's chord (0 and 1 when level)
    std::int32_t span_ = 1;
    L inverse_span_ = L(1);
    L grade_counts_ = L(0);  // rise / span, counts per sample
    C grade_slope_ = C(0);   // the same in m/m
    L end_height_ = L(0);    // the run-out: the height at the window's end,
    L end_grade_ = L(0);     // its grade against the run-up's,
    C end_slope_ = C(0);     // the same as a slope,
    L far_height_ = L(0);    // and the height from kRouteRunOutM on
};

// Fixed point: heights in counts with 20 fraction bits (|counts| < 2^15, so a
// difference of two is below 2^36; 2^-20 counts of the coarsest quantum, 5 mm,
// is 4.8e-9 m, below the length format's 7.5e-9), less the window's line (below),
// times the quantum in Q(FL + 12) and the slope per count in Q(FC + 32): the
// result is the high word of the 64-bit product, no variable shift. A product
// within the format (|height| < 2^(31 - FL), |slope| < 2^(31 - FC)) is below
// 2^63; beyond, the difference is compared with its limit first and the result
// saturates (counted by the policy).
//
// The line: G ((i - i0) + (f - f0) / 2^30) in Q20 counts, G = rise / span the
// run-up's grade in counts per sample in Q20, i, f the sample index and Q30
// fraction of the cell, i0, f0 the window start's; split as G (i - i0) +
// floor(G (f - f0) / 2^30), with G's rest below 2^-20 counts in 2^-52 counts,
// floor(rest (i - i0) / 2^32), so that the line stays within 2^-18 counts of
// the exact one over any window (G rounded to Q20 alone would drift by up to
// 2^-21 counts a sample: 1e-7 m over 100 m at 0.1 mm). Bounds, inside the
// window (i >= i0): |G| < 2^31 (set-up refuses a steeper run-up: more than
// 2048 counts a sample, a grade of 4 at 0.1 mm and 5 cm), 0 <= i - i0 < 2^31,
// |f - f0| <= 2^30, rest < 2^32: |G (i - i0)| < 2^62, |G (f - f0)| < 2^61,
// rest (i - i0) < 2^63 unsigned; the line is below 2^62 + 2^32, the counts'
// difference below 2^38, their difference below 2^63.
//
// The run-out beyond the window's end: its end height (the line's value at its
// end cell) plus its grade against the run-up's, in Q30 m/m (|grade| < 2),
// times the distance past the end, whole metres and a 32-bit fraction:
// grade metres + floor(grade fraction / 2^32), below 2^31 150 + 2^31, in Q30 m,
// rounded into the length format; from kRouteRunOutM on the height it reaches there.
template <int FL, int FC, typename O>
class RouteHeights<Fixed<FL, O>, Fixed<FC, O>> {
public:
    using L = Fixed<FL, O>;
    using C = Fixed<FC, O>;

    [[gnu::cold]] static RouteHeights of(const CompactRoute& r, const RouteGrid& g, const RouteWindow& w) {
        RouteHeights h{};
        const double q = r.quantum_m * static_cast<double>(std::uint64_t{1} << (FL + 12));
        const double k = r.quantum_m / r.spacing_m * static_cast<double>(std::uint64_t{1} << (FC + 32));
        // Both positive (a checked route) and bounded: +0.5 rounds.
        // NOLINTBEGIN(bugprone-incorrect-roundings)
        h.quantum_ = q < 9.2e18 ? static_cast<std::int64_t>(q + 0.5) : INT64_MAX;
        h.slope_per_count_ = k < 9.2e18 ? static_cast<std::int64_t>(k + 0.5) : INT64_MAX;
        // NOLINTEND(bugprone-incorrect-roundings)
        // The largest difference (Q20 counts) and step whose product stays in the
        // format, a millionth short of its end for the rounding of the scales
        // (held at 2^62: no difference is larger).
        const double margin = 1.0 - 1e-6;
        const double heights = margin * L::kMax / r.quantum_m * 1048576.0;
        h.height_limit_q20_ = heights < 4.6e18 ? static_cast<std::int64_t>(heights) : std::int64_t{1} << 62;
        const double steps = margin * C::kMax / (r.quantum_m / r.spacing_m);
        h.step_limit_ = steps < 65536.0 ? static_cast<std::int32_t>(steps) : 65536;
        const RouteCell at = g.cell(w.from);
        h.reference_q20_ = counts_q20(counts_at(r, at), at);
        h.start_index_ = static_cast<std::int32_t>(at.index);
        h.start_fraction_ = static_cast<std::int32_t>(at.fraction_q30);
        // G = rise 2^20 / span: whole Q20 units rounded down, the rest in 2^-32 of one.
        // |rise| < 2^17 (counts are 16-bit), so rise 2^20 < 2^37; rest < span < 2^31.
        h.ok_ = w.span >= 1 && w.span < (std::int64_t{1} << 31) && w.rise > -(std::int64_t{1} << 17) &&
                w.rise < (std::int64_t{1} << 17);
        if (h.ok_ && w.rise != 0) {
            const std::int64_t n = w.rise * 1048576;
            std::int64_t whole = n / w.span;
            if (whole * w.span > n) --whole;  // toward minus infinity
            const std::int64_t rest = n - whole * w.span;
            const double limit = C::kMax * (1.0 - 1e-9);
            h.ok_ =
                whole > -INT32_MAX && whole < INT32_MAX && w.start_grade < limit && w.start_grade > -limit;
            if (h.ok_) {
                h.grade_q20_ = static_cast<std::int32_t>(whole);
                h.grade_rest_ = static_cast<std::uint32_t>((static_cast<std::uint64_t>(rest) << 32) /
                                                           static_cast<std::uint64_t>(w.span));
                h.grade_slope_ = C::from_double(w.start_grade);
                h.line_ = true;
            }
        }
        if (w.runs_out) {
            const double grade = w.end_grade * 1073741824.0;  // Q30
            const double limit = C::kMax * (1.0 - 1e-9);
            if (h.ok_ && grade < 2147483647.0 && grade > -2147483647.0 && w.end_grade < limit &&
                w.end_grade > -limit) {
                h.end_grade_q30_ = static_cast<std::int32_t>(grade < 0.0 ? grade - 0.5 : grade + 0.5);
                h.end_slope_ = C::from_double(w.end_grade);
            } else {
                h.ok_ = false;
            }
            h.end_raw_ = h.wide_height(h.difference_q20(r, g.cell(w.to)));
        }
        h.far_raw_ = h.run_out_raw(split_past(RoadPosition(kRouteRunOutM)));
        h.far_height_ = held(h.far_raw_);
        if (!h.ok_) h.height_limit_q20_ = -1;  // every height saturates: refused by extent_m()
        return h;
    }

    // What a cell's heights need of its samples (a lookup's cache keeps it): its
    // first sample's Q20 counts less the reference's and less the line's part
    // that depends on the cell alone (G (i - i0) and the rest's), and the step
    // to the next sample. The same integers as difference_q20() sums, in
    // another order (no sum leaves 64 bits: the bounds above).
    struct Cell {
        std::int64_t base_q20;
        std::int32_t step;
    };
    Cell cell(const CompactRoute& r, std::size_t index) const {
        const RouteCounts c = counts_at(r, {index, 0});
        const std::int64_t base = std::int64_t{c.first} * 1048576 - reference_q20_;
        if (!line_) return {base, c.step};
        const std::int32_t di = static_cast<std::int32_t>(index) - start_index_;
        const std::int64_t line =
            wide_product(grade_q20_, di) +
            static_cast<std::int64_t>((std::uint64_t{grade_rest_} * static_cast<std::uint32_t>(di)) >> 32);
        return {base - line, c.step};
    }

    // The height at a fraction of a cell inside the window.
    L elevation(const Cell& c, std::uint32_t fraction_q30) const {
        const std::int64_t difference = difference_q20(c, fraction_q30);
        if (difference > height_limit_q20_ || difference < -height_limit_q20_)
            return L::from_wide_raw(difference > 0 ? INT64_MAX : -INT64_MAX, 0, "route height");
        return L::from_raw(high_word_rounded(difference * quantum_));
    }
    L elevation(const CompactRoute& r, RouteCell cell) const {
        return elevation(this->cell(r, cell.index), cell.fraction_q30);
    }
    C slope(const Cell& c) const {
        if (c.step > step_limit_ || c.step < -step_limit_)
            return C::from_wide_raw(c.step > 0 ? INT64_MAX : -INT64_MAX, 0, "route slope");
        const C segment = C::from_raw(high_word_rounded(std::int64_t{c.step} * slope_per_count_));
        return line_ ? segment - grade_slope_ : segment;
    }
    C slope(const CompactRoute& r, RouteCell cell) const { return slope(this->cell(r, cell.index)); }
    // Whether a cache may keep a slope for the cell's next lookups: not one on a
    // rail, which may have saturated (the policy then hears of each lookup's).
    static constexpr bool keeps(C slope) { return !slope.saturated(); }

    // The run-out, past (0 <= past < kRouteRunOutM) beyond the window's end.
    L run_out_height(PastSplit past) const {
        const std::int64_t raw = run_out_raw(past);
        if (raw > INT32_MAX || raw < -INT32_MAX) return L::from_wide_raw(raw, FL, "route run-out");
        return L::from_raw(static_cast<std::int32_t>(raw));
    }
    C run_out_slope() const { return end_slope_; }
    L far_height() const { return far_height_; }  // kRouteRunOutM and beyond

    // The largest |height| the window gives, inside it (at its samples and its
    // end) and in its run-out, in metres, before any saturation; infinite for a
    // window set-up refused (a run-up or run-out too steep). A set-up check.
    [[gnu::cold]] double extent_m(const CompactRoute& r, const RouteGrid& g, RoadPosition from,
                                  RoadPosition to) const {
        if (!ok_) return __builtin_huge_val();
        const RouteCell a = g.cell(from), b = g.cell(to);
        const double per_q20 = r.quantum_m / 1048576.0;
        double most = 0.0;
        const auto take = [&most](double m) {
            if (m > most) most = m;
            if (-m > most) most = -m;
        };
        for (std::size_t i = a.index + 1; i <= b.index; ++i)
            take(static_cast<double>(difference_q20(r, {i, 0})) * per_q20);
        take(static_cast<double>(difference_q20(r, b)) * per_q20);
        take(static_cast<double>(end_raw_) / L::kScale);
        take(static_cast<double>(far_raw_) / L::kScale);
        return most;
    }

private:
    // The counts at a cell less the reference's and the line's, in Q20 (bounds
    // above): c0 2^20 + round(f step / 2^10) - ref - (G (i - i0) + floor(rest (i
    // - i0) / 2^32) + floor(G (f - f0) / 2^30)).
    std::int64_t difference_q20(const Cell& c, std::uint32_t fraction_q30) const {
        // f step (below 2^46) rounded half up from Q30.
        const std::int64_t along = wide_product(static_cast<std::int32_t>(fraction_q30), c.step);
        const std::int64_t difference = c.base_q20 + floor_shift(along + (1 << 9), 10);
        if (!line_) return difference;  // a level run-up: no line to take out
        const std::int32_t df = static_cast<std::int32_t>(fraction_q30) - start_fraction_;
        return difference - floor_shift(wide_product(grade_q20_, df), 30);
    }
    std::int64_t difference_q20(const CompactRoute& r, RouteCell cell) const {
        return difference_q20(this->cell(r, cell.index), cell.fraction_q30);
    }
    // The height in Q(FL), in 64 bits (set-up: the run-out's end).
    std::int64_t wide_height(std::int64_t difference) const {
        if (difference > height_limit_q20_ || difference < -height_limit_q20_)
            return difference > 0 ? std::int64_t{1} << 40 : -(std::int64_t{1} << 40);
        return high_word_rounded(difference * quantum_);
    }
    // end + grade past, in Q(FL) in 64 bits: |end| < 2^41, the rise below 2^39 in Q30.
    std::int64_t run_out_raw(PastSplit past) const {
        const std::int64_t rise_q30 =
            std::int64_t{end_grade_q30_} * past.metres +
            floor_shift(std::int64_t{end_grade_q30_} * static_cast<std::int64_t>(past.fraction), 32);
        constexpr int shift = 30 - FL;  // rounded half up into Q(FL)
        if constexpr (shift > 0)
            return end_raw_ + floor_shift(rise_q30 + (std::int64_t{1} << (shift - 1)), shift);
        return end_raw_ + rise_q30;
    }
    // A 64-bit height held to the format without counting (set-up).
    static L held(std::int64_t raw) {
        return L::from_raw(raw > INT32_MAX    ? INT32_MAX
                           : raw < -INT32_MAX ? -INT32_MAX
                                              : static_cast<std::int32_t>(raw));
    }
    // c0 + fraction step in Q20: the product (below 2^46) rounded half up from Q30.
    static std::int64_t counts_q20(RouteCounts c, RouteCell cell) {
        const std::int64_t along = wide_product(static_cast<std::int32_t>(cell.fraction_q30), c.step);
        return std::int64_t{c.first} * 1048576 + floor_shift(along + (1 << 9), 10);
    }
    // round(v / 2^32), half up: |v| <= (2^31 - 1) 2^32 (the limits above), so v + 2^31
    // does not overflow and the result fits 31 bits and a sign.
    static std::int32_t high_word_rounded(std::int64_t v) {
        return static_cast<std::int32_t>(floor_shift(v + (std::int64_t{1} << 31), 32));
    }

    std::int64_t quantum_ = 0;          // Q(FL + 12)
    std::int64_t slope_per_count_ = 0;  // Q(FC + 32)
    std::int64_t height_limit_q20_ = 0;
    std::int64_t reference_q20_ = 0;  // the reference's height, Q20 counts
    std::int32_t step_limit_ = 0;
    std::int32_t start_index_ = 0;  // the window's start: its cell
    std::int32_t start_fraction_ = 0;
    std::int32_t grade_q20_ = 0;      // G: counts per sample in Q20, rounded down,
    std::uint32_t grade_rest_ = 0;    // and the rest in 2^-52 counts
    C grade_slope_ = C::from_raw(0);  // G as a slope
    bool line_ = false;               // G is not 0
    bool ok_ = true;                  // the line and the run-out fit their formats
    std::int32_t end_grade_q30_ = 0;  // the run-out's grade against the run-up's, Q30
    C end_slope_ = C::from_raw(0);    // the same as a slope
    std::int64_t end_raw_ = 0;        // the height at the window's end, Q(FL), 64 bits
    std::int64_t far_raw_ = 0;        // and at kRouteRunOutM beyond it
    L far_height_ = L::from_raw(0);
};

// The cell of a route window that one wheel's last lookup found, kept across
// lookups by whoever steps the wheel (RideSimulation, one per wheel): a wheel
// moves a few millimetres a step and stays in a 5 cm cell for several, so its
// next lookup only tests that it is still there and works out the fraction
// and the height, with the same operations on the same values as a lookup
// without it (RoadSource::at). Kept: a cell of the grid's fast path that lies
// inside the window whole, whose slope is exact (RouteHeights::keeps). Any
// position may come next (a standstill, a jump, backwards): one outside
// [from, from + width) is looked up in full and its cell kept instead.
template <typename L, typename C>
struct RouteCellCache {
    RoadPosition from{};      // the cell's first position
    std::uint32_t width = 0;  // its positions from `from`; 0: none kept
    C slope{};
    typename RouteHeights<L, C>::Cell cell{};
};

}  // namespace halftruck
