// The firmware's run over the vehicle bus (J1939), shared by the emulated ECU
// and a host test of the same code: the firmware's drive as the bus carries it
// (CCVS1 every 100 ms from the engine, VW for the two axles every second from
// the brakes), with the bus's faults injected after the hump, and the checks on
// every frame the monitor's J1939 node sends. Integers only on the bus side.
//
// Drive time from the first tick:
//   0 - 20 s   the firmware's drive (drive_speed_kmh) at 1/256 km/h; axle loads
//              3120 kg front, 5380 kg rear (7000 kg sprung: the map's payload)
//   14.0 s     one CCVS1 'not available' (0xFFFF): speed_invalid
//   15.0 s     one CCVS1 with the error indicator (0xFE00): speed_error
//   16.0-16.6 s no CCVS1 (the last at 15.9 s): speed_timeout from 16.201 s
//   17.0 s     the rear axle's weight 'not available': load_missing, and the
//              map not read for a load it does not know (load_outside_map)
#pragma once

#include <cstdint>

#include "halftruck/monitor/monitor_calibration.hpp"
#include "halftruck/monitor/monitor_signals.hpp"
#include "halftruck/platform/can/can_frame.hpp"
#include "halftruck/platform/can/j1939_messages.hpp"
#include "monitor_app.hpp"

namespace halftruck::selftest {

// The firmware's calibration with the truck's load sensor (the axle loads).
inline constexpr MonitorCalibration bus_calibration() {
    MonitorCalibration c = kFirmwareCalibration;
    c.has_load_sensor = true;
    return c;
}
inline constexpr MonitorCalibration kBusCalibration = bus_calibration();

inline constexpr std::uint64_t kSpeedPeriodUs = 100000, kLoadPeriodUs = 1000000;

// drive_speed_kmh in SPN 84's 1/256 km/h, rounded down: 1.5 m/s^2 is 1.3824 a ms.
inline std::uint16_t drive_speed_raw(std::uint64_t t_us) {
    const std::uint64_t ms = t_us / 1000;
    if (ms <= 4000) return 0;
    const std::uint64_t raw = (ms - 4000) * 13824 / 10000;
    return static_cast<std::uint16_t>(raw < 36 * 256 ? raw : 36 * 256);
}

inline CanFrame j1939_frame(std::uint32_t id29, std::uint8_t b0, std::uint16_t raw) {
    CanFrame f;
    f.extended = true;
    f.id = id29;
    f.dlc = 8;
    for (auto& b : f.data) b = 0xff;
    f.data[0] = b0;
    f.data[1] = static_cast<std::uint8_t>(raw & 0xffu);
    f.data[2] = static_cast<std::uint8_t>(raw >> 8);
    return f;
}

class ScenarioBus {
public:
    // The next frame due by drive time t_us; false when none is.
    bool next(std::uint64_t t_us, CanFrame& f) {
        // The loads first at a time both are due (either order would do).
        if (next_load_us_ <= t_us) {
            const std::uint64_t at = next_load_us_;
            if (axle_ == 0) {
                f = j1939_frame(0x18feea0bu, 0x10, 6240);  // axle 1: 3120 kg
                axle_ = 1;
            } else {
                f = j1939_frame(0x18feea0bu, 0x20, at == 17000000 ? 0xffff : 10760);  // axle 2: 5380 kg
                axle_ = 0;
                next_load_us_ += kLoadPeriodUs;
            }
            return true;
        }
        while (next_speed_us_ <= t_us) {
            const std::uint64_t at = next_speed_us_;
            next_speed_us_ += kSpeedPeriodUs;
            if (at >= 16000000 && at < 16600000) continue;  // the engine's message stops
            std::uint16_t raw = drive_speed_raw(at);
            if (at == 14000000) raw = 0xffff;
            if (at == 15000000) raw = 0xfe00;
            f = j1939_frame(0x18fef100u, 0xff, raw);
            return true;
        }
        return false;
    }

private:
    std::uint64_t next_speed_us_ = 0, next_load_us_ = 0;
    int axle_ = 0;
};

// The checks on the frames sent, each against the outputs of the tick it went out on.
class SentFrameCheck {
public:
    enum Check {
        kEvery100ms,             // one frame every 100 ms from the first tick, the counter one up each
        kWhatTheMonitorDecided,  // warning, lamp, fault bits, first fault, limit state and limit (rounded
                                 // down)
        kWarnedBeforeTheHump,    // the first frame with the warning while the front axle is short of the hump
        kSpeedFromTheBus,        // at 10 s the monitor's speed is CCVS1's, the limit from the map, no fault
        kNotAvailable,           // 14.0 s: speed_invalid
        kErrorIndicator,         // 15.0 s: speed_error
        kTimeout,                // 16.2 s none, 16.3 s speed_timeout
        kLoadMissing,            // 17.0 s: load_missing and load_outside_map, the limit from the search
        kChecks
    };

    void record(const CanFrame& f, std::uint64_t t_us, const MonitorOutputs& out, bool lamp) {
        j1939::MonitorMessage m;
        const bool decoded = j1939::decode_monitor(f, m);
        fail_if(kEvery100ms,
                !decoded || t_us != sent_ * 100000 || m.counter != (sent_ & 0xfu) || f.id != 0x18ff4890u);
        bool limit_ok = m.limit_raw == j1939::kLimitNotKnown;
        if (out.limit_known) {
            // raw / 256 <= limit < (raw + 1) / 256, in integers of the limit's double.
            const double scaled = out.limit_ahead_kmh * 256.0;
            limit_ok = m.limit_raw != j1939::kLimitNotKnown && static_cast<double>(m.limit_raw) <= scaled &&
                       scaled < static_cast<double>(m.limit_raw) + 1.0;
        }
        fail_if(kWhatTheMonitorDecided, !decoded || m.warning != out.warning || lamp != out.warning ||
                                            m.reason != out.warning_reason || m.fault != out.fault ||
                                            m.fault_bits != (out.fault_bits & 0xffffffu) ||
                                            m.first_fault != static_cast<std::uint8_t>(out.fault_reason) ||
                                            m.limit_state != out.limit_state || !limit_ok);
        if (m.warning && !warned_) {
            warned_ = true;
            warned_at_m_ = out.front_x_m;
        }
        const auto has = [&](FaultReason r) { return (m.fault_bits & fault_bit(r)) != 0; };
        if (t_us == 10000000) {
            seen(kSpeedFromTheBus);
            const double bus_kmh = static_cast<double>(drive_speed_raw(t_us)) / 256.0;
            const double d = out.speed_kmh - bus_kmh;
            fail_if(kSpeedFromTheBus, !(d < 0.01 && d > -0.01) || m.fault || !out.limit_from_map);
        }
        if (t_us == 14000000) {
            seen(kNotAvailable);
            fail_if(kNotAvailable, !has(FaultReason::speed_invalid) || has(FaultReason::speed_error));
        }
        if (t_us == 15000000) {
            seen(kErrorIndicator);
            fail_if(kErrorIndicator, !has(FaultReason::speed_error));
        }
        if (t_us == 16200000) fail_if(kTimeout, has(FaultReason::speed_timeout));
        if (t_us == 16300000) {
            seen(kTimeout);
            fail_if(kTimeout, !has(FaultReason::speed_timeout));
        }
        if (t_us == 17000000) {
            seen(kLoadMissing);
            fail_if(kLoadMissing, !has(FaultReason::load_missing) || !has(FaultReason::load_outside_map) ||
                                      out.limit_from_map);
        }
        ++sent_;
    }

    // All checks held, over a run of `ticks` (a frame every 100 of them).
    bool passed(Check c, std::uint64_t ticks) const {
        if (c == kEvery100ms) return !failed_[c] && sent_ == (ticks + 99) / 100;
        if (c == kWarnedBeforeTheHump) return warned_ && warned_at_m_ < kHumpStartM;
        if (c == kWhatTheMonitorDecided) return !failed_[c] && sent_ > 0;
        return !failed_[c] && seen_[c];
    }
    static const char* name(Check c) {
        switch (c) {
            case kEvery100ms:
                return "one HTMON frame every 100 ms, its counter one up each";
            case kWhatTheMonitorDecided:
                return "every frame: the monitor's warning (and lamp), faults, limit state, limit rounded "
                       "down";
            case kWarnedBeforeTheHump:
                return "the warning in a frame before the front axle reached the hump";
            case kSpeedFromTheBus:
                return "10 s: the monitor's speed is CCVS1's, the limit from the map, no fault";
            case kNotAvailable:
                return "14.0 s: CCVS1 'not available' is speed_invalid";
            case kErrorIndicator:
                return "15.0 s: CCVS1's error indicator is speed_error";
            case kTimeout:
                return "16.3 s: CCVS1 stopped at 15.9 s is speed_timeout (not yet at 16.2 s)";
            case kLoadMissing:
                return "17.0 s: an axle load 'not available' is load_missing, the map set aside";
            case kChecks:
                break;
        }
        return "";
    }
    std::uint64_t sent() const { return sent_; }
    double warned_at_m() const { return warned_at_m_; }

private:
    void fail_if(Check c, bool bad) {
        if (bad) failed_[c] = true;
    }
    void seen(Check c) { seen_[c] = true; }

    bool failed_[kChecks] = {};
    bool seen_[kChecks] = {};
    std::uint64_t sent_ = 0;
    bool warned_ = false;
    double warned_at_m_ = 0.0;
};

}  // namespace halftruck::selftest
