// Plausibility of the monitor's inputs, one latch per fault reason. A latch
// sets on the tick its condition holds and clears by itself once the condition
// has stayed away for the recovery time. Every comparison is written so that
// NaN and infinities take the fault branch: no input can reach undefined
// behaviour (nothing is converted to an integer, nothing indexes with it).
// Time in whole microseconds, speeds in R (monitor_numbers.hpp): the checks are
// made on the input's double, the speed kept and limited in R.
#pragma once

#include <cstdint>

#include "halftruck/monitor/monitor_calibration.hpp"
#include "halftruck/monitor/monitor_numbers.hpp"
#include "halftruck/monitor/monitor_signals.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

inline constexpr std::uint32_t kSpeedFaultBits =
    fault_bit(FaultReason::speed_invalid) | fault_bit(FaultReason::speed_not_finite) |
    fault_bit(FaultReason::speed_negative) | fault_bit(FaultReason::speed_implausible) |
    fault_bit(FaultReason::speed_stale) | fault_bit(FaultReason::speed_jump) |
    fault_bit(FaultReason::speed_error) | fault_bit(FaultReason::speed_timeout);
inline constexpr std::uint32_t kAccFaultBits = fault_bit(FaultReason::acc_missing) |
                                               fault_bit(FaultReason::acc_not_finite) |
                                               fault_bit(FaultReason::acc_implausible);

template <typename R>
class InputFaults {
public:
    // The calibration is caller-owned (in flash) and must outlive this object.
    void reset(const MonitorCalibration& c) {
        cal_ = &c;
        for (std::uint64_t& at_us : clear_at_us_) at_us = 0;
        have_frame_ = false;
        have_speed_ = false;
        speed_kmh_ = 0;
        acc_mps2_ = 0.0;
        acc_good_ = false;
        bits_ = 0;
        stale_us_ = us_of(c.stale_timeout_s);
        recovery_us_ = us_of(c.recovery_s);
        up_kmh_per_us_ = static_cast<R>(c.max_accel_mps2 * 3.6 * 1e-6);
        down_kmh_per_us_ = static_cast<R>(c.max_decel_mps2 * 3.6 * 1e-6);
        slack_kmh_ = static_cast<R>(c.speed_jump_slack_kmh);
    }

    // One tick at now_us (microseconds since the first tick); tick_late and
    // clock_jump as the caller's clock judged them.
    void update(const MonitorInputs& in, std::uint64_t now_us, bool tick_late, bool clock_jump) {
        now_us_ = now_us;
        // Stale: the frame counter has not moved for the timeout.
        const bool new_frame = !have_frame_ || in.speed_frame != last_frame_;
        if (new_frame) {
            last_frame_ = in.speed_frame;
            frame_at_us_ = now_us;
            have_frame_ = true;
        }
        const double v = in.speed_kmh;
        const bool finite = is_finite(v);
        const bool stale = now_us - frame_at_us_ > stale_us_;
        // Not valid: not available unless the bus said why (error, timeout).
        set(FaultReason::speed_invalid, !in.speed_valid && !in.speed_error && !in.speed_timeout);
        set(FaultReason::speed_not_finite, in.speed_valid && !finite);
        set(FaultReason::speed_negative, in.speed_valid && finite && v < 0.0);
        set(FaultReason::speed_implausible, in.speed_valid && finite && v > cal_->max_speed_kmh);
        set(FaultReason::speed_stale, stale);
        const bool value_ok = in.speed_valid && finite && v >= 0.0 && v <= cal_->max_speed_kmh && !stale;
        bool jump = false;
        if (value_ok && new_frame) {
            const R vr = static_cast<R>(v);
            if (!have_speed_) {
                speed_kmh_ = vr;
            } else {
                // What a truck can do since the last accepted value, plus the
                // signal's resolution; beyond it the used speed follows at that rate.
                const R since_us = static_cast<R>(now_us - accepted_at_us_);
                const R up = up_kmh_per_us_ * since_us, down = down_kmh_per_us_ * since_us;
                if (vr > speed_kmh_ + (up + slack_kmh_)) {
                    jump = true;
                    speed_kmh_ += up;  // the slack only for detection
                } else if (vr < speed_kmh_ - (down + slack_kmh_)) {
                    jump = true;
                    speed_kmh_ -= down;
                } else {
                    speed_kmh_ = vr;
                }
            }
            accepted_at_us_ = now_us;
            have_speed_ = true;
        }
        set(FaultReason::speed_jump, jump);
        set(FaultReason::tick_late, tick_late);
        set(FaultReason::clock_jump, clock_jump);

        const double a = in.acc_mps2;
        const bool sensor = cal_->has_accelerometer;
        set(FaultReason::acc_missing, sensor && !in.acc_valid);
        set(FaultReason::acc_not_finite, sensor && in.acc_valid && !is_finite(a));
        set(FaultReason::acc_implausible, sensor && in.acc_valid && is_finite(a) &&
                                              !(a <= cal_->max_abs_acc_mps2 && a >= -cal_->max_abs_acc_mps2));
        // The vehicle bus's reasons (docs/can.md), in their order from speed_error:
        // one latch call in a loop, not five inlined (the M3's flash is tight).
        const bool load_sensor = cal_->has_load_sensor;
        const bool bus[kBusFaults] = {
            in.speed_error,
            in.speed_timeout,
            load_sensor && !in.load_valid && !in.load_error && !in.load_timeout,
            load_sensor && in.load_error,
            load_sensor && in.load_timeout,
        };
        for (int i = 0; i < kBusFaults; ++i)
            set(static_cast<FaultReason>(static_cast<int>(FaultReason::speed_error) + i), bus[i]);
        acc_good_ = sensor && in.acc_valid && is_finite(a) && a <= cal_->max_abs_acc_mps2 &&
                    a >= -cal_->max_abs_acc_mps2;
        if (acc_good_) acc_mps2_ = a;
    }

    // The speed to go on: the last plausible one (rate-limited after a jump),
    // held while the bus gives nothing usable; 0 before the first.
    R speed_kmh() const { return speed_kmh_; }
    bool have_speed() const { return have_speed_; }
    // No speed fault active (none has happened within the recovery time).
    bool speed_sound() const { return (bits_ & kSpeedFaultBits) == 0 && have_speed_; }
    // This tick's acceleration is good and no acceleration fault is active.
    bool acc_sound() const { return acc_good_ && (bits_ & kAccFaultBits) == 0; }
    double acc_mps2() const { return acc_mps2_; }

    std::uint32_t bits() const { return bits_; }
    FaultReason first() const { return first_fault(bits_); }

private:
    // speed_error, speed_timeout, load_missing, load_error, load_timeout: consecutive.
    static constexpr int kBusFaults = 5;
    static_assert(static_cast<int>(FaultReason::load_timeout) ==
                      static_cast<int>(FaultReason::speed_error) + kBusFaults - 1,
                  "the bus's fault reasons are consecutive");

    // A latch is its bit in bits_ (set while the fault is active) and the time it may clear.
    void set(FaultReason r, bool bad) {
        const std::uint32_t bit = fault_bit(r);
        std::uint64_t& clear_at_us = clear_at_us_[static_cast<int>(r)];
        if (bad) {
            clear_at_us = now_us_ + recovery_us_;
            bits_ |= bit;
        } else if ((bits_ & bit) != 0 && !(now_us_ < clear_at_us)) {
            bits_ &= ~bit;
        }
    }

    const MonitorCalibration* cal_ = &kDefaultMonitorCalibration;
    std::uint64_t clear_at_us_[kFaultReasonCount] = {};
    std::uint32_t bits_ = 0;
    std::uint64_t now_us_ = 0;
    std::uint64_t stale_us_ = 0, recovery_us_ = 0;
    R up_kmh_per_us_ = 0, down_kmh_per_us_ = 0, slack_kmh_ = 0;
    std::uint32_t last_frame_ = 0;
    std::uint64_t frame_at_us_ = 0;
    bool have_frame_ = false;
    R speed_kmh_ = 0;
    std::uint64_t accepted_at_us_ = 0;
    bool have_speed_ = false;
    double acc_mps2_ = 0.0;
    bool acc_good_ = false;
};

}  // namespace halftruck
