// The J1939 messages the comfort monitor reads and the one it sends, between a
// CanFrame and integers (docs/can.md; the DBC is can/halftruck.dbc). Every
// multi-byte value is little endian (J1939-71: least significant byte first).
// Integers only (no float, no double): the scaling to km/h and kg is the
// caller's (j1939_node.hpp). Freestanding, no heap, errors as values.
//
// Read:
//   CCVS1, Cruise Control/Vehicle Speed 1, PGN 65265 (0xFEF1), every 100 ms:
//     bytes 2-3: SPN 84, wheel-based vehicle speed, 1/256 km/h a bit, offset 0,
//     0 to 250.996 km/h.
//   VW, Vehicle Weight, PGN 65258 (0xFEEA): byte 1: SPN 928, axle location (high
//     nibble: the axle, counted front to back; low nibble: the tire, left to
//     right); bytes 2-3: SPN 582, axle weight, 0.5 kg a bit, offset 0, 0 to 32 127.5 kg.
// Sent:
//   HTMON, the monitor's own, proprietary B PGN 65352 (0xFF48, PDU2, to all), every
//   100 ms: the warning, the comfort limit ahead and the fault state.
#pragma once

#include <cstdint>

#include "halftruck/monitor/monitor_signals.hpp"
#include "halftruck/platform/can/can_frame.hpp"
#include "halftruck/platform/can/j1939_id.hpp"

namespace halftruck::j1939 {

inline constexpr std::uint32_t kPgnCcvs1 = 0xfef1;    // 65265
inline constexpr std::uint32_t kPgnVw = 0xfeea;       // 65258
inline constexpr std::uint32_t kPgnMonitor = 0xff48;  // 65352, proprietary B

// A parameter's raw value as J1939-71 ranges it (for 1 and 2 bytes): valid up to
// 0xFA / 0xFAFF; 0xFB.. parameter-specific and 0xFC..-0xFD.. reserved (neither
// is a value here: out_of_range); 0xFE.. the sender's error indicator; 0xFF..
// not available. short_frame: the frame ends before the parameter.
enum class ValueState : std::uint8_t { valid, not_available, error, out_of_range, short_frame };

struct Raw16 {
    ValueState state = ValueState::short_frame;
    std::uint16_t raw = 0;
};
struct Raw8 {
    ValueState state = ValueState::short_frame;
    std::uint8_t raw = 0;
};

constexpr ValueState state_of_16(std::uint16_t raw) {
    if (raw <= 0xfaffu) return ValueState::valid;
    if (raw >= 0xff00u) return ValueState::not_available;
    if (raw >= 0xfe00u) return ValueState::error;
    return ValueState::out_of_range;
}
constexpr ValueState state_of_8(std::uint8_t raw) {
    if (raw <= 0xfau) return ValueState::valid;
    if (raw == 0xffu) return ValueState::not_available;
    if (raw == 0xfeu) return ValueState::error;
    return ValueState::out_of_range;
}

// The two bytes at index `at` (0-based), little endian.
constexpr Raw16 read_16(const CanFrame& f, int at) {
    if (f.dlc < at + 2 || at < 0 || at + 2 > 8) return {};
    const auto raw = static_cast<std::uint16_t>(f.data[at] | static_cast<std::uint16_t>(f.data[at + 1] << 8));
    return {state_of_16(raw), raw};
}
constexpr Raw8 read_8(const CanFrame& f, int at) {
    if (f.dlc < at + 1 || at < 0 || at + 1 > 8) return {};
    return {state_of_8(f.data[at]), f.data[at]};
}

// The frame's PGN when it is a J1939 frame (extended), else none.
struct Pgn {
    bool j1939 = false;
    Id id{};
};
constexpr Pgn pgn_of(const CanFrame& f) {
    if (!f.extended) return {};
    return {true, decode_id(f.id & kCanExtendedIdMask)};
}

// SPN 84: bytes 2-3 of CCVS1; raw / 256 km/h.
constexpr Raw16 ccvs1_wheel_speed(const CanFrame& f) {
    return read_16(f, 1);
}
inline constexpr std::uint32_t kSpeedRawPerKmh = 256;

// SPN 928 and 582: bytes 1 and 2-3 of VW; raw / 2 kg.
struct AxleWeight {
    Raw8 location{};
    Raw16 weight{};
};
constexpr AxleWeight vw_axle_weight(const CanFrame& f) {
    return {read_8(f, 0), read_16(f, 1)};
}
inline constexpr std::uint32_t kWeightRawPerKg = 2;

// The monitor's message, HTMON (can/halftruck.dbc), as integers:
//   bits 0-1   warning: 0 off, 1 on
//   bits 2-3   warning reason: 0 none, 1 limit_ahead, 2 measured_rcl
//   bits 4-5   fault: 0 none, 1 at least one input fault active
//   bits 6-7   limit state: 0 not_ready, 1 ready, 2 none_ahead
//   bits 8-23  comfort limit ahead: 1/256 km/h a bit, offset 0, 0 to 250.996
//              km/h, rounded down (never above the limit); 0xFFFF: none known
//   bits 24-31 first fault by priority: FaultReason's number (0 none)
//   bits 32-55 every active fault: bit n for FaultReason n
//   bits 56-59 message counter, 0 to 15, one up a message
//   bits 60-61 limit below: 1 when the limit lies below the value sent (the band
//              search asked only down to it)
//   bits 62-63 reserved: 1s, as J1939 sends what it does not define
struct MonitorMessage {
    bool warning = false;
    WarningReason reason = WarningReason::none;
    bool fault = false;
    LimitState limit_state = LimitState::not_ready;
    std::uint16_t limit_raw = 0xffff;
    std::uint8_t first_fault = 0;
    std::uint32_t fault_bits = 0;  // 24 bits
    std::uint8_t counter = 0;      // 4 bits
    bool limit_below = false;
};
inline constexpr std::uint16_t kLimitNotKnown = 0xffff;
inline constexpr std::uint8_t kMonitorPriority = 6;
static_assert(kFaultReasonCount <= 24, "HTMON carries the fault bits in 24 bits");

// The frame from source address `source`.
constexpr CanFrame encode_monitor(const MonitorMessage& m, std::uint8_t source) {
    CanFrame f;
    f.extended = true;
    f.id = encode_id({kMonitorPriority, kPgnMonitor, source, kGlobalAddress}).id29;
    f.dlc = 8;
    f.data[0] = static_cast<std::uint8_t>(
        (m.warning ? 1u : 0u) | (static_cast<unsigned>(m.reason) & 3u) << 2 | (m.fault ? 1u : 0u) << 4 |
        (static_cast<unsigned>(m.limit_state) & 3u) << 6);
    f.data[1] = static_cast<std::uint8_t>(m.limit_raw & 0xffu);
    f.data[2] = static_cast<std::uint8_t>(m.limit_raw >> 8);
    f.data[3] = m.first_fault;
    f.data[4] = static_cast<std::uint8_t>(m.fault_bits & 0xffu);
    f.data[5] = static_cast<std::uint8_t>((m.fault_bits >> 8) & 0xffu);
    f.data[6] = static_cast<std::uint8_t>((m.fault_bits >> 16) & 0xffu);
    f.data[7] = static_cast<std::uint8_t>((m.counter & 0xfu) | (m.limit_below ? 1u : 0u) << 4 | 0xc0u);
    return f;
}

// Back from a frame (a receiver's view; the tests'); false unless it is HTMON, 8 bytes.
constexpr bool decode_monitor(const CanFrame& f, MonitorMessage& m) {
    const Pgn p = pgn_of(f);
    if (!p.j1939 || p.id.pgn != kPgnMonitor || f.dlc != 8) return false;
    m.warning = (f.data[0] & 3u) == 1u;
    m.reason = static_cast<WarningReason>((f.data[0] >> 2) & 3u);
    m.fault = ((f.data[0] >> 4) & 3u) == 1u;
    m.limit_state = static_cast<LimitState>((f.data[0] >> 6) & 3u);
    m.limit_raw = static_cast<std::uint16_t>(f.data[1] | f.data[2] << 8);
    m.first_fault = f.data[3];
    m.fault_bits = std::uint32_t{f.data[4]} | std::uint32_t{f.data[5]} << 8 | std::uint32_t{f.data[6]} << 16;
    m.counter = static_cast<std::uint8_t>(f.data[7] & 0xfu);
    m.limit_below = ((f.data[7] >> 4) & 3u) == 1u;
    return true;
}

}  // namespace halftruck::j1939
