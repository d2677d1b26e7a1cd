// The warning's state machine: two demands, each with its own hysteresis (the
// speed against the limit ahead, the measured RCL against 113 dB or the
// measured Wk-weighted running RMS against its threshold), and an
// output that, once switched, holds for a minimum time. So a speed wavering
// around the limit, or an RCL around 113 dB, cannot make the warning chatter.
//
// A speed fault holds the speed demand as it was (a warning does not drop
// because the bus went quiet), for at most speed_fault_hold_s: after that a
// speed that cannot be trusted no longer keeps a warning on. The measured-RCL
// demand needs no speed and keeps working through a speed fault.
// Time in whole microseconds, speeds in R (monitor_numbers.hpp).
#pragma once

#include <cstdint>

#include "halftruck/monitor/monitor_calibration.hpp"
#include "halftruck/monitor/monitor_numbers.hpp"
#include "halftruck/monitor/monitor_signals.hpp"

namespace halftruck {

template <typename R>
struct WarningDemand {
    R speed_kmh = 0;
    bool limit_known = false;  // the limit ahead is known (over the whole look-ahead or part of it)
    bool limit_ready = false;  // over the whole look-ahead: only then may the speed demand drop
    bool route_over = false;   // past the route's end: nothing ahead to warn of
    R limit_kmh = 0;
    // The measured measure (the RCL or the Wk-weighted running RMS, by the
    // calibration's metric), judged by the monitor against its threshold:
    // above the on threshold, below the off one (on less the hysteresis).
    bool measured_valid = false;
    bool measured_above_on = false;
    bool measured_below_off = false;
    bool speed_fault = false;  // the speed cannot be trusted: hold the speed demand
};

template <typename R>
class ComfortWarning {
public:
    void reset(const MonitorCalibration& c) {
        cal_ = &c;
        on_ = false;
        ever_switched_ = false;
        switched_at_us_ = 0;
        speed_demand_ = false;
        rcl_demand_ = false;
        reason_ = WarningReason::none;
        in_speed_fault_ = false;
        speed_fault_since_us_ = 0;
        margin_kmh_ = static_cast<R>(c.warning_margin_kmh);
        hysteresis_kmh_ = static_cast<R>(c.warning_hysteresis_kmh);
        hold_us_ = us_of(c.speed_fault_hold_s);
        min_on_us_ = us_of(c.min_on_s);
        min_off_us_ = us_of(c.min_off_s);
    }

    void update(std::uint64_t now_us, const WarningDemand<R>& d) {
        if (d.speed_fault && !in_speed_fault_) speed_fault_since_us_ = now_us;
        in_speed_fault_ = d.speed_fault;
        const R on_below = d.limit_kmh - margin_kmh_;
        if (d.speed_fault) {
            // Held as it was, until the hold time has run out.
            if (!(now_us - speed_fault_since_us_ < hold_us_)) speed_demand_ = false;
        } else if (d.route_over) {  // NOLINT(bugprone-branch-clone): the order of the branches decides
            speed_demand_ = false;
        } else if (d.limit_known && d.speed_kmh > on_below) {
            speed_demand_ = true;
        } else if (d.limit_ready && d.speed_kmh <= on_below - hysteresis_kmh_) {
            speed_demand_ = false;  // a limit not yet searched never counts as comfortable
        }
        if (d.measured_valid && d.measured_above_on)
            rcl_demand_ = true;
        else if (!d.measured_valid || d.measured_below_off)
            rcl_demand_ = false;

        const bool want = speed_demand_ || rcl_demand_;
        const std::uint64_t held_us = now_us - switched_at_us_;
        if (want != on_ && (!ever_switched_ || held_us >= (on_ ? min_on_us_ : min_off_us_))) {
            on_ = want;
            ever_switched_ = true;
            switched_at_us_ = now_us;
        }
        if (on_ && want)
            reason_ = speed_demand_
                          ? WarningReason::limit_ahead
                          : (cal_->metric == ComfortMetric::iso2631 ? WarningReason::measured_iso2631
                                                                    : WarningReason::measured_rcl);
        if (!on_) reason_ = WarningReason::none;
    }

    bool on() const { return on_; }
    WarningReason reason() const { return reason_; }

private:
    const MonitorCalibration* cal_ = &kDefaultMonitorCalibration;
    bool on_ = false;
    bool ever_switched_ = false;
    std::uint64_t switched_at_us_ = 0;
    bool speed_demand_ = false;
    bool rcl_demand_ = false;
    WarningReason reason_ = WarningReason::none;
    bool in_speed_fault_ = false;
    std::uint64_t speed_fault_since_us_ = 0;
    R margin_kmh_ = 0, hysteresis_kmh_ = 0;
    std::uint64_t hold_us_ = 0, min_on_us_ = 0, min_off_us_ = 0;
};

}  // namespace halftruck
