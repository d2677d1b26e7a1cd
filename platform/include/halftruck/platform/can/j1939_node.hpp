// The comfort monitor's J1939 node: what it reads from the bus becomes the
// monitor's inputs, what the monitor decides goes back out as its own message
// (j1939_messages.hpp, docs/can.md). ControllerLoop drives it once a tick,
// through the platform's frame seam (receive_frame, send_frame), so the ECU's
// firmware and the host's replay of a recorded CAN log share it.
//
// Each tick: up to kMaxFramesPerTick frames are taken from the platform (the
// rest wait for the next tick: bounded work), CCVS1 and VW are decoded and kept
// with the time they came; other traffic is ignored. Then the inputs:
//   speed: valid when the last CCVS1's SPN 84 is a value and it came within
//     timeout_periods x speed_period_us (300 ms); else not valid, and why: the
//     sender's error indicator (or a value J1939 reserves, or a short frame),
//     the timeout, or (neither) not available. speed_frame counts CCVS1 frames.
//   load: the sprung mass, the sum of the last weight of every axle location
//     seen less the unsprung masses; valid when every location's last weight is
//     a value and came within timeout_periods x load_period_us (3 s: VW is
//     sent on request in J1939-71; a weighing system sends it at its own rate).
// A message never seen counts from the node's first tick.
// And the monitor's message every monitor_period_us (100 ms), the first on the
// first tick. State: a few dozen bytes (kMaxAxleLocations locations).
#pragma once

#include <cstdint>

#include "halftruck/model/vehicle_params.hpp"
#include "halftruck/monitor/monitor_signals.hpp"
#include "halftruck/platform/can/can_frame.hpp"
#include "halftruck/platform/can/j1939_messages.hpp"
#include "halftruck/platform/controller_platform.hpp"

namespace halftruck::j1939 {

struct NodeConfig {
    std::uint8_t source_address = 0x90;  // the monitor's own (a self-configurable address)
    // The speed and the load from the bus; false: the node only sends (the
    // inputs come from elsewhere, as a replay of a drive file's rows).
    bool inputs_from_bus = true;
    std::uint8_t speed_source = kGlobalAddress;  // take CCVS1 only from this address; 0xFF: from any
    std::uint8_t load_source = kGlobalAddress;   // likewise VW
    std::uint32_t speed_period_us = 100000;      // CCVS1's broadcast rate
    std::uint32_t load_period_us = 1000000;      // VW's, as the truck's weighing system sends it
    std::uint32_t timeout_periods = 3;           // a message is late after this many of its periods
    std::uint32_t monitor_period_us = 100000;    // HTMON's
    // The unsprung masses (axles, wheels) in half kilograms, taken from the axle
    // loads' sum to give the sprung mass: the model's front and rear unsprung masses.
    std::uint32_t unsprung_half_kg = 2 * (600 + 900);
};

// The default configuration with the vehicle's unsprung masses (set-up only).
inline NodeConfig node_config_for(const VehicleParams& p) {
    NodeConfig c;
    const double half_kg = 2.0 * (p.front_unsprung_mass_kg + p.rear_unsprung_mass_kg) + 0.5;
    c.unsprung_half_kg = half_kg > 0.0 && half_kg < 4e9 ? static_cast<std::uint32_t>(half_kg) : 0u;
    return c;
}

inline constexpr int kMaxFramesPerTick = 32;
inline constexpr int kMaxAxleLocations = 8;

class Node {
public:
    void reset(const NodeConfig& c) {
        cfg_ = c;
        started_ = false;
        speed_seen_ = false;
        speed_state_ = ValueState::not_available;
        speed_raw_ = 0;
        speed_frames_ = 0;
        axles_ = 0;
        load_bad_location_ = false;
        next_send_us_ = 0;
        counter_ = 0;
        sent_ = 0;
        send_failures_ = 0;
        ignored_locations_ = 0;
    }

    // Takes this tick's frames and sets the bus's fields of `in` (speed, load).
    void receive(ControllerPlatform& platform, std::uint64_t now_us, MonitorInputs& in) {
        if (!started_) {
            started_ = true;
            start_us_ = now_us;
            next_send_us_ = now_us;
        }
        if (!cfg_.inputs_from_bus) return;
        CanFrame f;
        for (int i = 0; i < kMaxFramesPerTick && platform.receive_frame(f); ++i) take(f, now_us);
        fill(now_us, in);
    }

    // Sends the monitor's message when its period has come.
    void transmit(ControllerPlatform& platform, const MonitorOutputs& out, std::uint64_t now_us) {
        if (now_us < next_send_us_) return;
        next_send_us_ += cfg_.monitor_period_us;
        if (next_send_us_ <= now_us) next_send_us_ = now_us + cfg_.monitor_period_us;  // after a gap
        const CanFrame f = encode_monitor(message_of(out, counter_), cfg_.source_address);
        counter_ = static_cast<std::uint8_t>((counter_ + 1) & 0xfu);
        if (platform.send_frame(f))
            ++sent_;
        else
            ++send_failures_;
    }

    // The frame's effect alone (receive() calls it); now_us the time it came.
    void take(const CanFrame& f, std::uint64_t now_us) {
        const Pgn p = pgn_of(f);
        if (!p.j1939) return;
        if (p.id.pgn == kPgnCcvs1 && accepts(cfg_.speed_source, p.id.source)) {
            const Raw16 v = ccvs1_wheel_speed(f);
            speed_state_ = v.state;
            speed_raw_ = v.raw;
            speed_at_us_ = now_us;
            speed_seen_ = true;
            ++speed_frames_;
        } else if (p.id.pgn == kPgnVw && accepts(cfg_.load_source, p.id.source)) {
            take_axle(vw_axle_weight(f), now_us);
        }
    }

    // The monitor's message for its outputs (the physical values made integers).
    static MonitorMessage message_of(const MonitorOutputs& out, std::uint8_t counter) {
        MonitorMessage m;
        m.warning = out.warning;
        m.reason = out.warning_reason;
        m.fault = out.fault;
        m.limit_state = out.limit_state;
        m.limit_raw = kLimitNotKnown;
        if (out.limit_known) {
            const double v = out.limit_ahead_kmh * kSpeedRawPerKmh;  // NaN: not known
            if (v >= 0xfaff)
                m.limit_raw = 0xfaff;
            else if (v >= 0.0)
                m.limit_raw = static_cast<std::uint16_t>(v);  // rounded down
            // cppcheck-suppress multiCondition ; not always true: NaN is neither
            else if (v < 0.0)
                m.limit_raw = 0;
        }
        m.first_fault = static_cast<std::uint8_t>(out.fault_reason);
        m.fault_bits = out.fault_bits & 0xffffffu;
        m.counter = counter;
        m.limit_below = out.limit_below;
        return m;
    }

    std::uint32_t speed_frames() const { return speed_frames_; }
    std::uint32_t sent() const { return sent_; }
    std::uint32_t send_failures() const { return send_failures_; }
    // VW frames for a location beyond the kMaxAxleLocations already seen.
    std::uint32_t ignored_locations() const { return ignored_locations_; }
    int axle_locations() const { return axles_; }

private:
    struct Axle {
        std::uint8_t location;
        ValueState state;
        std::uint16_t raw;
        std::uint64_t at_us;
    };

    static bool accepts(std::uint8_t wanted, std::uint8_t source) {
        return wanted == kGlobalAddress || wanted == source;
    }

    void take_axle(const AxleWeight& w, std::uint64_t now_us) {
        if (w.location.state != ValueState::valid) {
            // An axle load that says not where: the load cannot be summed.
            load_bad_location_ = true;
            load_bad_at_us_ = now_us;
            return;
        }
        int i = 0;
        while (i < axles_ && axle_[i].location != w.location.raw) ++i;
        if (i == axles_) {
            if (axles_ == kMaxAxleLocations) {
                ++ignored_locations_;
                return;
            }
            ++axles_;
        }
        axle_[i] = {w.location.raw, w.weight.state, w.weight.raw, now_us};
    }

    bool late(std::uint64_t at_us, std::uint32_t period_us, std::uint64_t now_us) const {
        return now_us - at_us > std::uint64_t{cfg_.timeout_periods} * period_us;
    }

    void fill(std::uint64_t now_us, MonitorInputs& in) const {
        // Speed.
        const bool speed_late = late(speed_seen_ ? speed_at_us_ : start_us_, cfg_.speed_period_us, now_us);
        in.speed_frame = speed_frames_;
        in.speed_valid = speed_seen_ && !speed_late && speed_state_ == ValueState::valid;
        in.speed_timeout = speed_late;
        in.speed_error = speed_seen_ && !speed_late && speed_state_ != ValueState::valid &&
                         speed_state_ != ValueState::not_available;
        in.speed_kmh =
            in.speed_valid ? static_cast<double>(speed_raw_) * (1.0 / kSpeedRawPerKmh) : 0.0;  // exact

        // Load: every location's last weight.
        bool any_late = axles_ == 0 && late(start_us_, cfg_.load_period_us, now_us);
        bool missing = axles_ == 0, error = false;
        std::uint32_t sum_half_kg = 0;
        for (int i = 0; i < axles_; ++i) {
            const Axle& a = axle_[i];
            if (late(a.at_us, cfg_.load_period_us, now_us)) {
                any_late = true;
            } else if (a.state == ValueState::not_available) {
                missing = true;
            } else if (a.state != ValueState::valid) {
                error = true;
            } else {
                sum_half_kg += a.raw;
            }
        }
        if (load_bad_location_ && !late(load_bad_at_us_, cfg_.load_period_us, now_us)) error = true;
        const bool sound = !any_late && !missing && !error;
        // Axles lighter than their own unsprung masses: a wrong reading.
        if (sound && sum_half_kg <= cfg_.unsprung_half_kg) error = true;
        in.load_timeout = any_late;
        in.load_error = !any_late && error;
        in.load_valid = !any_late && !missing && !error;
        in.sprung_mass_kg =
            in.load_valid ? static_cast<double>(sum_half_kg - cfg_.unsprung_half_kg) * (1.0 / kWeightRawPerKg)
                          : 0.0;
    }

    NodeConfig cfg_{};
    bool started_ = false;
    std::uint64_t start_us_ = 0;
    bool speed_seen_ = false;
    ValueState speed_state_ = ValueState::not_available;
    std::uint16_t speed_raw_ = 0;
    std::uint32_t speed_frames_ = 0;
    std::uint64_t speed_at_us_ = 0;
    Axle axle_[kMaxAxleLocations] = {};
    int axles_ = 0;
    bool load_bad_location_ = false;
    std::uint64_t load_bad_at_us_ = 0;
    std::uint64_t next_send_us_ = 0;
    std::uint8_t counter_ = 0;
    std::uint32_t sent_ = 0, send_failures_ = 0, ignored_locations_ = 0;
};

}  // namespace halftruck::j1939
