// The J1939 29-bit identifier (SAE J1939-21): priority (3 bits), the parameter
// group number (extended data page, data page, PDU format PF, PDU specific PS)
// and the sender's source address:
//
//   bits 28..26 priority | 25 EDP | 24 DP | 23..16 PF | 15..8 PS | 7..0 SA
//
// PF < 240 is PDU1: PS is the destination address and not part of the PGN (its
// low byte is 0). PF >= 240 is PDU2: PS is the group extension, part of the PGN,
// and the message goes to every node (destination 0xFF, global).
// Freestanding, integers only, errors as values.
#pragma once

#include <cstdint>

namespace halftruck::j1939 {

inline constexpr std::uint8_t kGlobalAddress = 0xff;
inline constexpr std::uint32_t kMaxPgn = 0x3ffff;  // 18 bits: EDP, DP, PF, PS

struct Id {
    std::uint8_t priority = 6;  // 0 (highest) to 7
    std::uint32_t pgn = 0;
    std::uint8_t source = 0;
    std::uint8_t destination = kGlobalAddress;  // PDU1's PS; global for PDU2
};

constexpr bool is_pdu2(std::uint32_t pgn) {
    return ((pgn >> 8) & 0xffu) >= 240u;
}

// Any 29-bit value is a J1939 identifier (bits above 28 are ignored).
constexpr Id decode_id(std::uint32_t id29) {
    Id id;
    id.priority = static_cast<std::uint8_t>((id29 >> 26) & 0x7u);
    id.source = static_cast<std::uint8_t>(id29 & 0xffu);
    const std::uint32_t pf = (id29 >> 16) & 0xffu;
    const std::uint32_t ps = (id29 >> 8) & 0xffu;
    const std::uint32_t page = (id29 >> 24) & 0x3u;  // EDP, DP
    if (pf < 240u) {
        id.pgn = (page << 16) | (pf << 8);
        id.destination = static_cast<std::uint8_t>(ps);
    } else {
        id.pgn = (page << 16) | (pf << 8) | ps;
        id.destination = kGlobalAddress;
    }
    return id;
}

enum class IdStatus : std::uint8_t { ok, priority_out_of_range, pgn_out_of_range, pdu1_pgn_has_low_byte };

struct IdResult {
    IdStatus status = IdStatus::ok;
    std::uint32_t id29 = 0;
    constexpr bool ok() const { return status == IdStatus::ok; }
};

// The identifier of a message; a PDU1 PGN carries the destination in PS (and
// must have a low byte of 0), a PDU2 one ignores the destination.
constexpr IdResult encode_id(const Id& id) {
    if (id.priority > 7) return {IdStatus::priority_out_of_range, 0};
    if (id.pgn > kMaxPgn) return {IdStatus::pgn_out_of_range, 0};
    std::uint32_t v = (std::uint32_t{id.priority} << 26) | (id.pgn << 8) | id.source;
    if (!is_pdu2(id.pgn)) {
        if ((id.pgn & 0xffu) != 0) return {IdStatus::pdu1_pgn_has_low_byte, 0};
        v |= std::uint32_t{id.destination} << 8;
    }
    return {IdStatus::ok, v};
}

}  // namespace halftruck::j1939
