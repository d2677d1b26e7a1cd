// The decision logic of the comfort speed limit (spec section 11), apart from
// how a speed is scored: which speed to try next, and what the answers so far
// imply. A sweep from v_lo in fixed steps finds the first speed over the limit
// (RCL(v) need not be monotonic, so bisection alone could miss a crossing); then
// bisection between the last comfortable and the first uncomfortable speed.
#pragma once

#include <cstdint>

#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

struct SweepConfig {
    double v_lo_kmh = 5.0;
    double v_hi_kmh = 150.0;
    double sweep_step_kmh = 1.0;
    double resolution_kmh = 0.1;
};

// The finest bisection resolution, km/h. Bisection halves [lo, hi] until it is
// no wider than the resolution: one below the spacing of doubles at hi (2.8e-14
// km/h at 150 km/h) is never reached and the search never ends. 1e-3 km/h is
// far above that spacing up to kMaxSweepTopKmh (1.1e-13 km/h there), above the
// resolution of a float speed (1.1e-4 km/h, so every bisection speed is a new
// run), and finer than anything a speed limit means (a J1939 speed resolves
// 1/256 km/h; the warning's margin is 2 km/h). A fixed floor, not one relative
// to v_hi: the same number for every calibration and every command.
inline constexpr double kMinResolutionKmh = 1e-3;
// The highest sweep top, km/h.
inline constexpr double kMaxSweepTopKmh = 1000.0;
// Bisection starts on one sweep step, no wider than the sweep's span (below
// kMaxSweepTopKmh), and ends at the resolution: 1000 / 2^20 < kMinResolutionKmh,
// so at most 20 halvings. report() stops there whatever the arithmetic does.
inline constexpr int kMaxBisectionHalvings = 20;
// The most sweep speeds one search may try.
inline constexpr double kMaxSweepSpeeds = 100000.0;

// The field of a SweepConfig that cannot work, if any.
enum class SweepField { none, v_lo_kmh, v_hi_kmh, sweep_step_kmh, resolution_kmh };

constexpr SweepField check_sweep(const SweepConfig& c) {
    if (!is_finite(c.v_lo_kmh) || !(c.v_lo_kmh > 0.0)) return SweepField::v_lo_kmh;
    if (!is_finite(c.v_hi_kmh) || !(c.v_hi_kmh > c.v_lo_kmh) || c.v_hi_kmh > kMaxSweepTopKmh)
        return SweepField::v_hi_kmh;
    if (!is_finite(c.sweep_step_kmh) || !(c.sweep_step_kmh > 0.0) ||
        !((c.v_hi_kmh - c.v_lo_kmh) / c.sweep_step_kmh < kMaxSweepSpeeds))
        return SweepField::sweep_step_kmh;
    if (!is_finite(c.resolution_kmh) || !(c.resolution_kmh >= kMinResolutionKmh))
        return SweepField::resolution_kmh;
    return SweepField::none;
}

constexpr const char* sweep_field_name(SweepField f) {
    switch (f) {
        case SweepField::none:
            return "none";
        case SweepField::v_lo_kmh:
            return "v_lo_kmh";
        case SweepField::v_hi_kmh:
            return "v_hi_kmh";
        case SweepField::sweep_step_kmh:
            return "sweep_step_kmh";
        case SweepField::resolution_kmh:
            return "resolution_kmh";
    }
    return "unknown";
}

// How many speeds the sweep tries at most (of a valid config).
constexpr std::uint64_t sweep_speed_count(const SweepConfig& c) {
    return static_cast<std::uint64_t>((c.v_hi_kmh - c.v_lo_kmh) / c.sweep_step_kmh + 1e-9) + 1;
}

// The fastest speed a search with this (valid) config runs: its last sweep
// speed (bisection stays between sweep speeds). Up to 1e-9 steps above v_hi.
constexpr double sweep_top_speed_kmh(const SweepConfig& c) {
    return c.v_lo_kmh + static_cast<double>(sweep_speed_count(c) - 1) * c.sweep_step_kmh;
}

enum class LimitStatus {
    running,
    found,        // limit_kmh is the largest comfortable speed, to the resolution
    above_range,  // no speed up to v_hi exceeds the limit
    below_range,  // v_lo already exceeds it
    over_band,    // a band search's lowest speed already exceeds it: the limit lies below, unsearched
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
        case LimitStatus::over_band:
            return "over_band";
        case LimitStatus::invalid:
            return "invalid";
    }
    return "unknown";
}

// The grid speeds a search tries: from the first to the last sweep speed by
// index (v_lo + i step). The whole sweep unless the caller asks for a band.
struct SpeedBand {
    double from_kmh = 0.0;            // the band's lowest speed: the grid speed at or below it
    double to_kmh = kMaxSweepTopKmh;  // its highest: the grid speed at or above it
};

class SpeedLimitSweep {
public:
    // The spec's search: every sweep speed from v_lo up to the first over the
    // limit, then bisection below it.
    LimitStatus start(const SweepConfig& config) { return start(config, SpeedBand{}); }

    // A search of the band's grid speeds (the grid speed at or below from_kmh
    // to the one at or above to_kmh): up from the band's lowest to the first
    // over the limit, then bisection below it, as the spec's search does. When
    // the band's lowest is already over: over_band (below_range if that is
    // v_lo), the limit lies below it and is not searched. All comfortable up to
    // the band's top: above_range, limit_kmh() that top. So the answer is the
    // spec's whenever no grid speed below checked_from_kmh() is over the limit:
    // a caller that knows the truck's speed stays above that asks only about
    // the speeds it can reach, and asks again when it leaves them.
    LimitStatus start(const SweepConfig& config, const SpeedBand& band) {
        config_ = config;
        bisecting_ = false;
        lo_kmh_ = config.v_lo_kmh;
        hi_kmh_ = config.v_hi_kmh;
        lo_rcl_db_ = 0.0;
        halvings_ = 0;
        const bool valid = check_sweep(config) == SweepField::none && is_finite(band.from_kmh) &&
                           is_finite(band.to_kmh) && !(band.to_kmh < band.from_kmh);
        count_ = valid ? sweep_speed_count(config) : 0;
        first_ = last_ = index_ = 0;
        if (valid) {
            first_ = grid_index_below(band.from_kmh);
            last_ = grid_index_above(band.to_kmh);
            if (last_ < first_) last_ = first_;
        }
        index_ = first_;
        next_kmh_ = speed_at(index_);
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
            if (over && index_ == first_) {
                lo_kmh_ = hi_kmh_ = speed;
                lo_rcl_db_ = peak_rcl_db;
                return status_ = index_ == 0 ? LimitStatus::below_range : LimitStatus::over_band;
            }
            if (!over) {
                lo_kmh_ = speed;
                lo_rcl_db_ = peak_rcl_db;
                if (index_ >= last_) {
                    hi_kmh_ = speed + config_.sweep_step_kmh;
                    return status_ = LimitStatus::above_range;
                }
                next_kmh_ = speed_at(++index_);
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
        if (hi_kmh_ - lo_kmh_ <= config_.resolution_kmh || halvings_ >= kMaxBisectionHalvings)
            return status_ = LimitStatus::found;
        next_kmh_ = 0.5 * (lo_kmh_ + hi_kmh_);
        ++halvings_;
        return status_;
    }

    void fail() { status_ = LimitStatus::invalid; }

    LimitStatus status() const { return status_; }
    // The largest speed known comfortable (v_lo when below range, the band's
    // lowest when over it, the last sweep speed tried when above).
    double limit_kmh() const { return lo_kmh_; }
    double rcl_at_limit_db() const { return lo_rcl_db_; }
    // The lowest speed known over the limit (past the last tried when none is).
    double first_over_kmh() const { return hi_kmh_; }
    bool bisecting() const { return bisecting_; }
    int halvings() const { return halvings_; }  // bisection speeds asked for so far
    // The lowest grid speed tried: the answer is the spec's for a road with no
    // grid speed below it over the limit. v_lo for the spec's search.
    double checked_from_kmh() const { return speed_at(first_); }
    // Whether the search tried every grid speed up to the sweep's top (or found
    // an over speed below it): false for a band that ended comfortable below it.
    bool reached_top() const { return status_ != LimitStatus::above_range || last_ + 1 >= count_; }

private:
    double speed_at(std::uint64_t i) const {
        return config_.v_lo_kmh + static_cast<double>(i) * config_.sweep_step_kmh;
    }
    // The last grid index at or below v (0 below v_lo), the first at or above
    // it (the top's above v_hi); bounded by the grid's size.
    std::uint64_t grid_index_below(double v) const {
        const double u = (v - config_.v_lo_kmh) / config_.sweep_step_kmh + 1e-9;
        if (!(u > 0.0)) return 0;
        if (u >= static_cast<double>(count_ - 1)) return count_ - 1;
        return static_cast<std::uint64_t>(u);
    }
    std::uint64_t grid_index_above(double v) const {
        const double u = (v - config_.v_lo_kmh) / config_.sweep_step_kmh - 1e-9;
        if (!(u > 0.0)) return 0;
        if (u >= static_cast<double>(count_ - 1)) return count_ - 1;
        const std::uint64_t i = static_cast<std::uint64_t>(u);
        return static_cast<double>(i) < u ? i + 1 : i;
    }

    SweepConfig config_{};
    LimitStatus status_ = LimitStatus::invalid;
    std::uint64_t index_ = 0;
    std::uint64_t count_ = 0;
    std::uint64_t first_ = 0;  // the band's lowest grid index
    std::uint64_t last_ = 0;   // and its highest
    double next_kmh_ = 0.0;
    double lo_kmh_ = 0.0;
    double hi_kmh_ = 0.0;
    double lo_rcl_db_ = 0.0;
    int halvings_ = 0;
    bool bisecting_ = false;
};

}  // namespace halftruck
