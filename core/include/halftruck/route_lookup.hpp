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

#include "halftruck/compact_route.hpp"
#include "halftruck/fixed_point.hpp"
#include "halftruck/road_position.hpp"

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
    static RouteGrid of(const CompactRoute& r) {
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
        g.spacing_ = static_cast<std::uint32_t>(spacing_units + 0.5);
        // The fast path's spacing with 16 more fraction bits, so that sample i is
        // within a unit of i times the spacing for any i: 2^32 < spacing_fine < 2^46.
        const double fine = r.spacing_m * RoadPosition::kUnitsPerM * 65536.0;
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
        while (g.spacing_bits_ < 32 && (std::uint64_t{1} << g.spacing_bits_) <= g.spacing_) ++g.spacing_bits_;
        g.fraction_recip_ = static_cast<std::uint32_t>(
            ((std::uint64_t{1} << (30 + g.spacing_bits_)) + g.spacing_ / 2) / g.spacing_);
        g.fast_ = g.unit_shift_ == 0 && g.index_shift_ == 16 && g.spacing_ < (std::uint32_t{1} << 30) &&
                  g.fine_recip_ != 0 && g.fine_recip_ <= UINT32_MAX;
        g.ok_ = true;
        return g;
    }

    bool ok() const { return ok_; }

    // Before the first sample: the first sample; after the last: the last, whole.
    RouteCell cell(RoadPosition x) const {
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
        return finish(k, rem >> 16);  // < 2^30 units
    }

private:
    // The fraction: (rem << (32 - b)) * fraction_recip >> 32, with b the bits of the
    // spacing (so the shifted rem fits 32 bits) and the reciprocal 2^(30 + b) /
    // spacing in (2^30, 2^31]: rem / spacing in Q30, within 2^-29.
    // rem in position units (2^(unit_shift - 32) m).
    RouteCell finish(std::uint64_t k, std::uint64_t rem) const {
        if (rem >= spacing_) return {static_cast<std::size_t>(k), std::uint32_t{1} << 30};
        const std::uint32_t scaled = static_cast<std::uint32_t>(rem) << (32 - spacing_bits_);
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
    int spacing_bits_ = 1;  // 2^(bits - 1) <= spacing < 2^bits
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

// Heights relative to a reference point of the route (a window's start), and
// slopes, in the model's formats. The generic form is a floating-point scalar:
// the whole counts are subtracted in integers, the fractions in the scalar.
template <typename L, typename C>
class RouteHeights {
public:
    static RouteHeights of(const CompactRoute& r, const RouteGrid& g, RoadPosition reference) {
        RouteHeights h{};
        h.quantum_ = static_cast<L>(r.quantum_m);
        h.slope_per_count_ = static_cast<C>(r.quantum_m / r.spacing_m);
        const RouteCell at = g.cell(reference);
        const RouteCounts c = counts_at(r, at);
        h.reference_counts_ = c.first;
        h.reference_fraction_ = static_cast<L>(static_cast<double>(at.fraction_q30) / 1073741824.0 * c.step);
        return h;
    }
    // quantum (c0 - ref + fraction step): the integer part exact, the rest below 2^16.
    L elevation(const CompactRoute& r, RouteCell cell) const {
        const RouteCounts c = counts_at(r, cell);
        const L along =
            static_cast<L>(cell.fraction_q30) * static_cast<L>(1.0 / 1073741824.0) * static_cast<L>(c.step);
        return (static_cast<L>(c.first - reference_counts_) + (along - reference_fraction_)) * quantum_;
    }
    C slope(const CompactRoute& r, RouteCell cell) const {
        return static_cast<C>(counts_at(r, cell).step) * slope_per_count_;
    }

private:
    L quantum_ = L(0);
    C slope_per_count_ = C(0);
    std::int32_t reference_counts_ = 0;  // the reference's height: whole counts
    L reference_fraction_ = L(0);        // and the rest, in counts
};

// Fixed point: heights in counts with 20 fraction bits (|counts| < 2^15, so a
// difference of two is below 2^36; 2^-20 counts of the coarsest quantum, 5 mm,
// is 4.8e-9 m, below the length format's 7.5e-9), times the quantum in Q(FL + 12)
// and the slope per count in Q(FC + 32): the result is the high word of the
// 64-bit product, no variable shift. A product within the format (|height| < 2^(31 -
// FL), |slope| < 2^(31 - FC)) is below 2^63; beyond, the difference is compared
// with its limit first and the result saturates (counted by the policy).
template <int FL, int FC, typename O>
class RouteHeights<Fixed<FL, O>, Fixed<FC, O>> {
public:
    using L = Fixed<FL, O>;
    using C = Fixed<FC, O>;

    static RouteHeights of(const CompactRoute& r, const RouteGrid& g, RoadPosition reference) {
        RouteHeights h{};
        const double q = r.quantum_m * static_cast<double>(std::uint64_t{1} << (FL + 12));
        const double k = r.quantum_m / r.spacing_m * static_cast<double>(std::uint64_t{1} << (FC + 32));
        h.quantum_ = q < 9.2e18 ? static_cast<std::int64_t>(q + 0.5) : INT64_MAX;
        h.slope_per_count_ = k < 9.2e18 ? static_cast<std::int64_t>(k + 0.5) : INT64_MAX;
        // The largest difference (Q20 counts) and step whose product stays in the
        // format, a millionth short of its end for the rounding of the scales.
        const double margin = 1.0 - 1e-6;
        h.height_limit_q20_ = static_cast<std::int64_t>(margin * L::kMax / r.quantum_m * 1048576.0);
        const double steps = margin * C::kMax / (r.quantum_m / r.spacing_m);
        h.step_limit_ = steps < 65536.0 ? static_cast<std::int32_t>(steps) : 65536;
        const RouteCell at = g.cell(reference);
        h.reference_q20_ = counts_q20(counts_at(r, at), at);
        return h;
    }
    L elevation(const CompactRoute& r, RouteCell cell) const {
        const std::int64_t difference = counts_q20(counts_at(r, cell), cell) - reference_q20_;
        if (difference > height_limit_q20_ || difference < -height_limit_q20_)
            return L::from_wide_raw(difference > 0 ? INT64_MAX : -INT64_MAX, 0, "route height");
        return L::from_raw(high_word_rounded(difference * quantum_));
    }
    C slope(const CompactRoute& r, RouteCell cell) const {
        const std::int32_t step = counts_at(r, cell).step;
        if (step > step_limit_ || step < -step_limit_)
            return C::from_wide_raw(step > 0 ? INT64_MAX : -INT64_MAX, 0, "route slope");
        return C::from_raw(high_word_rounded(std::int64_t{step} * slope_per_count_));
    }

private:
    // c0 + fraction step in Q20: the product (below 2^46) rounded half up from Q30.
    static std::int64_t counts_q20(RouteCounts c, RouteCell cell) {
        const std::int64_t along = std::int64_t{static_cast<std::int32_t>(cell.fraction_q30)} * c.step;
        return std::int64_t{c.first} * 1048576 + floor_shift(along + (1 << 9), 10);
    }
    // floor(v / 2^s), 1 <= s <= 63, without shifting a negative value: v + 2^63 in
    // unsigned (exact for every v), shifted, less 2^(63 - s).
    static std::int64_t floor_shift(std::int64_t v, int s) {
        constexpr std::uint64_t bias = std::uint64_t{1} << 63;
        return static_cast<std::int64_t>((static_cast<std::uint64_t>(v) + bias) >> s) -
               static_cast<std::int64_t>(bias >> s);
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
};

}  // namespace halftruck
