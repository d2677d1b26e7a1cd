// The decision logic of the comfort speed limit (spec section 11), apart from
// how a speed is scored: which speed to try next, and what the answers so far
// imply. A sweep from v_lo in fixed steps finds the first speed over the limit
// (RCL(v) need not be monotonic, so bisection alone could miss a crossing); then
// bisection between the last comfortable and the first uncomfortable speed.
#pragma once

#include <cstdint>

#include "halftruck/scalar_traits.hpp"

namespace halftruck {

struct SweepConfig {
    double v_lo_kmh = 5.0;
    double v_hi_kmh = 150.0;
    double sweep_step_kmh = 1.0;
    double resolution_kmh = 0.1;
};

enum class LimitStatus {
    running,
    found,        // limit_kmh is the largest comfortable speed, to the resolution
    above_range,  // no speed up to v_hi exceeds the limit
    below_range,  // v_lo already exceeds it
    invalid,      // bad configuration, or a run could not start
};

constexpr const char* limit_status_name(LimitStatus s) {
    switch (s) {
        case LimitStatus::running:
            return "running";
        case LimitStatus::found:
            return "found";
        case LimitStatus::above_range:
            return "above_range";
        case LimitStatus::below_range:
            return "below_range";
        case LimitStatus::invalid:
            return "invalid";
    }
    return "unknown";
}

class SpeedLimitSweep {
public:
    LimitStatus start(const SweepConfig& config) {
        config_ = config;
        index_ = 0;
        bisecting_ = false;
        lo_kmh_ = config.v_lo_kmh;
        hi_kmh_ = config.v_hi_kmh;
        lo_rcl_db_ = 0.0;
        const double span = (config.v_hi_kmh - config.v_lo_kmh) / config.sweep_step_kmh;
        const bool valid = is_finite(config.v_lo_kmh) && is_finite(config.v_hi_kmh) &&
                           config.v_lo_kmh > 0.0 && config.v_hi_kmh > config.v_lo_kmh &&
                           is_finite(config.sweep_step_kmh) && config.sweep_step_kmh > 0.0 &&
                           span < 100000.0 && is_finite(config.resolution_kmh) && config.resolution_kmh > 0.0;
        count_ = valid ? static_cast<std::uint64_t>(span + 1e-9) + 1 : 0;
        next_kmh_ = config.v_lo_kmh;
        status_ = valid ? LimitStatus::running : LimitStatus::invalid;
        return status_;
    }

    // The speed whose verdict report() expects next (while running).
    double next_speed_kmh() const { return next_kmh_; }

    // The verdict on next_speed_kmh(): whether its peak RCL is over the limit.
    LimitStatus report(bool over, double peak_rcl_db) {
        if (status_ != LimitStatus::running) return status_;
        const double speed = next_kmh_;
        if (!bisecting_) {
            if (over && index_ == 0) {
                lo_kmh_ = hi_kmh_ = speed;
                lo_rcl_db_ = peak_rcl_db;
                return status_ = LimitStatus::below_range;
            }
            if (!over) {
                lo_kmh_ = speed;
                lo_rcl_db_ = peak_rcl_db;
                if (++index_ >= count_) {
                    hi_kmh_ = speed + config_.sweep_step_kmh;
                    return status_ = LimitStatus::above_range;
                }
                next_kmh_ = config_.v_lo_kmh + static_cast<double>(index_) * config_.sweep_step_kmh;
                return status_;
            }
            hi_kmh_ = speed;
            bisecting_ = true;
        } else if (over) {
            hi_kmh_ = speed;
        } else {
            lo_kmh_ = speed;
            lo_rcl_db_ = peak_rcl_db;
        }
        if (hi_kmh_ - lo_kmh_ <= config_.resolution_kmh) return status_ = LimitStatus::found;
        next_kmh_ = 0.5 * (lo_kmh_ + hi_kmh_);
        return status_;
    }

    void fail() { status_ = LimitStatus::invalid; }

    LimitStatus status() const { return status_; }
    // The largest speed known comfortable (v_lo when below range, the last
    // sweep speed when above).
    double limit_kmh() const { return lo_kmh_; }
    double rcl_at_limit_db() const { return lo_rcl_db_; }
    // The lowest speed known over the limit (past v_hi when none is).
    double first_over_kmh() const { return hi_kmh_; }
    bool bisecting() const { return bisecting_; }

private:
    SweepConfig config_{};
    LimitStatus status_ = LimitStatus::invalid;
    std::uint64_t index_ = 0;
    std::uint64_t count_ = 0;
    double next_kmh_ = 0.0;
    double lo_kmh_ = 0.0;
    double hi_kmh_ = 0.0;
    double lo_rcl_db_ = 0.0;
    bool bisecting_ = false;
};

}  // namespace halftruck
