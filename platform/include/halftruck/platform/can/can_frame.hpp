// One classic CAN frame as the bus driver hands it over: the identifier (11 or
// 29 bits), its length and up to 8 data bytes. Plain data: no heap, no
// virtual, the same on the host and the ECU.
#pragma once

#include <cstdint>

namespace halftruck {

struct CanFrame {
    std::uint32_t id = 0;   // 29 bits when extended, else 11
    bool extended = false;  // J1939 uses extended (29-bit) identifiers only
    std::uint8_t dlc = 0;   // data bytes, 0 to 8
    std::uint8_t data[8] = {};
};

inline constexpr std::uint32_t kCanStandardIdMask = 0x7ffu;
inline constexpr std::uint32_t kCanExtendedIdMask = 0x1fffffffu;

}  // namespace halftruck
