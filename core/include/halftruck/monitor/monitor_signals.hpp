// What the comfort monitor reads and writes each tick, and the names of its
// warning and fault reasons (stable strings: they go into logs and JSON).
// Signals are double: they are the monitor's decisions, not model arithmetic.
#pragma once

#include <cstdint>

#include "halftruck/comfort/comfort_metric.hpp"

namespace halftruck {

struct MonitorInputs {
    std::uint64_t time_us = 0;  // the platform's clock at the tick, microseconds
    // Vehicle speed from the bus: its value, the frame's validity bit, and the
    // frame counter (a value whose counter has not moved for the stale timeout is stale).
    double speed_kmh = 0.0;
    bool speed_valid = false;
    std::uint32_t speed_frame = 0;
    // Why a speed is not valid, where the bus says (J1939: platform/.../j1939_node.hpp):
    // the sender's error indicator, or its message stopped coming (timeout).
    // Neither: not available (speed_invalid).
    bool speed_error = false;
    bool speed_timeout = false;
    // Measured body vertical acceleration, where the truck has a sensor.
    double acc_mps2 = 0.0;
    bool acc_valid = false;
    // Distance along the route, where an odometer gives it; replaces integrating the speed.
    double odometer_m = 0.0;
    bool odometer_valid = false;
    // The sprung mass from the axle loads, where the truck measures it: picks the
    // comfort-limit map's payload (without a load sensor, the calibrated mass).
    double sprung_mass_kg = 0.0;
    bool load_valid = false;
    // Why the load is not valid, as for the speed (faults only with a load sensor).
    bool load_error = false;
    bool load_timeout = false;
};

// measured_iso2631: the accelerometer's Wk-weighted 1 s running RMS (the calibration's metric iso2631).
enum class WarningReason : std::uint8_t { none, limit_ahead, measured_rcl, measured_iso2631 };

constexpr const char* warning_reason_name(WarningReason r) {
    switch (r) {
        case WarningReason::none:
            return "none";
        case WarningReason::limit_ahead:
            return "limit_ahead";
        case WarningReason::measured_rcl:
            return "measured_rcl";
        case WarningReason::measured_iso2631:
            return "measured_iso2631";
    }
    return "unknown";
}

// In priority order: the output names the first active one.
enum class FaultReason : std::uint8_t {
    none,
    speed_invalid,      // the frame's validity bit is off
    speed_not_finite,   // NaN or infinite
    speed_negative,     // below zero
    speed_implausible,  // above the calibration's maximum
    speed_stale,        // the frame counter has not advanced within the timeout
    speed_jump,         // changed faster than a truck can accelerate or brake
    tick_late,          // the tick came later than its due time plus the tolerance
    acc_missing,        // no valid acceleration, on a truck that has the sensor
    acc_not_finite,
    acc_implausible,   // beyond the calibration's maximum magnitude
    map_refused,       // the comfort-limit map did not open (CRC, route checksum, metric, ...): own search
    load_outside_map,  // the load input is missing or outside the map's payloads: own search
    // The clock went backwards (its source reset) or forward by more than the
    // speed's stale timeout: the tick counted as one period, not the clock's step.
    clock_jump,
    // From the vehicle bus (docs/can.md); appended, so that the bits above keep their values.
    speed_error,    // the sender flags the speed as in error (J1939 0xFExx)
    speed_timeout,  // the speed's message stopped coming (3 of its periods)
    load_missing,   // the axle loads are not available (J1939 0xFFxx), on a truck with a load sensor
    load_error,     // an axle load flagged in error, out of range, or less than the unsprung masses
    load_timeout,   // the axle loads' message stopped coming
    count_,
};

inline constexpr int kFaultReasonCount = static_cast<int>(FaultReason::count_);

constexpr const char* fault_reason_name(FaultReason r) {
    switch (r) {
        case FaultReason::none:
            return "none";
        case FaultReason::speed_invalid:
            return "speed_invalid";
        case FaultReason::speed_not_finite:
            return "speed_not_finite";
        case FaultReason::speed_negative:
            return "speed_negative";
        case FaultReason::speed_implausible:
            return "speed_implausible";
        case FaultReason::speed_stale:
            return "speed_stale";
        case FaultReason::speed_jump:
            return "speed_jump";
        case FaultReason::tick_late:
            return "tick_late";
        case FaultReason::acc_missing:
            return "acc_missing";
        case FaultReason::acc_not_finite:
            return "acc_not_finite";
        case FaultReason::acc_implausible:
            return "acc_implausible";
        case FaultReason::map_refused:
            return "map_refused";
        case FaultReason::load_outside_map:
            return "load_outside_map";
        case FaultReason::clock_jump:
            return "clock_jump";
        case FaultReason::speed_error:
            return "speed_error";
        case FaultReason::speed_timeout:
            return "speed_timeout";
        case FaultReason::load_missing:
            return "load_missing";
        case FaultReason::load_error:
            return "load_error";
        case FaultReason::load_timeout:
            return "load_timeout";
        case FaultReason::count_:
            break;
    }
    return "unknown";
}

constexpr std::uint32_t fault_bit(FaultReason r) {
    return std::uint32_t{1} << static_cast<int>(r);
}

// The first reason, by priority, among fault bits.
constexpr FaultReason first_fault(std::uint32_t bits) {
    for (int i = 1; i < kFaultReasonCount; ++i)
        if (bits & fault_bit(static_cast<FaultReason>(i))) return static_cast<FaultReason>(i);
    return FaultReason::none;
}

// Whether the comfort limit ahead is known over the whole look-ahead.
enum class LimitState : std::uint8_t {
    not_ready,  // a window in the look-ahead has not been searched yet: never "comfortable"
    ready,
    none_ahead,  // past the route's end
};

constexpr const char* limit_state_name(LimitState s) {
    switch (s) {
        case LimitState::not_ready:
            return "not_ready";
        case LimitState::ready:
            return "ready";
        case LimitState::none_ahead:
            return "none_ahead";
    }
    return "unknown";
}

struct MonitorOutputs {
    std::uint64_t time_us = 0;
    bool warning = false;
    WarningReason warning_reason = WarningReason::none;
    // The speed the monitor decided on (the measured one once plausible), km/h.
    double speed_kmh = 0.0;
    double front_x_m = 0.0;  // front axle along the route
    // Digital twin at the measured speed over the route under the truck.
    double predicted_acc_mps2 = 0.0;
    double predicted_rcl_db = 0.0;  // running RMS; -inf before any motion
    // Comfort limit ahead: the lowest of the searched windows in the look-ahead,
    // and where (front-axle position) it starts to apply.
    LimitState limit_state = LimitState::not_ready;
    double limit_ahead_kmh = 0.0;  // meaningful unless nothing at all is ready
    bool limit_known = false;      // at least one window in the look-ahead is ready
    // The limit lies below limit_ahead_kmh: the search asked only about the
    // speeds around the truck's, and the lowest of them was already over
    // (searched further as the truck slows down).
    bool limit_below = false;
    double limit_from_m = 0.0;
    double lookahead_m = 0.0;
    // Measured RCL from the accelerometer (valid only with a sound sensor).
    double measured_rcl_db = 0.0;
    bool measured_rcl_valid = false;  // the measured window is full (either metric)
    // The calibration's metric. With iso2631 the twin's and the accelerometer's
    // rings hold the Wk-weighted acceleration: these are their 1 s running RMS
    // (the largest over a drive is its MTVV), m/s^2, and predicted_rcl_db and
    // measured_rcl_db stay 0; with rcl these stay 0.
    ComfortMetric metric = ComfortMetric::rcl;
    double predicted_wk_rms_mps2 = 0.0;
    double measured_wk_rms_mps2 = 0.0;
    // Faults: any active, the first by priority, all as bits of fault_bit().
    bool fault = false;
    FaultReason fault_reason = FaultReason::none;
    std::uint32_t fault_bits = 0;
    // Work: model steps this tick (twin + search), and totals.
    std::uint32_t steps_this_tick = 0;
    std::uint32_t twin_steps_this_tick = 0;
    std::uint64_t total_steps = 0;
    std::uint64_t windows_searched = 0;
    std::uint64_t ticks = 0;
    // Where this tick's limit ahead came from: the comfort-limit map (and its
    // payloads around the load), or the monitor's own search.
    bool limit_from_map = false;
};

}  // namespace halftruck
