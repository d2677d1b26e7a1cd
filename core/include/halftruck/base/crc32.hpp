// CRC-32 as zlib, PNG and Ethernet compute it (IEEE 802.3: reflected polynomial
// 0xEDB88320, initial value and final xor 0xFFFFFFFF): the check an
// integrator's tools (`crc32` from libarchive-zip-perl, Python's zlib.crc32)
// reproduce, so an image in flash can be checked without our code.
// Table-driven a nibble at a time, the table built at compile time: 64 bytes
// of flash where a byte-wide table is 1 KiB (the M3's image is held to 64 KiB),
// for a check made once when a map is opened.
#pragma once

#include <cstddef>
#include <cstdint>

namespace halftruck {

namespace crc32_detail {

struct Table {
    std::uint32_t entry[16];
};

constexpr Table make_table() {
    Table t{};
    for (std::uint32_t i = 0; i < 16; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 4; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        t.entry[i] = c;
    }
    return t;
}

inline constexpr Table kTable = make_table();

}  // namespace crc32_detail

// Incremental: add() the bytes in pieces, value() at the end.
class Crc32 {
public:
    constexpr Crc32& add(const std::uint8_t* bytes, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            state_ = crc32_detail::kTable.entry[(state_ ^ bytes[i]) & 0xFu] ^ (state_ >> 4);
            state_ = crc32_detail::kTable.entry[(state_ ^ (bytes[i] >> 4)) & 0xFu] ^ (state_ >> 4);
        }
        return *this;
    }
    constexpr Crc32& add_byte(std::uint8_t b) { return add(&b, 1); }
    // Little endian, as the map image stores its fields.
    constexpr Crc32& add_u16(std::uint16_t v) {
        add_byte(static_cast<std::uint8_t>(v));
        return add_byte(static_cast<std::uint8_t>(v >> 8));
    }
    constexpr Crc32& add_u32(std::uint32_t v) {
        add_u16(static_cast<std::uint16_t>(v));
        return add_u16(static_cast<std::uint16_t>(v >> 16));
    }
    constexpr Crc32& add_u64(std::uint64_t v) {
        add_u32(static_cast<std::uint32_t>(v));
        return add_u32(static_cast<std::uint32_t>(v >> 32));
    }
    constexpr std::uint32_t value() const { return state_ ^ 0xFFFFFFFFu; }

private:
    std::uint32_t state_ = 0xFFFFFFFFu;
};

constexpr std::uint32_t crc32(const std::uint8_t* bytes, std::size_t n) {
    return Crc32{}.add(bytes, n).value();
}

}  // namespace halftruck
