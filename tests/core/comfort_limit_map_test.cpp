// The comfort-limit map's reader: an image written here by hand from the
// documented layout (so the test checks the format, not the host's writer),
// refused with the status that names what is wrong, and its lookups.
#include "halftruck/limit/comfort_limit_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "halftruck/base/crc32.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::TestRoute;

void put(std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t v, int bytes) {
    const std::size_t n = static_cast<std::size_t>(bytes);
    if (at > b.size() || n > b.size() - at) throw std::out_of_range("put beyond the image");
    std::uint8_t* p = b.data() + at;
    for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void put_f64(std::vector<std::uint8_t>& b, std::size_t at, double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    put(b, at, u, 8);
}
void put_f32(std::vector<std::uint8_t>& b, std::size_t at, float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    put(b, at, u, 4);
}
void seal(std::vector<std::uint8_t>& b) {
    put(b, b.size() - 4, crc32(b.data(), b.size() - 4), 4);
}

struct Payload {
    float mass_kg, inertia_kgm2;
    std::vector<std::uint16_t> cells;
};

// An image by the layout in comfort_limit_map.hpp.
std::vector<std::uint8_t> image_of(const CompactRoute& r, std::uint32_t cell_mm,
                                   const std::vector<Payload>& p) {
    const std::size_t cells = p.front().cells.size(), header = 64 + 8 * p.size();
    std::vector<std::uint8_t> b(header + 2 * p.size() * cells + 4, 0);
    std::memcpy(b.data(), "HTLM", 4);
    put(b, 4, 1, 2);
    put(b, 6, header, 2);
    put(b, 8, p.size(), 2);
    put(b, 12, route_checksum(r), 4);
    put(b, 16, r.count, 4);
    put(b, 20, cell_mm, 4);
    put(b, 24, cells, 4);
    put(b, 28, 60000, 4);
    put_f64(b, 32, r.begin_m);
    put_f64(b, 40, r.end_m() - r.begin_m);
    put_f64(b, 48, r.spacing_m);
    put(b, 56, 30000, 4);
    for (std::size_t i = 0; i < p.size(); ++i) {
        put_f32(b, 64 + 8 * i, p[i].mass_kg);
        put_f32(b, 68 + 8 * i, p[i].inertia_kgm2);
        for (std::size_t c = 0; c < cells; ++c) put(b, header + 2 * (i * cells + c), p[i].cells[c], 2);
    }
    seal(b);
    return b;
}

constexpr std::uint16_t found(double kmh) {
    return encode_cell(CellStatus::found, static_cast<std::uint16_t>(kmh * 10.0 + 0.5));
}
constexpr std::uint16_t kTop = encode_cell(CellStatus::above_range, 1500);
constexpr std::uint16_t kBelow = encode_cell(CellStatus::below_range, 50);

// A 100 m route (21 cells of 5 m) and two payloads: the light one limited to
// 30 km/h in cells 10-11, the heavy one to 25 km/h in cells 11-12.
struct Fixture {
    TestRoute route{100.0, test_support::hump(0.06, 10.0, 50.0)};
    std::vector<Payload> payloads;
    std::vector<std::uint8_t> bytes;
    Fixture() {
        Payload light{7000.0f, 30000.0f, std::vector<std::uint16_t>(21, kTop)};
        Payload heavy{12000.0f, 51428.6f, std::vector<std::uint16_t>(21, kTop)};
        light.cells[10] = light.cells[11] = found(30.0);
        heavy.cells[11] = heavy.cells[12] = found(25.0);
        heavy.cells[20] = kBelow;
        payloads = {light, heavy};
        bytes = image_of(route.route, 5000, payloads);
    }
    MapStatus open(ComfortLimitMap& m) const { return m.open(bytes.data(), bytes.size(), route.route); }
};

TEST(Crc32, IsZlibs) {
    const char* text = "123456789";  // the check value of CRC-32/ISO-HDLC
    EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(text), 9), 0xCBF43926u);
    EXPECT_EQ(crc32(nullptr, 0), 0u);
}

TEST(ComfortLimitMap, OpensAndReadsTheHeader) {
    const Fixture f;
    ComfortLimitMap m;
    ASSERT_EQ(f.open(m), MapStatus::ok);
    EXPECT_TRUE(m.is_open());
    EXPECT_EQ(m.payload_count(), 2u);
    EXPECT_EQ(m.cell_count(), 21u);
    EXPECT_EQ(m.cell_mm(), 5000u);
    EXPECT_EQ(m.route_length_m(), 100.0);
    EXPECT_EQ(m.payload_mass_kg(1), 12000.0f);
    EXPECT_EQ(m.payload_pitch_inertia_kgm2(0), 30000.0f);
    EXPECT_EQ(map_cell_count(100.0, 5000), 21u);  // 100 m falls in the 21st cell
}

TEST(ComfortLimitMap, LooksUpCellsAndPositions) {
    const Fixture f;
    ComfortLimitMap m;
    ASSERT_EQ(f.open(m), MapStatus::ok);
    EXPECT_EQ(m.limit(0, 10).status, CellStatus::found);
    EXPECT_EQ(m.limit(0, 10).limit_dkmh, 300);
    EXPECT_FLOAT_EQ(m.limit(1, 12).limit_kmh(), 25.0f);
    EXPECT_EQ(m.limit(0, 0).status, CellStatus::above_range);
    EXPECT_EQ(m.limit(1, 20).status, CellStatus::below_range);
    EXPECT_EQ(m.limit(2, 0).status, CellStatus::invalid);   // no such payload
    EXPECT_EQ(m.limit(0, 21).status, CellStatus::invalid);  // no such cell
    EXPECT_EQ(m.cell_of(54.99), 10u);
    EXPECT_EQ(m.cell_of(55.0), 11u);
    EXPECT_EQ(m.cell_of(-3.0), 0u);
    EXPECT_EQ(m.cell_of(1e9), 20u);
    EXPECT_EQ(m.cell_of_mm(54999), 10u);
    EXPECT_EQ(m.cell_of_mm(55000), 11u);
}

TEST(ComfortLimitMap, BetweenTwoPayloadsTakesTheLowerLimit) {
    const Fixture f;
    ComfortLimitMap m;
    ASSERT_EQ(f.open(m), MapStatus::ok);
    // At a payload's own mass: that payload alone.
    EXPECT_EQ(m.limit_for_mass(7000.0f, 12).limit.limit_dkmh, 1500);
    EXPECT_EQ(m.limit_for_mass(12000.0f, 10).limit.limit_dkmh, 1500);
    // Between: the lower of the two in each cell.
    const PayloadPick pick = m.pick_payloads(9000.0f);
    EXPECT_EQ(pick.status, LoadStatus::ok);
    EXPECT_EQ(pick.lower, 0u);
    EXPECT_EQ(pick.upper, 1u);
    EXPECT_EQ(m.limit_for_mass(9000.0f, 10).limit.limit_dkmh, 300);
    EXPECT_EQ(m.limit_for_mass(9000.0f, 11).limit.limit_dkmh, 250);
    EXPECT_EQ(m.limit_for_mass(9000.0f, 12).limit.limit_dkmh, 250);
    EXPECT_EQ(m.limit_for_mass(9000.0f, 12).limit.status, CellStatus::found);
    // The limit ahead: the lowest over a range of cells.
    EXPECT_EQ(m.lowest_for_mass(7000.0f, 0, 19).limit.limit_dkmh, 300);
    EXPECT_EQ(m.lowest_for_mass(7000.0f, 12, 19).limit.limit_dkmh, 1500);
    EXPECT_EQ(m.lowest_for_mass(12000.0f, 0, 100).limit.status, CellStatus::below_range);
    // Outside the payloads: a fault, no limit.
    EXPECT_EQ(m.limit_for_mass(6999.0f, 10).load, LoadStatus::below_lightest);
    EXPECT_EQ(m.limit_for_mass(12001.0f, 10).load, LoadStatus::above_heaviest);
    EXPECT_EQ(m.limit_for_mass(12001.0f, 10).limit.status, CellStatus::invalid);
    EXPECT_EQ(m.limit_for_mass(std::nanf(""), 10).load, LoadStatus::not_finite);
    EXPECT_EQ(m.limit_for_mass(INFINITY, 10).load, LoadStatus::not_finite);
}

TEST(ComfortLimitMap, RefusesACorruptByteAnywhere) {
    const Fixture f;
    for (std::size_t at = 0; at + 4 < f.bytes.size(); ++at) {
        std::vector<std::uint8_t> b = f.bytes;
        b[at] ^= 0x10;
        ComfortLimitMap m;
        const MapStatus s = m.open(b.data(), b.size(), f.route.route);
        EXPECT_NE(s, MapStatus::ok) << "byte " << at;
        EXPECT_FALSE(m.is_open());
        // But for the fields read before the CRC (magic, version, sizes, the
        // cell count, reserved), every change is the CRC's to find.
        const bool read_before_crc = at < 12 || (at >= 24 && at < 28) || (at >= 60 && at < 64);
        if (!read_before_crc) {
            EXPECT_EQ(s, MapStatus::crc_mismatch) << "byte " << at;
        }
    }
    std::vector<std::uint8_t> b = f.bytes;
    b.back() ^= 1;  // the CRC itself
    ComfortLimitMap m;
    EXPECT_EQ(m.open(b.data(), b.size(), f.route.route), MapStatus::crc_mismatch);
    EXPECT_EQ(m.limit(0, 0).status, CellStatus::invalid);
    EXPECT_EQ(m.limit_for_mass(7000.0f, 0).load, LoadStatus::not_open);
}

TEST(ComfortLimitMap, RefusesATruncatedOrPaddedImage) {
    const Fixture f;
    ComfortLimitMap m;
    for (std::size_t n : {std::size_t{0}, std::size_t{10}, std::size_t{67}, f.bytes.size() - 1})
        EXPECT_EQ(m.open(f.bytes.data(), n, f.route.route), MapStatus::truncated) << n;
    std::vector<std::uint8_t> longer = f.bytes;
    longer.push_back(0);
    EXPECT_EQ(m.open(longer.data(), longer.size(), f.route.route), MapStatus::size_mismatch);
    EXPECT_EQ(m.open(nullptr, 100, f.route.route), MapStatus::no_image);
}

TEST(ComfortLimitMap, RefusesAnotherRoute) {
    const Fixture f;
    ComfortLimitMap m;
    // The same grid, one count changed: the checksum says so.
    std::vector<std::int16_t> counts = f.route.counts;
    counts[1000] += 1;
    CompactRoute other = f.route.route;
    other.counts = counts.data();
    EXPECT_EQ(m.open(f.bytes.data(), f.bytes.size(), other), MapStatus::route_checksum_mismatch);
    // Another quantum over the same counts is another road.
    other = f.route.route;
    other.quantum_m = 2e-4;
    EXPECT_EQ(m.open(f.bytes.data(), f.bytes.size(), other), MapStatus::route_checksum_mismatch);
    // Another grid.
    other = f.route.route;
    other.count -= 20;
    EXPECT_EQ(m.open(f.bytes.data(), f.bytes.size(), other), MapStatus::route_mismatch);
    other = f.route.route;
    other.begin_m = 5.0;
    EXPECT_EQ(m.open(f.bytes.data(), f.bytes.size(), other), MapStatus::route_mismatch);
    other.counts = nullptr;
    EXPECT_EQ(m.open(f.bytes.data(), f.bytes.size(), other), MapStatus::bad_route);
}

TEST(ComfortLimitMap, RefusesPayloadsOutOfOrder) {
    Fixture f;
    std::swap(f.payloads[0], f.payloads[1]);
    std::vector<std::uint8_t> b = image_of(f.route.route, 5000, f.payloads);
    ComfortLimitMap m;
    EXPECT_EQ(m.open(b.data(), b.size(), f.route.route), MapStatus::payloads_out_of_order);
    f.payloads[0].mass_kg = f.payloads[1].mass_kg;  // equal masses are out of order too
    b = image_of(f.route.route, 5000, f.payloads);
    EXPECT_EQ(m.open(b.data(), b.size(), f.route.route), MapStatus::payloads_out_of_order);
    f.payloads[0].mass_kg = std::nanf("");
    b = image_of(f.route.route, 5000, f.payloads);
    EXPECT_EQ(m.open(b.data(), b.size(), f.route.route), MapStatus::bad_payload);
}

TEST(ComfortLimitMap, RefusesABadHeaderWithAValidCrc) {
    const Fixture f;
    ComfortLimitMap m;
    const auto with = [&](std::size_t at, std::uint64_t v, int bytes) {
        std::vector<std::uint8_t> b = f.bytes;
        put(b, at, v, bytes);
        seal(b);
        return m.open(b.data(), b.size(), f.route.route);
    };
    EXPECT_EQ(with(0, 'X', 1), MapStatus::bad_magic);
    // The fixture is a version 1 image (0 at the metric's and threshold's offsets).
    EXPECT_EQ(with(4, 3, 2), MapStatus::unsupported_version);
    EXPECT_EQ(with(4, 2, 2), MapStatus::bad_header);            // version 2 without a threshold
    EXPECT_EQ(with(6, 64, 2), MapStatus::bad_header);           // header size not 64 + 8 P
    EXPECT_EQ(with(10, 1, 2), MapStatus::bad_header);           // reserved in version 1
    EXPECT_EQ(with(20, 2500, 4), MapStatus::bad_cell_spacing);  // 21 cells are not 100 m at 2.5 m
    EXPECT_EQ(with(20, 1, 4), MapStatus::bad_cell_spacing);
    EXPECT_EQ(with(64 + 16, 0xFFFF, 2), MapStatus::bad_cell);  // status code 3
    // A cell count that does not match the bytes: truncated.
    EXPECT_EQ(with(24, 22, 4), MapStatus::truncated);
}

TEST(ComfortLimitMap, DescribesEveryStatus) {
    for (int s = 0; s <= static_cast<int>(MapStatus::metric_mismatch); ++s)
        EXPECT_STRNE(describe(static_cast<MapStatus>(s)), "unknown") << s;
}

}  // namespace
}  // namespace halftruck
