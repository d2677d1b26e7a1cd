// Plausibility of the monitor's inputs, one latch per fault reason. A latch
// sets on the tick its condition holds and clears by itself once the condition
// has stayed away for the recovery time. Every comparison is written so that
// NaN and infinities take the fault branch: no input can reach undefined
// behaviour (nothing is converted to an integer, nothing indexes with it).
#pragma once

#include <cstdint>

#include "halftruck/monitor_calibration.hpp"
#include "halftruck/monitor_signals.hpp"
#include "halftruck/scalar_traits.hpp"

namespace halftruck {

class InputFaults {
public:
    // The calibration is caller-owned (in flash) and must outlive this object.
    void reset(const MonitorCalibration& c) {
        cal_ = &c;
        for (Latch& l : latch_) l = Latch{};
        have_frame_ = false;
        have_speed_ = false;
        speed_kmh_ = 0.0;
        acc_mps2_ = 0.0;
        acc_good_ = false;
    }

    // One tick at now_s (seconds since the first tick); tick_late and
    // clock_jump as the caller's clock judged them.
    void update(const MonitorInputs& in, double now_s, bool tick_late, bool clock_jump) {
        now_s_ = now_s;
        // Stale: the frame counter has not moved for the timeout.
        const bool new_frame = !have_frame_ || in.speed_frame != last_frame_;
        if (new_frame) {
            last_frame_ = in.speed_frame;
            frame_at_s_ = now_s;
            have_frame_ = true;
        }
        const double v = in.speed_kmh;
        const bool finite = is_finite(v);
        const bool stale = now_s - frame_at_s_ > cal_->stale_timeout_s;
        set(FaultReason::speed_invalid, !in.speed_valid);
        set(FaultReason::speed_not_finite, in.speed_valid && !finite);
        set(FaultReason::speed_negative, in.speed_valid && finite && v < 0.0);
        set(FaultReason::speed_implausible, in.speed_valid && finite && v > cal_->max_speed_kmh);
        set(FaultReason::speed_stale, stale);
        const bool value_ok = in.speed_valid && finite && v >= 0.0 && v <= cal_->max_speed_kmh && !stale;
        bool jump = false;
        if (value_ok && new_frame) {
            if (!have_speed_) {
                speed_kmh_ = v;
            } else {
                // What a truck can do since the last accepted value, plus the
                // signal's resolution; beyond it the used speed follows at that rate.
                const double since_s = now_s - accepted_at_s_;
                const double up = cal_->max_accel_mps2 * 3.6 * since_s + cal_->speed_jump_slack_kmh;
                const double down = cal_->max_decel_mps2 * 3.6 * since_s + cal_->speed_jump_slack_kmh;
                if (v > speed_kmh_ + up) {
                    jump = true;
                    speed_kmh_ += up - cal_->speed_jump_slack_kmh;  // the slack only for detection
                } else if (v < speed_kmh_ - down) {
                    jump = true;
                    speed_kmh_ -= down - cal_->speed_jump_slack_kmh;
                } else {
                    speed_kmh_ = v;
                }
            }
            accepted_at_s_ = now_s;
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
        acc_good_ = sensor && in.acc_valid && is_finite(a) && a <= cal_->max_abs_acc_mps2 &&
                    a >= -cal_->max_abs_acc_mps2;
        if (acc_good_) acc_mps2_ = a;
    }

    // The speed to go on: the last plausible one (rate-limited after a jump),
    // held while the bus gives nothing usable; 0 before the first.
    double speed_kmh() const { return speed_kmh_; }
    bool have_speed() const { return have_speed_; }
    // No speed fault active (none has happened within the recovery time).
    bool speed_sound() const { return (bits() & kSpeedBits) == 0 && have_speed_; }
    // This tick's acceleration is good and no acceleration fault is active.
    bool acc_sound() const { return acc_good_ && (bits() & kAccBits) == 0; }
    double acc_mps2() const { return acc_mps2_; }

    std::uint32_t bits() const {
        std::uint32_t b = 0;
        for (int i = 1; i < kFaultReasonCount; ++i)
            if (latch_[i].active) b |= fault_bit(static_cast<FaultReason>(i));
        return b;
    }
    FaultReason first() const { return first_fault(bits()); }

    static constexpr std::uint32_t kSpeedBits =
        fault_bit(FaultReason::speed_invalid) | fault_bit(FaultReason::speed_not_finite) |
        fault_bit(FaultReason::speed_negative) | fault_bit(FaultReason::speed_implausible) |
        fault_bit(FaultReason::speed_stale) | fault_bit(FaultReason::speed_jump);
    static constexpr std::uint32_t kAccBits = fault_bit(FaultReason::acc_missing) |
                                              fault_bit(FaultReason::acc_not_finite) |
                                              fault_bit(FaultReason::acc_implausible);

private:
    struct Latch {
        bool active = false;
        double clear_at_s = 0.0;
    };

    void set(FaultReason r, bool bad) {
        Latch& l = latch_[static_cast<int>(r)];
        if (bad) {
            l.active = true;
            l.clear_at_s = now_s_ + cal_->recovery_s;
        } else if (l.active && !(now_s_ < l.clear_at_s)) {
            l.active = false;
        }
    }

    const MonitorCalibration* cal_ = &kDefaultMonitorCalibration;
    Latch latch_[kFaultReasonCount] = {};
    double now_s_ = 0.0;
    std::uint32_t last_frame_ = 0;
    double frame_at_s_ = 0.0;
    bool have_frame_ = false;
    double speed_kmh_ = 0.0;
    double accepted_at_s_ = 0.0;
    bool have_speed_ = false;
    double acc_mps2_ = 0.0;
    bool acc_good_ = false;
};

}  // namespace halftruck
