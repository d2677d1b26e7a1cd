// The comfort limits of the road ahead. The route is cut into windows of
// window_length_m every window_hop_m (on the sample grid); each window is
// searched alone for its comfort speed limit (ComfortLimitSearch over the route
// seen through the window: exactly a profile file cut to that stretch), in
// bounded slices of model steps. A window's limit does not depend on the truck's
// speed, so it is searched once, in route order, and kept in a small ring of the
// windows ahead until the truck has passed it.
//
// Where a window's limit applies, so that a speed bump does not hold the
// warning over the whole 60 m window around it:
//  * it starts where the window's road first leaves the straight line through
//    its start by more than feature_threshold_m (the onset of the bump, the
//    pothole or the rough road: nothing before it can be uncomfortable);
//  * it ends at x_over, the front axle's position when the run at the first
//    speed over the limit first went over (the front axle is past the cause;
//    the rear may still be on it: the warning does not wait for it, so it does
//    not spill onto the road after a bump). On a road rough from the window's start it ends no earlier
//    than the window's core (its middle hop), so that overlapping windows leave
//    no gap along a long rough stretch.
// A window with no speed over the limit up to the sweep's top says nothing
// below that top.
//
// A window is not cut in the middle of a feature: a window that would start on
// a bump, a plateau or a pothole starts instead, up to window_start_search_m
// earlier, at the first sample with straight road for 8 m before it (as a
// stretch alone starts where its feature starts). Cutting a plateau on its down
// ramp would make a step of the cut and a limit of the artefact.
//
// Overlapping windows (length > hop) give every obstacle a window that holds it
// with at least length - hop of road before it: run-up, as the stretch alone has.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/comfort_limit_search.hpp"
#include "halftruck/compact_route.hpp"
#include "halftruck/monitor_calibration.hpp"
#include "halftruck/monitor_signals.hpp"
#include "halftruck/road_source.hpp"

namespace halftruck {

struct LimitAhead {
    LimitState state = LimitState::not_ready;
    bool known = false;      // at least one window in the range is searched
    double limit_kmh = 0.0;  // the lowest that applies there (the sweep's top if none)
    double from_m = 0.0;     // where it starts to apply
};

// One window's result: its limit and where that limit applies.
struct WindowLimit {
    LimitStatus status = LimitStatus::invalid;
    bool level = false;    // found level, not searched
    double start_m = 0.0;  // where its search started (the clean start)
    double limit_kmh = 0.0;
    double apply_from_m = 0.0;
    double apply_to_m = 0.0;
    std::uint64_t steps = 0;
};

template <typename T, std::size_t RmsCapacity, std::size_t WindowCapacity>
class LookaheadLimits {
    static_assert(WindowCapacity >= 3, "the ring holds the window under the truck, the next, and one ahead");

public:
    using P = Position<T>;

    // The route, params and calibration are caller-owned and must outlive this.
    // False when a window's search cannot start (see search_status()).
    bool initialize(const VehicleParams& params, const ModelFeatures& features, const CompactRoute& route,
                    const MonitorCalibration& cal) {
        params_ = &params;
        features_ = features;
        route_ = &route;
        config_.sweep = cal.sweep;
        config_.run.dt_s = cal.model_dt_s;
        config_.run.tau_s = cal.rms_tau_s;
        config_.run.block_samples = cal.rms_block_samples;
        config_.run.limit_db = cal.limit_db;
        wheelbase_m_ = params.wheelbase_m();
        feature_counts_ = cal.feature_threshold_m / route.quantum_m;
        start_search_samples_ = rounded_samples(cal.window_start_search_m / route.spacing_m);
        const double spacing = route.spacing_m;
        const std::size_t last = route.count - 1;
        hop_samples_ = rounded_samples(cal.window_hop_m / spacing);
        length_samples_ = rounded_samples(cal.window_length_m / spacing);
        if (length_samples_ < hop_samples_) length_samples_ = hop_samples_;
        if (length_samples_ > last) length_samples_ = last;
        core_offset_samples_ = (length_samples_ - hop_samples_) / 2;
        windows_ =
            last > length_samples_ ? 1 + (last - length_samples_ + hop_samples_ - 1) / hop_samples_ : 1;
        oldest_ = 0;
        next_ = 0;
        searched_ = 0;
        searching_ = false;
        worst_steps_ = worst_window_steps(params.wheelbase_m());
        // One trial start finds every set-up error before the first tick.
        const LimitStatus trial = search_.start(params, features, window_road(0), config_);
        return trial != LimitStatus::invalid;
    }

    // Drops the windows whose core is behind rear_x_m, then searches ahead for
    // at most max_steps model steps. Returns the steps taken.
    std::uint64_t work(std::uint64_t max_steps, double rear_x_m) {
        while (oldest_ < next_ && window_to_m(oldest_) < rear_x_m &&
               ring_[oldest_ % WindowCapacity].apply_to_m < rear_x_m)
            ++oldest_;
        // The truck got ahead of the search (a slow start, a jump of the odometer): chase it.
        while (next_ < windows_ && window_to_m(next_) < rear_x_m) {
            searching_ = false;
            oldest_ = ++next_;
        }
        std::uint64_t taken = 0;
        while (taken < max_steps && next_ < windows_ && next_ - oldest_ < WindowCapacity) {
            if (!searching_ && level(next_)) {
                // Nothing on it can be uncomfortable: no search (one such window a tick,
                // so the scan's work per tick stays bounded by one window's samples).
                store_level(ring_[next_ % WindowCapacity], next_);
                ++next_;
                ++searched_;
                break;
            }
            if (!searching_) {
                start_sample_ = clean_start_sample(next_);
                search_.start(*params_, features_, window_road(next_), config_);
                searching_ = true;
            }
            const std::uint64_t before = search_.steps();
            const LimitStatus s = search_.run(max_steps - taken);
            taken += search_.steps() - before;
            if (s == LimitStatus::running) break;
            store(ring_[next_ % WindowCapacity], s);
            searching_ = false;
            ++next_;
            ++searched_;
        }
        return taken;
    }

    // The lowest limit that applies anywhere in [from_m, to_m]; not_ready when a
    // window reaching into it is not searched yet. A rough stretch counts as one:
    // where the road in the range continues rough (windows not level) beyond
    // to_m, the searched windows of that continuation count too, up to the first
    // level window. So a long rough road's limit (its worst part may lie 200 m
    // in) is known, and warned for, before the truck reaches the road's start.
    LimitAhead query(double from_m, double to_m) const {
        LimitAhead a;
        if (from_m > route_->end_m()) {
            a.state = LimitState::none_ahead;
            return a;
        }
        a.state = LimitState::ready;
        a.limit_kmh = config_.sweep.v_hi_kmh;
        a.from_m = from_m;
        double reach_m = -1e300;  // how far rough road connected to the range goes
        // Windows before oldest_ are behind from_m; at most WindowCapacity + 1 steps.
        for (std::size_t k = oldest_; k < windows_ && window_from_m(k) <= to_m; ++k) {
            if (window_to_m(k) < from_m) continue;
            if (k >= next_) {
                a.state = LimitState::not_ready;
                return a;
            }
            a.known = true;
            const Slot& slot = ring_[k % WindowCapacity];
            if (slot.apply_to_m < from_m || slot.apply_from_m > to_m) continue;
            take(a, slot);
            if (!slot.level && slot.apply_to_m > reach_m) reach_m = slot.apply_to_m;
        }
        // The rough road's continuation beyond the range: the searched windows
        // whose rough road joins it (overlapping windows' ranges overlap where the
        // road stays rough), until a level window or a gap.
        for (std::size_t k = oldest_; reach_m > to_m - kJoinM && k < next_; ++k) {
            const Slot& slot = ring_[k % WindowCapacity];
            if (slot.apply_to_m <= to_m || slot.level) continue;
            if (slot.apply_from_m > reach_m + kJoinM) break;
            take(a, slot);
            if (slot.apply_to_m > reach_m) reach_m = slot.apply_to_m;
        }
        return a;
    }

    // The look-ahead the ring can always serve once the search keeps up: the
    // windows from the one under the rear axle to the one past the end of the
    // look-ahead, with one being searched.
    double max_lookahead_m(double wheelbase_m) const {
        return static_cast<double>(WindowCapacity - 2) * hop_m() - wheelbase_m;
    }

    // The most model steps one window's search can take: every sweep speed
    // comfortable and the bisection at the slowest (the runs' default lengths).
    std::uint64_t worst_steps() const { return worst_steps_; }
    std::size_t window_count() const { return windows_; }
    double hop_m() const { return static_cast<double>(hop_samples_) * route_->spacing_m; }
    double length_m() const { return static_cast<double>(length_samples_) * route_->spacing_m; }
    std::size_t windows_searched() const { return searched_; }
    double window_from_m(std::size_t k) const { return sample_m(k * hop_samples_); }
    double window_to_m(std::size_t k) const { return sample_m(window_end_sample(k)); }
    double core_from_m(std::size_t k) const {
        return k == 0 ? route_->begin_m : sample_m(k * hop_samples_ + core_offset_samples_);
    }
    double core_to_m(std::size_t k) const {
        return k + 1 >= windows_ ? route_->end_m()
                                 : sample_m(k * hop_samples_ + core_offset_samples_ + hop_samples_);
    }
    // A searched window's result (k must be in the ring: oldest <= k < next).
    double window_limit_kmh(std::size_t k) const { return ring_[k % WindowCapacity].limit_kmh; }
    double window_start_m(std::size_t k) const { return ring_[k % WindowCapacity].start_m; }
    double window_apply_from_m(std::size_t k) const { return ring_[k % WindowCapacity].apply_from_m; }
    double window_apply_to_m(std::size_t k) const { return ring_[k % WindowCapacity].apply_to_m; }
    std::uint64_t window_steps(std::size_t k) const { return ring_[k % WindowCapacity].steps; }
    LimitStatus window_status(std::size_t k) const { return ring_[k % WindowCapacity].status; }
    std::size_t next_window() const { return next_; }
    std::size_t oldest_window() const { return oldest_; }

    // Window k searched alone, to its end, with the given search and config
    // (the calibration's, or the spec's full sweep): as work() does, but for any
    // window and without touching the ring. Const: threads may share this
    // object, each with a search of its own (the host's map builder).
    template <std::size_t N>
    WindowLimit search_alone(std::size_t k, const LimitSearchConfig& config,
                             ComfortLimitSearch<T, N>& search) const {
        WindowLimit w;
        if (k >= windows_) return w;
        if (level(k)) {
            store_level(w, k);
            w.limit_kmh = config.sweep.v_hi_kmh;
            return w;
        }
        const std::size_t first = clean_start_sample(k);
        const RoadSource<T> road = RoadSource<T>::route(route_, P(sample_m(first)), P(window_to_m(k)));
        search.start(*params_, features_, road, config);
        LimitStatus s = search.status();
        for (int slice = 0; slice < 100000 && s == LimitStatus::running; ++slice) s = search.run(1000000);
        return result_of(k, first, s, search);
    }

    // The road the search of window k runs: from its clean start.
    RoadSource<T> window_road(std::size_t k) const {
        const std::size_t first = k == next_ && searching_ ? start_sample_ : k * hop_samples_;
        return RoadSource<T>::route(route_, P(sample_m(first)), P(window_to_m(k)));
    }

private:
    using Slot = WindowLimit;

    void store(Slot& slot, LimitStatus s) const { slot = result_of(next_, start_sample_, s, search_); }

    // Window k's result, from the search that ran it from sample `first`.
    template <std::size_t N>
    WindowLimit result_of(std::size_t k, std::size_t first, LimitStatus s,
                          const ComfortLimitSearch<T, N>& search) const {
        WindowLimit slot;
        slot.status = s;
        slot.level = false;
        slot.steps = search.steps();
        slot.limit_kmh = search.limit_kmh();
        slot.start_m = sample_m(first);
        slot.apply_from_m = slot.start_m;
        slot.apply_to_m = window_to_m(k);
        if (s == LimitStatus::found || s == LimitStatus::below_range) {
            const double over_m = static_cast<double>(search.over_front_x_m());
            const std::size_t onset = onset_sample(k, first, over_m);
            slot.apply_from_m = sample_m(onset);
            slot.apply_to_m = over_m;
            if (onset == first && slot.apply_to_m < core_to_m(k)) slot.apply_to_m = core_to_m(k);
        } else if (s == LimitStatus::invalid) {
            slot.limit_kmh = 0.0;  // a search that could not run never says "comfortable"
        }
        return slot;
    }

    // The first sample of window k, up to x_over, where the road leaves the
    // straight line through the window's first segment by more than the
    // threshold; the window's first sample if none does. At most the window's
    // samples: bounded by the data, once per window.
    std::size_t onset_sample(std::size_t k, std::size_t first, double over_m) const {
        std::size_t last = window_end_sample(k);
        const double u = (over_m - route_->begin_m) / route_->spacing_m;
        if (u >= static_cast<double>(first) && u < static_cast<double>(last))
            last = static_cast<std::size_t>(u) + 1;
        const double c0 = route_->counts[first];
        const double slope = static_cast<double>(route_->counts[first + 1]) - c0;
        for (std::size_t i = first + 1; i <= last; ++i) {
            const double off =
                static_cast<double>(route_->counts[i]) - c0 - slope * static_cast<double>(i - first);
            if (off > feature_counts_ || off < -feature_counts_) return i - 1;
        }
        return first;
    }

    // A level window: every sample within kLevelCounts of the line through its
    // first two. A 2 mm bump gives at most 101 dB at any speed (damped truck),
    // and a 2 mm corrugation at the body's resonance about 115 dB; 0.5 mm, four
    // times less, stays some 10 dB under the limit. Composed routes' level
    // stretches are exactly level: without this a level window (every sweep
    // speed comfortable) is the search's most expensive case.
    bool level(std::size_t k) const {
        const std::size_t first = k * hop_samples_, last = window_end_sample(k);
        const double c0 = route_->counts[first];
        const double slope = static_cast<double>(route_->counts[first + 1]) - c0;
        const double tolerance = kLevelM / route_->quantum_m;
        for (std::size_t i = first + 2; i <= last; ++i) {
            const double off =
                static_cast<double>(route_->counts[i]) - c0 - slope * static_cast<double>(i - first);
            if (off > tolerance || off < -tolerance) return false;
        }
        return true;
    }

    static void take(LimitAhead& a, const Slot& slot) {
        if (slot.limit_kmh < a.limit_kmh) {
            a.limit_kmh = slot.limit_kmh;
            a.from_m = slot.apply_from_m;
        }
    }

    void store_level(Slot& slot, std::size_t k) const {
        slot = WindowLimit{};
        slot.status = LimitStatus::above_range;
        slot.level = true;
        slot.steps = 0;
        slot.limit_kmh = config_.sweep.v_hi_kmh;
        slot.start_m = window_from_m(k);
        slot.apply_from_m = slot.start_m;
        slot.apply_to_m = window_to_m(k);
    }

    // Straight road for kStraightSamples before sample i: within the threshold
    // of the line through the first two of them.
    bool straight_before(std::size_t i) const {
        if (i < kStraightSamples) return true;  // the route's beginning is a clean start
        const std::size_t a = i - kStraightSamples;
        const double c0 = route_->counts[a];
        const double slope = static_cast<double>(route_->counts[a + 1]) - c0;
        for (std::size_t j = a + 2; j <= i; ++j) {
            const double off =
                static_cast<double>(route_->counts[j]) - c0 - slope * static_cast<double>(j - a);
            if (off > feature_counts_ || off < -feature_counts_) return false;
        }
        return true;
    }

    // Window k's start moved back to a clean cut, if one is near; bounded by
    // the search distance times the 2 m checked at each sample.
    std::size_t clean_start_sample(std::size_t k) const {
        const std::size_t nominal = k * hop_samples_;
        for (std::size_t back = 0; back <= start_search_samples_ && back <= nominal; ++back)
            if (straight_before(nominal - back)) return nominal - back;
        return nominal;
    }

    static std::size_t rounded_samples(double n) {
        if (!(n >= 1.0)) return 1;
        if (n > 1e9) return 1000000000;
        return static_cast<std::size_t>(n + 0.5);
    }
    double sample_m(std::size_t i) const {
        return route_->begin_m + route_->spacing_m * static_cast<double>(i);
    }
    std::size_t window_end_sample(std::size_t k) const {
        const std::size_t end = k * hop_samples_ + length_samples_;
        return end < route_->count - 1 ? end : route_->count - 1;
    }

    std::uint64_t worst_window_steps(double wheelbase_m) const {
        const SweepConfig& s = config_.sweep;
        const double length_m = static_cast<double>(length_samples_) * route_->spacing_m + wheelbase_m;
        const auto run = [&](double kmh) {
            return run_steps(length_m / (kmh / 3.6) + kRunTailS, config_.run.dt_s) + 1.0;
        };
        double total = 0.0;
        const double sweeps = (s.v_hi_kmh - s.v_lo_kmh) / s.sweep_step_kmh;
        for (double i = 0.0; i <= sweeps + 1e-9; i += 1.0) total += run(s.v_lo_kmh + i * s.sweep_step_kmh);
        for (double gap = s.sweep_step_kmh; gap > s.resolution_kmh; gap *= 0.5) total += run(s.v_lo_kmh);
        return static_cast<std::uint64_t>(total);
    }

    const VehicleParams* params_ = nullptr;
    ModelFeatures features_{};
    const CompactRoute* route_ = nullptr;
    LimitSearchConfig config_{};
    ComfortLimitSearch<T, RmsCapacity> search_{};
    Slot ring_[WindowCapacity] = {};
    std::size_t hop_samples_ = 1;
    std::size_t length_samples_ = 1;
    std::size_t core_offset_samples_ = 0;
    std::size_t windows_ = 0;
    std::size_t oldest_ = 0;  // the first window still in the ring
    std::size_t next_ = 0;    // the window being searched (or next to be)
    std::size_t searched_ = 0;
    std::uint64_t worst_steps_ = 0;
    double wheelbase_m_ = 0.0;
    double feature_counts_ = 20.0;  // the feature threshold in counts
    std::size_t start_search_samples_ = 0;
    std::size_t start_sample_ = 0;  // the clean start of the window being searched
    // 8 m at 5 cm: more than a wheelbase, so both axles start on straight road,
    // and more than a plateau's top or a hump's half.
    static constexpr std::size_t kStraightSamples = 160;
    static constexpr double kLevelM = 0.5e-3;  // a level window's largest departure
    static constexpr double kJoinM = 0.5;      // rough ranges this close are one rough road
    bool searching_ = false;
};

}  // namespace halftruck
