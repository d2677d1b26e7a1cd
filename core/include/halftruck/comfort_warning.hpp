// The warning's state machine: two demands, each with its own hysteresis (the
// speed against the limit ahead, the measured RCL against 113 dB), and an
// output that, once switched, holds for a minimum time. So a speed wavering
// around the limit, or an RCL around 113 dB, cannot make the warning chatter.
//
// A speed fault holds the speed demand as it was (a warning does not drop
// because the bus went quiet), for at most speed_fault_hold_s: after that a
// speed that cannot be trusted no longer keeps a warning on. The measured-RCL
// demand needs no speed and keeps working through a speed fault.
#pragma once

#include "halftruck/monitor_calibration.hpp"
#include "halftruck/monitor_signals.hpp"

namespace halftruck {

struct WarningDemand {
    double speed_kmh = 0.0;
    bool limit_known = false;  // the limit ahead is known (over the whole look-ahead or part of it)
    bool limit_ready = false;  // over the whole look-ahead: only then may the speed demand drop
    bool route_over = false;   // past the route's end: nothing ahead to warn of
    double limit_kmh = 0.0;
    bool rcl_valid = false;
    double rcl_db = 0.0;
    bool speed_fault = false;  // the speed cannot be trusted: hold the speed demand
};

class ComfortWarning {
public:
    void reset(const MonitorCalibration& c) {
        cal_ = &c;
        on_ = false;
        ever_switched_ = false;
        switched_at_s_ = 0.0;
        speed_demand_ = false;
        rcl_demand_ = false;
        reason_ = WarningReason::none;
        in_speed_fault_ = false;
        speed_fault_since_s_ = 0.0;
    }

    void update(double now_s, const WarningDemand& d) {
        if (d.speed_fault && !in_speed_fault_) speed_fault_since_s_ = now_s;
        in_speed_fault_ = d.speed_fault;
        const double on_below = d.limit_kmh - cal_->warning_margin_kmh;
        if (d.speed_fault) {
            // Held as it was, until the hold time has run out.
            if (!(now_s - speed_fault_since_s_ < cal_->speed_fault_hold_s)) speed_demand_ = false;
        } else if (d.route_over) {
            speed_demand_ = false;
        } else if (d.limit_known && d.speed_kmh > on_below) {
            speed_demand_ = true;
        } else if (d.limit_ready && d.speed_kmh <= on_below - cal_->warning_hysteresis_kmh) {
            speed_demand_ = false;  // a limit not yet searched never counts as comfortable
        }
        if (d.rcl_valid && d.rcl_db > cal_->measured_rcl_on_db)
            rcl_demand_ = true;
        else if (!d.rcl_valid || d.rcl_db < cal_->measured_rcl_on_db - cal_->measured_rcl_hysteresis_db)
            rcl_demand_ = false;

        const bool want = speed_demand_ || rcl_demand_;
        const double held_s = now_s - switched_at_s_;
        if (want != on_ && (!ever_switched_ || held_s >= (on_ ? cal_->min_on_s : cal_->min_off_s))) {
            on_ = want;
            ever_switched_ = true;
            switched_at_s_ = now_s;
        }
        if (on_ && want) reason_ = speed_demand_ ? WarningReason::limit_ahead : WarningReason::measured_rcl;
        if (!on_) reason_ = WarningReason::none;
    }

    bool on() const { return on_; }
    WarningReason reason() const { return reason_; }

private:
    const MonitorCalibration* cal_ = &kDefaultMonitorCalibration;
    bool on_ = false;
    bool ever_switched_ = false;
    double switched_at_s_ = 0.0;
    bool speed_demand_ = false;
    bool rcl_demand_ = false;
    WarningReason reason_ = WarningReason::none;
    bool in_speed_fault_ = false;
    double speed_fault_since_s_ = 0.0;
};

}  // namespace halftruck
