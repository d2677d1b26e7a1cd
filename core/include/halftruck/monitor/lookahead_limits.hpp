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

#include "halftruck/limit/comfort_limit_search.hpp"
#include "halftruck/monitor/monitor_calibration.hpp"
#include "halftruck/monitor/monitor_signals.hpp"
#include "halftruck/road/compact_route.hpp"
#include "halftruck/road/road_source.hpp"
#include "halftruck/road/route_grade.hpp"

namespace halftruck {

struct LimitAhead {
    LimitState state = LimitState::not_ready;
    bool known = false;      // at least one window in the range is searched
    double limit_kmh = 0.0;  // the lowest that applies there (the sweep's top if none)
    double from_m = 0.0;     // where it starts to apply
    bool below = false;      // the limit lies below limit_kmh: a band's lowest speed was over
};

// One window's result: its limit and where that limit applies.
// (The flags side by side: 64 bytes, not 72, each of the ring's 16.)
struct WindowLimit {
    LimitStatus status = LimitStatus::invalid;
    bool level = false;    // found level, not searched
    bool below = false;    // over_band: the limit lies below limit_kmh (the band's lowest, over)
    bool stale = false;    // in the ring, to be searched again (the speed left its band)
    bool exact = false;    // the spec's search, every sweep speed (or level): holds at any speed
    double start_m = 0.0;  // where its search started (the clean start)
    double limit_kmh = 0.0;
    double apply_from_m = 0.0;
    double apply_to_m = 0.0;
    std::uint64_t steps = 0;
    // The truck speeds the answer holds for (a band search's, see
    // LookaheadLimits::track_speed): all of them for the whole sweep.
    double valid_from_kmh = 0.0;
    double valid_to_kmh = kMaxSweepTopKmh;
};

template <typename T, std::size_t RmsCapacity, std::size_t WindowCapacity>
class LookaheadLimits {
    static_assert(WindowCapacity >= 3, "the ring holds the window under the truck, the next, and one ahead");

public:
    using P = Position<T>;

    // The route, params and calibration are caller-owned and must outlive this.
    // False when a window's search cannot start (see search_status()).
    [[gnu::cold]] bool initialize(const VehicleParams& params, const ModelFeatures& features,
                                  const CompactRoute& route, const MonitorCalibration& cal) {
        params_ = &params;
        features_ = features;
        route_ = &route;
        config_.sweep = cal.sweep;
        config_.run.dt_s = cal.search_dt_s;
        config_.run.tau_s = cal.rms_tau_s;
        config_.run.block_samples = search_block_samples(cal);
        config_.run.limit_db = cal.limit_db;
        config_.run_start_steps = cal.search_run_start_steps;
        config_.metric = MetricConfig{cal.metric, cal.limit_mps2};
        band_on_ = cal.search_speed_band;
        band_kmh_ = cal.search_band_kmh;
        band_accel_mps2_ = cal.search_accel_mps2;
        refine_units_ = static_cast<std::uint64_t>(cal.refine_steps_per_tick) * kScanSamplesPerStep;
        front_x_m_ = route.begin_m;
        warning_span_kmh_ = cal.warning_margin_kmh + cal.warning_hysteresis_kmh;
        speed_kmh_ = 0.0;
        speed_resets_ = 0;
        refinements_ = 0;
        completed_count_ = 0;
        wheelbase_m_ = params.wheelbase_m();
        feature_counts_ = threshold_256ths(route, cal.feature_threshold_m);
        level_counts_ = threshold_256ths(route, kLevelM);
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
        reseeds_ = 0;
        scanned_ = 0;
        job_ = Job{};
        worst_steps_ = worst_window_steps(params.wheelbase_m());
        // One trial start finds every set-up error before the first tick.
        const LimitStatus trial = search_.start(params, features, window_road(0), config_);
        return trial != LimitStatus::invalid;
    }

    // Drops the windows whose limits no longer reach rear_x_m, then works ahead
    // for at most max_steps model steps: the scans of the route (level windows,
    // clean starts, onsets) count kScanSamplesPerStep samples a step, the
    // searches their model steps. Returns the steps taken (never more than max_steps).
    // The nearest stale window is searched first, then new ones in route
    // order; with the speed band, the budget left over refines the ring's band
    // answers, nearest first, into the spec's (every sweep speed).
    std::uint64_t work(std::uint64_t max_steps, double rear_x_m) {
        follow(rear_x_m);
        completed_count_ = 0;
        std::uint64_t units = max_steps * kScanSamplesPerStep;
        const std::uint64_t given = units;
        tick_units_ = given;
        std::uint64_t refine_left = refine_units_;
        while (units >= kScanSamplesPerStep && completed_count_ < kCompletedCapacity) {
            bool refine = false;
            const std::size_t k = window_to_search(refine);
            if (k == windows_) break;
            // A nearer window went stale while a farther one was being searched
            // (or the truck passed the one being searched): the nearer first.
            if (job_.phase == Phase::idle || job_.k != k || job_.refine != refine)
                job_ = begin_job(k, refine);
            WindowLimit done;
            const std::uint64_t scanned_before = job_.scanned;
            // Refinement takes at most its own share of the tick.
            std::uint64_t allowed = refine && refine_left < units ? refine_left : units;
            if (allowed < kScanSamplesPerStep) break;
            const std::uint64_t before = allowed;
            const bool finished = advance(job_, allowed, config_, search_, done);
            units -= before - allowed;
            if (refine) refine_left -= before - allowed;
            scanned_ += job_.scanned - scanned_before;
            if (!finished) break;
            ring_[k % WindowCapacity] = done;
            job_.phase = Phase::idle;
            if (k == next_) ++next_;
            ++searched_;
            if (refine) ++refinements_;
            completed_[completed_count_++] = k;
        }
        const std::uint64_t used = given - units;
        return (used + kScanSamplesPerStep - 1) / kScanSamplesPerStep;
    }

    // The truck's speed, before work() and query() each tick (a band search
    // asks about the speeds around it). A window in the ring whose answer does
    // not hold at this speed goes stale: not known until searched again, which
    // work() does first. O(WindowCapacity).
    void track_speed(double speed_kmh, double front_x_m) {
        speed_kmh_ = is_finite(speed_kmh) && speed_kmh > 0.0 ? speed_kmh : 0.0;
        if (is_finite(front_x_m)) front_x_m_ = front_x_m;
        if (!band_on_) return;
        for (std::size_t k = oldest_; k < next_; ++k) {
            Slot& slot = ring_[k % WindowCapacity];
            if (slot.stale || holds(slot, speed_kmh_)) continue;
            slot.stale = true;
            ++speed_resets_;
        }
        // The window being searched, on a band the truck has left: start it again.
        if (job_.phase != Phase::idle && !job_.refine && !covers(job_.band, speed_kmh_)) {
            job_.phase = Phase::idle;
            ++speed_resets_;
        }
    }

    // The band of sweep speeds a window searched at speed v asks about, the
    // window's end ahead_m ahead of the front axle: from v - band to the speed
    // reached there at the band's acceleration (sqrt(v^2 + 2 a d)), at least
    // v + band, plus the warning's margin and hysteresis; SpeedLimitSweep takes
    // the grid speeds at and beyond both ends. The whole sweep when the band is off.
    SpeedBand band_at(double speed_kmh, double ahead_m) const {
        if (!band_on_) return SpeedBand{};
        const double v_mps = speed_kmh / 3.6;
        const double reach_kmh =
            ahead_m > 0.0 ? 3.6 * ScalarTraits<double>::sqrt(v_mps * v_mps + 2.0 * band_accel_mps2_ * ahead_m)
                          : speed_kmh;
        const double top = reach_kmh > speed_kmh + band_kmh_ ? reach_kmh : speed_kmh + band_kmh_;
        return {speed_kmh - band_kmh_, top + warning_span_kmh_};
    }

    // Empties the ring: the next work() starts again where the truck is (after
    // ticks served by a comfort-limit map). O(1).
    void restart() {
        oldest_ = next_ = 0;
        job_.phase = Phase::idle;
    }

    // Re-seeds the ring where the truck is when the odometer jumped: back past
    // the windows it dropped (they are searched again: not_ready till then), or
    // forward past the ring. O(1), plus at most WindowCapacity drops.
    void follow(double rear_x_m) {
        const std::size_t need = first_window_reaching(rear_x_m);
        if (need < oldest_ || need > next_) {
            oldest_ = next_ = need;
            job_.phase = Phase::idle;
            ++reseeds_;
        }
        while (oldest_ < next_ && window_to_m(oldest_) < rear_x_m &&
               ring_[oldest_ % WindowCapacity].apply_to_m < rear_x_m)
            ++oldest_;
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
        // A window the truck needs that is not in the ring (an odometer jump the
        // search has not followed yet) is not known: never "comfortable".
        if (oldest_ == next_ && next_ < windows_ && first_window_reaching(from_m) < oldest_) {
            a.state = LimitState::not_ready;
            return a;
        }
        for (std::size_t k = oldest_; k < windows_ && window_from_m(k) <= to_m; ++k) {
            if (k >= next_ || ring_[k % WindowCapacity].stale) {
                if (window_to_m(k) < from_m) continue;
                a.state = LimitState::not_ready;
                return a;
            }
            const Slot& slot = ring_[k % WindowCapacity];
            // A limit counts until the end of where it applies, which may lie past
            // the window's end (the run-out where the run went over).
            if (window_to_m(k) < from_m && slot.apply_to_m < from_m) continue;
            a.known = true;
            if (slot.apply_to_m < from_m || slot.apply_from_m > to_m) continue;
            take(a, slot);
            if (!slot.level && slot.apply_to_m > reach_m) reach_m = slot.apply_to_m;
        }
        // The rough road's continuation beyond the range: the searched windows
        // whose rough road joins it (overlapping windows' ranges overlap where the
        // road stays rough), until a level window or a gap.
        for (std::size_t k = oldest_; reach_m > to_m - kJoinM && k < next_; ++k) {
            const Slot& slot = ring_[k % WindowCapacity];
            if (slot.stale) {  // part of the rough road, not known at this speed
                if (window_from_m(k) > reach_m + kJoinM) break;
                a.state = LimitState::not_ready;
                return a;
            }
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
    // The most a window comfortable at the speeds around speed_kmh can take,
    // searched at that speed: the band's grid speeds, every one a whole run.
    // (One the truck must slow for is bisected, below the band if need be:
    // a warning costs more.) The whole sweep's worst when the band is off.
    std::uint64_t worst_steps_at(double speed_kmh) const {
        if (!band_on_) return worst_steps_;
        return worst_band_steps(wheelbase_m_, band_at(speed_kmh, 0.0), false);
    }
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
    // The windows the last work() finished, in order (for logs: a re-searched
    // or refined window is not the last new one); at most kCompletedCapacity.
    std::size_t windows_completed() const { return completed_count_; }
    std::size_t completed_window(std::size_t i) const { return completed_[i]; }
    // Route samples scanned by work() so far (level checks, clean starts, onsets).
    std::uint64_t samples_scanned() const { return scanned_; }
    // How often the ring was re-seeded after an odometer jump.
    std::size_t reseeds() const { return reseeds_; }
    // How often a window was searched again because the truck's speed left
    // the band it was searched for.
    std::size_t speed_resets() const { return speed_resets_; }
    // Band answers made exact by the spec's search in the budget left over.
    std::size_t refinements() const { return refinements_; }
    // Whether window k's answer (in the ring) is the spec's, every sweep speed.
    bool window_exact(std::size_t k) const { return ring_[k % WindowCapacity].exact; }
    // Route samples a scan may check for the cost of one model step: a sample
    // is a few integer operations, a model step over a thousand instructions.
    static constexpr std::uint64_t kScanSamplesPerStep = 16;

    // The first window whose end reaches x (window_count() if none does). O(1).
    std::size_t first_window_reaching(double x_m) const {
        if (window_to_m(windows_ - 1) < x_m) return windows_;
        const double u = (x_m - route_->begin_m) / route_->spacing_m - static_cast<double>(length_samples_);
        std::size_t k = 0;
        if (u > 0.0) {
            const double q = u / static_cast<double>(hop_samples_);
            k = q >= static_cast<double>(windows_) ? windows_ - 1 : static_cast<std::size_t>(q);
        }
        // The division may land one off: two bounded nudges.
        if (k > 0 && window_to_m(k - 1) >= x_m) --k;
        if (k + 1 < windows_ && window_to_m(k) < x_m) ++k;
        return k;
    }
    std::size_t oldest_window() const { return oldest_; }
    // The calibration's search: its sweep, step (search_dt_s), ring block and
    // metric, as work() runs each window.
    const LimitSearchConfig& search_config() const { return config_; }
    // The search's Wk coefficients (the calibration's metric iso2631: designed
    // by initialize() for the search's step; not ready otherwise).
    const WeightingCoefficients<T>& weighting() const { return search_.weighting(); }

    // Window k searched alone, to its end, with the given search and config
    // (the calibration's, or the spec's full sweep): as work() does, but for any
    // window and without touching the ring. Const: threads may share this
    // object, each with a search of its own (the host's map builder). The search
    // is a ComfortLimitSearch or anything with its start, run and results (the
    // host's search in SIMD lanes, host-sim/src/lanes/lane_limit_search.hpp).
    template <typename Search>
    WindowLimit search_alone(std::size_t k, const LimitSearchConfig& config, Search& search) const {
        WindowLimit w;
        if (k >= windows_) return w;
        Job job = begin_job(k);
        job.band = SpeedBand{};  // the spec's search: every sweep speed
        for (int slice = 0; slice < 100000; ++slice) {
            std::uint64_t units = std::uint64_t{1000000} * kScanSamplesPerStep;
            if (advance(job, units, config, search, w)) break;
        }
        return w;
    }

    // The road the search of window k runs: from its clean start.
    RoadSource<T> window_road(std::size_t k) const {
        const std::size_t first =
            k == job_.k && job_.phase == Phase::searching ? job_.first : k * hop_samples_;
        return RoadSource<T>::route(route_, P(sample_m(first)), P(window_to_m(k)));
    }

private:
    using Slot = WindowLimit;

    // Window k's result, from the search that ran it from sample `first`.
    template <typename Search>
    WindowLimit result_of(std::size_t k, std::size_t first, std::size_t onset, bool clean, LimitStatus s,
                          const Search& search) const {
        WindowLimit slot;
        slot.status = s;
        slot.level = false;
        slot.steps = search.steps();
        slot.limit_kmh = search.limit_kmh();
        slot.start_m = sample_m(first);
        slot.apply_from_m = slot.start_m;
        slot.apply_to_m = window_to_m(k);
        if (s == LimitStatus::found || s == LimitStatus::below_range || s == LimitStatus::over_band) {
            const double over_m = static_cast<double>(search.over_front_x_m());
            slot.apply_from_m = sample_m(onset);
            slot.apply_to_m = over_m;
            // Rough from a start that could not be cleaned: the window stands for its core.
            if (!clean && onset == first && slot.apply_to_m < core_to_m(k)) slot.apply_to_m = core_to_m(k);
        } else if (s == LimitStatus::invalid) {
            slot.limit_kmh = 0.0;  // a search that could not run never says "comfortable"
        }
        // The answer holds down to the lowest speed tried (below it a resonance
        // may hide) and, when the band ended comfortable below the sweep's top,
        // up to where the warning would start to read that top as a limit.
        slot.below = s == LimitStatus::over_band;
        if (s == LimitStatus::found || s == LimitStatus::above_range || s == LimitStatus::over_band) {
            const double from = search.checked_from_kmh();
            slot.valid_from_kmh = from > config_.sweep.v_lo_kmh ? from : 0.0;
            if (!search.reached_top()) slot.valid_to_kmh = slot.limit_kmh - warning_span_kmh_;
        }
        // Every grid speed's answer (a band that reached both ends, or no band).
        slot.exact = slot.valid_from_kmh == 0.0 && slot.valid_to_kmh == kMaxSweepTopKmh;
        return slot;
    }

    // One window's work, resumable: is it level (every sample within kLevelM of
    // its chord)? if not, where is a clean start (straight road for 8 m before
    // it, found by moving back up to window_start_search_m)? the search from
    // there; then the onset of its feature (where its road first leaves the
    // line of its run-up grade by the feature threshold), up to x_over. Each
    // scanned sample costs one unit; a model step kScanSamplesPerStep units.
    enum class Phase : std::uint8_t { idle, level_scan, start_scan, searching, onset_scan };
    struct Job {
        Phase phase = Phase::idle;
        std::size_t k = 0;
        std::size_t first = 0;     // the search's start (the clean start, once found)
        std::size_t last = 0;      // the window's last sample
        std::size_t back = 0;      // start scan: the candidate is nominal - back
        std::size_t cursor = 0;    // the sample being scanned
        std::size_t scan_end = 0;  // the scan's last sample
        RouteChord line{};         // the line being departed from
        SpeedBand band{};          // the sweep speeds its search asks about
        bool refine = false;       // the spec's search of a window the band searched
        LimitStatus status = LimitStatus::invalid;
        std::uint64_t scanned = 0;  // samples scanned so far
        bool clean = false;         // its start has 8 m of straight run-up before it
    };

    Job begin_job(std::size_t k, bool refine = false) const {
        Job j;
        j.phase = Phase::level_scan;
        j.k = k;
        j.first = k * hop_samples_;
        j.last = window_end_sample(k);
        j.line = chord_between(*route_, j.first, j.last);
        j.cursor = j.first + 1;
        j.scan_end = j.last;
        j.refine = refine;
        j.band = refine ? SpeedBand{} : band_at(speed_kmh_, window_to_m(k) - front_x_m_);
        return j;
    }

    // Scans job's samples up to its scan_end while units last, for the first
    // that departs from its line by more than threshold. 1: found (cursor on
    // it), 0: none up to the end, -1: out of units.
    int scan(Job& j, std::uint64_t& units, std::int64_t threshold_counts) const {
        for (; j.cursor < j.scan_end; ++j.cursor) {
            if (units == 0) return -1;
            --units;
            ++j.scanned;
            if (j.line.departs(*route_, j.cursor, threshold_counts)) return 1;
        }
        return 0;
    }

    // The next candidate of a clean start: straight for 8 m before it.
    void begin_candidate(Job& j) const {
        const std::size_t nominal = j.k * hop_samples_;
        const std::size_t i = nominal - j.back;
        j.first = i;
        j.line = chord_between(*route_, i >= kRunUpSamples ? i - kRunUpSamples : 0, i);
        j.cursor = i >= kRunUpSamples ? i - kRunUpSamples + 1 : i;  // the route's beginning is a clean start
        j.scan_end = i;
    }

    // Advances the job; true once the window's result is in `out`.
    template <typename Search>
    bool advance(Job& j, std::uint64_t& units, const LimitSearchConfig& config, Search& search,
                 WindowLimit& out) const {
        for (int phase_changes = 0; phase_changes < 8 && units > 0;) {
            switch (j.phase) {
                case Phase::idle:
                    return false;
                case Phase::level_scan: {
                    const int r = scan(j, units, level_counts_);
                    if (r < 0) return false;
                    if (r == 0) {
                        store_level(out, j.k);
                        out.limit_kmh = config.sweep.v_hi_kmh;
                        return true;
                    }
                    j.phase = Phase::start_scan;
                    j.back = 0;
                    begin_candidate(j);
                    ++phase_changes;
                    break;
                }
                case Phase::start_scan: {
                    const int r = scan(j, units, feature_counts_);
                    if (r < 0) return false;
                    if (r == 1) {  // not straight: one sample further back, if allowed
                        const std::size_t nominal = j.k * hop_samples_;
                        if (j.back < start_search_samples_ && j.back < nominal) {
                            ++j.back;
                            begin_candidate(j);
                            break;
                        }
                        j.first = nominal;  // no clean start near: the nominal one
                    } else {
                        // 8 m of straight run-up checked (the route's first 8 m cannot be).
                        j.clean = j.first >= kRunUpSamples;
                    }
                    // The first run's start is charged as the search's others are
                    // (LimitSearchConfig::run_start_steps): in a later tick when this
                    // one has no room for it, after work, and a step.
                    const std::uint64_t charge = config.run_start_steps * kScanSamplesPerStep;
                    if (charge > 0 && units <= charge && units < tick_units_) return false;
                    units -= units > charge ? charge : units - 1;
                    const RoadSource<T> road =
                        RoadSource<T>::route(route_, P(sample_m(j.first)), P(window_to_m(j.k)));
                    search.start(*params_, features_, road, config, j.band);
                    j.phase = Phase::searching;
                    ++phase_changes;
                    break;
                }
                case Phase::searching: {
                    const std::uint64_t steps = units / kScanSamplesPerStep;
                    if (steps == 0) return false;
                    const std::uint64_t before = search.spent();
                    j.status = search.run(steps);
                    units -= (search.spent() - before) * kScanSamplesPerStep;
                    if (j.status == LimitStatus::running) return false;
                    if (j.status != LimitStatus::found && j.status != LimitStatus::below_range &&
                        j.status != LimitStatus::over_band) {
                        out = result_of(j.k, j.first, j.first, j.clean, j.status, search);
                        return true;
                    }
                    // The onset: from the start, along its run-up grade, up to x_over.
                    const double over_m = static_cast<double>(search.over_front_x_m());
                    const double u = (over_m - route_->begin_m) / route_->spacing_m;
                    j.scan_end = j.last + 1;  // exclusive: up to the window's last sample, or x_over's
                    if (u >= static_cast<double>(j.first) && u < static_cast<double>(j.last))
                        j.scan_end = static_cast<std::size_t>(u) + 2;
                    j.line = run_up_chord(*route_, j.first).through(j.first, *route_);
                    j.cursor = j.first + 1;
                    j.phase = Phase::onset_scan;
                    ++phase_changes;
                    break;
                }
                case Phase::onset_scan: {
                    const int r = scan(j, units, feature_counts_);
                    if (r < 0) return false;
                    const std::size_t onset = r == 1 ? j.cursor - 1 : j.first;
                    out = result_of(j.k, j.first, onset, j.clean, j.status, search);
                    return true;
                }
            }
        }
        return false;
    }

    // The window work() searches next: the nearest stale one in the ring, else
    // the next new one if the ring has room; windows_ when none. O(WindowCapacity).
    // Then, with refine set, the nearest band answer to make exact.
    std::size_t window_to_search(bool& refine) const {
        refine = false;
        for (std::size_t k = oldest_; k < next_; ++k)
            if (ring_[k % WindowCapacity].stale) return k;
        if (next_ < windows_ && next_ - oldest_ < WindowCapacity) return next_;
        for (std::size_t k = oldest_; k < next_; ++k)
            if (!ring_[k % WindowCapacity].exact) {
                refine = true;
                return k;
            }
        return windows_;
    }

    static bool holds(const Slot& slot, double speed_kmh) {
        return !(speed_kmh < slot.valid_from_kmh) && !(speed_kmh > slot.valid_to_kmh);
    }
    // Whether a band's answer can hold at this speed.
    bool covers(const SpeedBand& b, double speed_kmh) const {
        return !(speed_kmh < b.from_kmh) && !(speed_kmh > b.to_kmh - warning_span_kmh_);
    }

    static void take(LimitAhead& a, const Slot& slot) {
        if (slot.limit_kmh < a.limit_kmh || (slot.limit_kmh == a.limit_kmh && slot.below)) {
            a.limit_kmh = slot.limit_kmh;
            a.from_m = slot.apply_from_m;
            a.below = slot.below;
        }
    }

    void store_level(Slot& slot, std::size_t k) const {
        slot = WindowLimit{};
        slot.status = LimitStatus::above_range;
        slot.level = true;
        slot.exact = true;  // level at every speed
        slot.steps = 0;
        slot.limit_kmh = config_.sweep.v_hi_kmh;
        slot.start_m = window_from_m(k);
        slot.apply_from_m = slot.start_m;
        slot.apply_to_m = window_to_m(k);
    }

    static std::size_t rounded_samples(double n) {
        if (!(n >= 1.0)) return 1;
        if (n > 1e9) return 1000000000;
        return static_cast<std::size_t>(n + 0.5);  // NOLINT(bugprone-incorrect-roundings): in [1, 1e9]
    }
    double sample_m(std::size_t i) const {
        return route_->begin_m + route_->spacing_m * static_cast<double>(i);
    }
    std::size_t window_end_sample(std::size_t k) const {
        const std::size_t end = k * hop_samples_ + length_samples_;
        return end < route_->count - 1 ? end : route_->count - 1;
    }

    std::uint64_t worst_window_steps(double wheelbase_m) const {
        return worst_band_steps(wheelbase_m, SpeedBand{}, true);
    }

    // Every grid speed of the band comfortable (and with bisect, a bisection
    // at its lowest on top): O(sweep speeds).
    std::uint64_t worst_band_steps(double wheelbase_m, const SpeedBand& band, bool bisect) const {
        const SweepConfig& s = config_.sweep;
        const double length_m = static_cast<double>(length_samples_) * route_->spacing_m + wheelbase_m;
        const auto run = [&](double kmh) {
            return run_steps(length_m / (kmh / 3.6) + kRunTailS, config_.run.dt_s) + 1.0;
        };
        double total = 0.0;
        double lowest = s.v_hi_kmh;
        const double sweeps = (s.v_hi_kmh - s.v_lo_kmh) / s.sweep_step_kmh;
        // NOLINTNEXTLINE(cert-flp30-c): i holds whole numbers, exact in double.
        for (double i = 0.0; i <= sweeps + 1e-9; i += 1.0) {
            const double v = s.v_lo_kmh + i * s.sweep_step_kmh;
            // The grid speeds the band's search tries: those inside it and one beyond each end.
            if (v < band.from_kmh - s.sweep_step_kmh + 1e-9 || v > band.to_kmh + s.sweep_step_kmh - 1e-9)
                continue;
            if (v < lowest) lowest = v;
            total += run(v);
        }
        if (bisect)
            // NOLINTNEXTLINE(cert-flp30-c): halving is exact, as the bisection's own.
            for (double gap = s.sweep_step_kmh; gap > s.resolution_kmh; gap *= 0.5) total += run(lowest);
        // The scans: the level check and the onset over the window, the clean
        // start's candidates over their run-ups.
        const double scanned =
            2.0 * static_cast<double>(length_samples_) +
            static_cast<double>(start_search_samples_ + 1) * static_cast<double>(kRunUpSamples);
        total += scanned / static_cast<double>(kScanSamplesPerStep);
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
    std::size_t next_ = 0;    // the first window not yet searched
    std::size_t searched_ = 0;
    std::uint64_t worst_steps_ = 0;
    double wheelbase_m_ = 0.0;
    std::int64_t feature_counts_ = 0;  // the feature threshold, 1/256 counts
    std::int64_t level_counts_ = 0;    // kLevelM, 1/256 counts
    std::size_t start_search_samples_ = 0;
    Job job_{};  // the window being worked on (next_, or a stale one before it)
    std::size_t reseeds_ = 0;
    std::uint64_t scanned_ = 0;
    bool band_on_ = false;            // a band search (MonitorCalibration::search_speed_band)
    double band_kmh_ = 0.0;           // its reach below and above the truck's speed
    double warning_span_kmh_ = 0.0;   // the warning's margin plus hysteresis
    double speed_kmh_ = 0.0;          // the truck's, at the last track_speed()
    double front_x_m_ = 0.0;          // and its front axle's position
    double band_accel_mps2_ = 0.0;    // the acceleration a band plans for
    std::uint64_t refine_units_ = 0;  // refinement's share of a tick, scan units
    std::uint64_t tick_units_ = 0;    // this tick's allowance, scan units (work())
    std::size_t speed_resets_ = 0;
    // A work() finishes at most this many windows (level ones are quick): the rest next tick.
    static constexpr std::size_t kCompletedCapacity = 8;
    std::size_t refinements_ = 0;
    std::size_t completed_[kCompletedCapacity] = {};
    std::size_t completed_count_ = 0;
    static constexpr double kLevelM = 0.5e-3;  // a level window's largest departure
    static constexpr double kJoinM = 0.5;      // rough ranges this close are one rough road
};

}  // namespace halftruck
