// The comfort-limit map: a route's comfort speed limits worked out once on the
// host (`halftruck map`, the spec's full search on every look-ahead window) and
// held in flash beside the route, so that the monitor's look-ahead is a lookup.
//
// For each payload (sprung mass and pitch inertia), one limit per cell of a
// fixed grid along the route (cell i covers [begin + i * cell, begin + (i+1) *
// cell)). A cell's limit is the lowest of the window limits that apply anywhere
// in it, and over a connected rough stretch (non-level windows whose apply
// ranges join, as LookaheadLimits::query() joins them) also the lowest of the
// stretch's windows that reach beyond it: so the limit ahead of the front axle
// is the lowest over the cells from the axle's to the end of the look-ahead.
//
// The image, little endian throughout (docs/map.md has it byte by byte):
//   0  'H' 'T' 'L' 'M'           magic
//   4  u16 version (2)           6  u16 header bytes (64 + 8 P: where the cells start)
//   8  u16 payloads P            10 u16 metric: 0 the RCL, 1 ISO 2631-1's MTVV
//   12 u32 route checksum        16 u32 route samples
//   20 u32 cell spacing, mm      24 u32 cells C
//   28 u32 window length, mm     (the geometry it was built with: for the reader's eyes)
//   32 f64 route begin, m        40 f64 route length, m
//   48 f64 route spacing, m      56 u32 window hop, mm
//   60 f32 the metric's threshold: the RCL's limit in dB, or the MTVV's in m/s^2
//   64 P x {f32 sprung mass kg, f32 pitch inertia kg m^2}, strictly increasing mass
//   then P x C u16 cells, payload by payload: bits 15-14 the status (0 found,
//   1 above range, 2 below range), bits 13-0 the limit in 0.1 km/h
//   then u32 CRC-32 (crc32.hpp) of every byte before it.
// Version 1 (before the metric) had 0 at offsets 10 and 60 and was always
// built by the RCL against 113 dB: it is read as that.
//
// open() checks everything once (O(image + route), at start-up); the lookups
// after are O(1), or O(cells) for a range. No heap, no state but the pointer.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/base/crc32.hpp"
#include "halftruck/comfort/comfort_metric.hpp"
#include "halftruck/comfort/ride_comfort.hpp"
#include "halftruck/road/compact_route.hpp"

namespace halftruck {

inline constexpr std::uint8_t kMapMagic[4] = {'H', 'T', 'L', 'M'};
inline constexpr std::uint16_t kMapVersion = 2;
inline constexpr std::uint16_t kMapVersionWithoutMetric = 1;  // still read: the RCL, 113 dB
inline constexpr std::size_t kMapFixedHeaderBytes = 64;
inline constexpr std::size_t kMapPayloadBytes = 8;
inline constexpr std::size_t kMapCrcBytes = 4;
inline constexpr std::size_t kMapMaxPayloads = 32;  // a bound on the mass search per lookup
inline constexpr std::uint32_t kMapMinCellMm = 10;
inline constexpr std::uint32_t kMapMaxCellMm = 1000000;
inline constexpr std::uint16_t kMapLimitMask = 0x3FFF;  // 0.1 km/h: up to 1638.3 km/h

// Field offsets in the fixed header.
namespace map_offset {
inline constexpr std::size_t version = 4, header_bytes = 6, payloads = 8, metric = 10;
inline constexpr std::size_t route_checksum = 12, route_samples = 16, cell_mm = 20, cells = 24;
inline constexpr std::size_t window_length_mm = 28, route_begin_m = 32, route_length_m = 40;
inline constexpr std::size_t route_spacing_m = 48, window_hop_mm = 56, threshold = 60;
}  // namespace map_offset

enum class CellStatus : std::uint8_t {
    found = 0,        // the limit is the largest comfortable speed, to 0.1 km/h
    above_range = 1,  // nothing over the limit up to the search's top (the limit is that top)
    below_range = 2,  // already the search's bottom is over (the limit is that bottom)
    invalid = 3,      // never in a valid image; returned for a lookup that cannot be answered
};

constexpr const char* cell_status_name(CellStatus s) {
    switch (s) {
        case CellStatus::found:
            return "found";
        case CellStatus::above_range:
            return "above_range";
        case CellStatus::below_range:
            return "below_range";
        case CellStatus::invalid:
            break;
    }
    return "invalid";
}

struct CellLimit {
    CellStatus status = CellStatus::invalid;
    std::uint16_t limit_dkmh = 0;  // 0.1 km/h
    float limit_kmh() const { return static_cast<float>(limit_dkmh) * 0.1f; }
};

constexpr std::uint16_t encode_cell(CellStatus s, std::uint16_t limit_dkmh) {
    return static_cast<std::uint16_t>((static_cast<unsigned>(s) << 14) | (limit_dkmh & kMapLimitMask));
}
constexpr CellLimit decode_cell(std::uint16_t v) {
    return {static_cast<CellStatus>(v >> 14), static_cast<std::uint16_t>(v & kMapLimitMask)};
}

// The cells of a route of length_m at cell_mm: the route's end falls in the last.
constexpr std::size_t map_cell_count(double length_m, std::uint32_t cell_mm) {
    return static_cast<std::size_t>(length_m / (static_cast<double>(cell_mm) * 1e-3) + 1e-9) + 1;
}

namespace map_detail {

inline std::uint64_t bits_of(double v) {
    static_assert(sizeof(double) == 8, "IEEE 754 binary64 doubles");
    std::uint64_t u = 0;
    __builtin_memcpy(&u, &v, sizeof u);
    return u;
}
inline double double_of(std::uint64_t u) {
    double v = 0.0;
    __builtin_memcpy(&v, &u, sizeof v);
    return v;
}
inline float float_of(std::uint32_t u) {
    static_assert(sizeof(float) == 4, "IEEE 754 binary32 floats");
    float v = 0.0f;
    __builtin_memcpy(&v, &u, sizeof v);
    return v;
}
constexpr std::uint16_t u16_at(const std::uint8_t* p) {
    return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
constexpr std::uint32_t u32_at(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(u16_at(p)) | (static_cast<std::uint32_t>(u16_at(p + 2)) << 16);
}
constexpr std::uint64_t u64_at(const std::uint8_t* p) {
    return static_cast<std::uint64_t>(u32_at(p)) | (static_cast<std::uint64_t>(u32_at(p + 4)) << 32);
}

}  // namespace map_detail

// CRC-32 of the route as the map sees it: u32 samples, f64 begin, spacing,
// quantum and base elevation (IEEE 754, little endian), then every count as
// i16. A map built from other heights, another grid or another quantum does
// not match. O(samples): once, at start-up.
[[gnu::cold]] inline std::uint32_t route_checksum(const CompactRoute& r) {
    Crc32 c;
    c.add_u32(static_cast<std::uint32_t>(r.count));
    c.add_u64(map_detail::bits_of(r.begin_m)).add_u64(map_detail::bits_of(r.spacing_m));
    c.add_u64(map_detail::bits_of(r.quantum_m)).add_u64(map_detail::bits_of(r.base_elevation_m));
    if (r.counts != nullptr)
        for (std::size_t i = 0; i < r.count; ++i) c.add_u16(static_cast<std::uint16_t>(r.counts[i]));
    return c.value();
}

enum class MapStatus {
    ok,
    no_image,                 // null bytes
    truncated,                // shorter than its header says (or than a header)
    bad_magic,                // not a comfort-limit map
    unsupported_version,      // another format version
    bad_header,               // header size, payload count, metric or threshold inconsistent
    size_mismatch,            // longer than header + cells + CRC
    crc_mismatch,             // a byte changed since it was built
    bad_route,                // the route given to open() is not a valid route
    route_mismatch,           // built for a route of another grid (samples, begin, length, spacing)
    route_checksum_mismatch,  // built for other heights on the same grid
    bad_cell_spacing,         // cell spacing out of 10 mm to 1 km, or cell count not the route's
    bad_payload,              // a mass or inertia not finite and positive
    payloads_out_of_order,    // masses not strictly increasing
    bad_cell,                 // a cell with status code 3
    not_open,                 // a lookup on a map that did not open
    metric_mismatch,          // built by another measure or threshold than the monitor judges by
};

constexpr const char* describe(MapStatus s) {
    switch (s) {
        case MapStatus::ok:
            return "ok";
        case MapStatus::no_image:
            return "no map image";
        case MapStatus::truncated:
            return "the map image is truncated (shorter than its header says)";
        case MapStatus::bad_magic:
            return "not a comfort-limit map (magic is not 'HTLM')";
        case MapStatus::unsupported_version:
            return "the map's format version is neither 1 nor 2 (a newer halftruck wrote it)";
        case MapStatus::bad_header:
            return "the map's header is inconsistent (header size, payload count, metric or threshold)";
        case MapStatus::size_mismatch:
            return "the map image is longer than its header, cells and CRC";
        case MapStatus::crc_mismatch:
            return "the map's CRC-32 does not match its bytes (corrupt image)";
        case MapStatus::bad_route:
            return "the route to check the map against is not a valid route";
        case MapStatus::route_mismatch:
            return "the map was built for a route of another length, spacing or sample count";
        case MapStatus::route_checksum_mismatch:
            return "the map was built for another route (route checksum differs)";
        case MapStatus::bad_cell_spacing:
            return "the map's cell spacing or cell count does not fit the route";
        case MapStatus::bad_payload:
            return "a payload's sprung mass or pitch inertia is not finite and positive";
        case MapStatus::payloads_out_of_order:
            return "the map's payloads are not in strictly increasing sprung mass";
        case MapStatus::bad_cell:
            return "a cell of the map has an invalid status code";
        case MapStatus::not_open:
            return "the map is not open";
        case MapStatus::metric_mismatch:
            return "the map was built by another comfort measure or threshold than the monitor's calibration";
    }
    return "unknown";
}

// Which payloads a measured sprung mass falls between.
enum class LoadStatus {
    ok,
    below_lightest,  // lighter than the lightest payload: a fault, the monitor searches itself
    above_heaviest,  // heavier than the heaviest: the same
    not_finite,      // NaN or infinity: the same
    not_open,
};

struct PayloadPick {
    LoadStatus status = LoadStatus::not_open;
    std::size_t lower = 0;  // the payloads around the mass (equal when it is one of them)
    std::size_t upper = 0;
};

struct MapLimit {
    LoadStatus load = LoadStatus::not_open;
    CellLimit limit{};     // invalid unless load is ok
    std::size_t cell = 0;  // the (first) cell where that limit is
};

class ComfortLimitMap {
public:
    // The bytes (flash) and the route must outlive the map. Anything but ok
    // leaves the map closed: every lookup then answers not_open / invalid.
    [[gnu::cold]] MapStatus open(const std::uint8_t* bytes, std::size_t n, const CompactRoute& route) {
        using namespace map_detail;
        *this = ComfortLimitMap{};
        if (bytes == nullptr) return MapStatus::no_image;
        if (n < kMapFixedHeaderBytes + kMapCrcBytes) return MapStatus::truncated;
        for (std::size_t i = 0; i < 4; ++i)
            if (bytes[i] != kMapMagic[i]) return MapStatus::bad_magic;
        const std::uint16_t version = u16_at(bytes + map_offset::version);
        if (version != kMapVersion && version != kMapVersionWithoutMetric)
            return MapStatus::unsupported_version;
        const std::size_t payloads = u16_at(bytes + map_offset::payloads);
        const std::size_t header = u16_at(bytes + map_offset::header_bytes);
        const std::uint16_t metric = u16_at(bytes + map_offset::metric);
        const std::uint32_t threshold_bits = u32_at(bytes + map_offset::threshold);
        const float threshold = float_of(threshold_bits);
        const bool metric_ok = version == kMapVersionWithoutMetric
                                   ? metric == 0 && threshold_bits == 0
                                   : metric <= static_cast<std::uint16_t>(ComfortMetric::iso2631) &&
                                         (metric == static_cast<std::uint16_t>(ComfortMetric::rcl)
                                              ? threshold > 0.0f && threshold < 1000.0f    // dB
                                              : threshold > 0.0f && threshold <= 100.0f);  // m/s^2
        if (payloads == 0 || payloads > kMapMaxPayloads ||
            header != kMapFixedHeaderBytes + kMapPayloadBytes * payloads || !metric_ok)
            return MapStatus::bad_header;
        const std::uint64_t cells = u32_at(bytes + map_offset::cells);
        const std::uint64_t size = header + 2u * payloads * cells + kMapCrcBytes;
        if (n < size) return MapStatus::truncated;
        if (n > size) return MapStatus::size_mismatch;
        if (crc32(bytes, n - kMapCrcBytes) != u32_at(bytes + n - kMapCrcBytes))
            return MapStatus::crc_mismatch;

        if (check_route(route) != RouteStatus::ok) return MapStatus::bad_route;
        const double begin_m = double_of(u64_at(bytes + map_offset::route_begin_m));
        const double length_m = double_of(u64_at(bytes + map_offset::route_length_m));
        const double spacing_m = double_of(u64_at(bytes + map_offset::route_spacing_m));
        if (u32_at(bytes + map_offset::route_samples) != route.count || begin_m != route.begin_m ||
            spacing_m != route.spacing_m || length_m != route.end_m() - route.begin_m)
            return MapStatus::route_mismatch;
        if (u32_at(bytes + map_offset::route_checksum) != route_checksum(route))
            return MapStatus::route_checksum_mismatch;
        const std::uint32_t cell_mm = u32_at(bytes + map_offset::cell_mm);
        if (cell_mm < kMapMinCellMm || cell_mm > kMapMaxCellMm || cells != map_cell_count(length_m, cell_mm))
            return MapStatus::bad_cell_spacing;
        float previous = 0.0f;
        for (std::size_t p = 0; p < payloads; ++p) {
            const std::uint8_t* at = bytes + kMapFixedHeaderBytes + kMapPayloadBytes * p;
            const float mass = float_of(u32_at(at)), inertia = float_of(u32_at(at + 4));
            if (!(mass > 0.0f && mass < 1e30f) || !(inertia > 0.0f && inertia < 1e30f))
                return MapStatus::bad_payload;
            if (p > 0 && !(mass > previous)) return MapStatus::payloads_out_of_order;
            previous = mass;
        }
        for (std::size_t i = 0; i < payloads * cells; ++i)
            if (decode_cell(u16_at(bytes + header + 2 * i)).status == CellStatus::invalid)
                return MapStatus::bad_cell;
        bytes_ = bytes;
        metric_ = static_cast<ComfortMetric>(metric);
        threshold_ = version == kMapVersionWithoutMetric ? static_cast<float>(kComfortLimitDb) : threshold;
        payloads_ = payloads;
        cells_ = static_cast<std::size_t>(cells);
        cell_mm_ = cell_mm;
        per_cell_m_ = 1.0 / cell_m();
        begin_m_ = begin_m;
        length_m_ = length_m;
        return MapStatus::ok;
    }

    bool is_open() const { return bytes_ != nullptr; }
    // What the map's limits were searched by: the measure and its threshold
    // (dB for the RCL, m/s^2 for the MTVV), as float in the image.
    ComfortMetric metric() const { return metric_; }
    float threshold() const { return threshold_; }
    // Whether it answers for a monitor judging by `metric` against `threshold`
    // (the calibration's limit_db or limit_mps2, to the float the image holds).
    bool judged_as(ComfortMetric metric, double threshold) const {
        return is_open() && metric == metric_ && static_cast<float>(threshold) == threshold_;
    }
    std::size_t payload_count() const { return payloads_; }
    std::size_t cell_count() const { return cells_; }
    std::uint32_t cell_mm() const { return cell_mm_; }
    double cell_m() const { return static_cast<double>(cell_mm_) * 1e-3; }
    double route_begin_m() const { return begin_m_; }
    double route_length_m() const { return length_m_; }
    float payload_mass_kg(std::size_t p) const { return payload_field(p, 0); }
    float payload_pitch_inertia_kgm2(std::size_t p) const { return payload_field(p, 4); }

    // The cell holding x_m (clamped to the route's cells); its start is
    // begin + cell * cell_m.
    std::size_t cell_of(double x_m) const {
        if (cells_ == 0) return 0;
        // A multiply, not a division (the monitor asks twice a tick, and an ECU
        // divides doubles in software), then one nudge where it rounded below a
        // cell's edge, so the cell is the division's.
        const double u = (x_m - begin_m_) * per_cell_m_;
        if (!(u > 0.0)) return 0;
        if (u >= static_cast<double>(cells_ - 1)) return cells_ - 1;
        std::size_t k = static_cast<std::size_t>(u);
        if (k + 1 < cells_ && x_m - begin_m_ >= static_cast<double>(k + 1) * cell_m()) ++k;
        return k;
    }

    // The same from a position in whole millimetres past the route's begin
    // (an integer odometer, up to 4 294 km: no floating point, no 64-bit division).
    std::size_t cell_of_mm(std::uint32_t offset_mm) const {
        if (cells_ == 0) return 0;
        const std::uint32_t c = offset_mm / cell_mm_;
        return c >= cells_ ? cells_ - 1 : static_cast<std::size_t>(c);
    }

    // One payload's cell; invalid when either is out of range or the map is closed.
    CellLimit limit(std::size_t payload, std::size_t cell) const {
        if (!is_open() || payload >= payloads_ || cell >= cells_) return {};
        return decode_cell(map_detail::u16_at(bytes_ + header_bytes() + 2 * (payload * cells_ + cell)));
    }

    // The payloads around a measured sprung mass. Outside the map's payloads
    // (lighter than the lightest, heavier than the heaviest) the map has no
    // answer: the limit is not guaranteed to move either way with the mass,
    // so the monitor treats it as a fault and searches itself. At most
    // kMapMaxPayloads comparisons.
    PayloadPick pick_payloads(float mass_kg) const {
        PayloadPick pick;
        if (!is_open()) return pick;
        if (!(mass_kg == mass_kg) || mass_kg > 3e38f || mass_kg < -3e38f) {
            pick.status = LoadStatus::not_finite;
            return pick;
        }
        if (mass_kg < payload_mass_kg(0)) {
            pick.status = LoadStatus::below_lightest;
            return pick;
        }
        for (std::size_t p = 0; p < payloads_; ++p) {
            const float m = payload_mass_kg(p);
            if (mass_kg == m) return {LoadStatus::ok, p, p};
            if (p + 1 < payloads_ && mass_kg < payload_mass_kg(p + 1)) return {LoadStatus::ok, p, p + 1};
        }
        pick.status = LoadStatus::above_heaviest;
        return pick;
    }

    // The limit for a measured mass in one cell: between two payloads the lower
    // of their two limits (with the status of the one taken).
    MapLimit limit_for_mass(float mass_kg, std::size_t cell) const {
        return lowest_for_mass(mass_kg, cell, cell);
    }

    // The lowest limit for a measured mass over cells first..last (clamped to
    // the map): the limit ahead, with first the front axle's cell and last the
    // cell at the end of the look-ahead. O(last - first + 1).
    MapLimit lowest_for_mass(float mass_kg, std::size_t first_cell, std::size_t last_cell) const {
        MapLimit out;
        const PayloadPick pick = pick_payloads(mass_kg);
        out.load = pick.status;
        if (pick.status != LoadStatus::ok) return out;
        if (last_cell >= cells_) last_cell = cells_ - 1;
        if (first_cell > last_cell) first_cell = last_cell;
        out.limit = limit(pick.lower, first_cell);
        out.cell = first_cell;
        for (std::size_t c = first_cell; c <= last_cell; ++c) {
            if (take_lower(out.limit, limit(pick.lower, c))) out.cell = c;
            if (take_lower(out.limit, limit(pick.upper, c))) out.cell = c;
        }
        return out;
    }

private:
    std::size_t header_bytes() const { return kMapFixedHeaderBytes + kMapPayloadBytes * payloads_; }
    float payload_field(std::size_t p, std::size_t offset) const {
        if (!is_open() || p >= payloads_) return 0.0f;
        return map_detail::float_of(
            map_detail::u32_at(bytes_ + kMapFixedHeaderBytes + kMapPayloadBytes * p + offset));
    }
    static bool take_lower(CellLimit& a, CellLimit b) {
        if (!(b.limit_dkmh < a.limit_dkmh)) return false;
        a = b;
        return true;
    }

    const std::uint8_t* bytes_ = nullptr;
    ComfortMetric metric_ = ComfortMetric::rcl;
    float threshold_ = 0.0f;
    std::size_t payloads_ = 0;
    std::size_t cells_ = 0;
    std::uint32_t cell_mm_ = 0;
    double per_cell_m_ = 0.0;  // 1 / the cell's length, 1/m
    double begin_m_ = 0.0;
    double length_m_ = 0.0;
};

}  // namespace halftruck
