// The comfort speed limit of one road (spec section 11): SpeedLimitSweep decides
// which speed to try, a ComfortRun scores it. It works in bounded slices:
// run(max_steps) advances by at most that many model steps, so an ECU can call it
// in the background of its control loop, and the host to completion; the answer
// does not depend on the slice size.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/comfort_run.hpp"
#include "halftruck/speed_limit_sweep.hpp"

namespace halftruck {

struct LimitSearchConfig {
    SweepConfig sweep{};
    ComfortRunConfig run{};
    // What a run's start (the model set up at its speed) is charged, in model
    // steps of the allowance: an ECU bounds a tick's work by its budget only
    // if set-up counts too (0: free, the host's searches). The answer, runs
    // and steps do not depend on it; only how many go in a call.
    std::uint32_t run_start_steps = 0;
};

// The metric of a search whose runs measure ISO 2631-1 (IsoCapacity > 0); an
// empty base (no memory) where they do not.
template <std::size_t IsoCapacity>
struct LimitSearchMetric {
    MetricConfig judged_by{};
};
template <>
struct LimitSearchMetric<0> {};

// IsoCapacity > 0: runs that measure ISO 2631-1 and can be judged by its MTVV
// (start with a MetricConfig; ComfortRun).
template <typename S, std::size_t RmsCapacity, std::size_t IsoCapacity = 0>
class ComfortLimitSearch : private LimitSearchMetric<IsoCapacity> {
public:
    // Judged by the metric (IsoCapacity > 0 only).
    LimitStatus start(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
                      const LimitSearchConfig& config, const MetricConfig& metric) {
        static_assert(IsoCapacity > 0, "a search judged by ISO 2631-1 needs IsoCapacity > 0");
        this->judged_by = metric;
        return start(params, features, road, config, SpeedBand{});
    }

    LimitStatus start(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
                      const LimitSearchConfig& config) {
        return start(params, features, road, config, SpeedBand{});
    }

    // Only the band's grid speeds, and below them only as far as needed
    // (SpeedLimitSweep::start with a band).
    LimitStatus start(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
                      const LimitSearchConfig& config, const SpeedBand& band) {
        params_ = params;
        features_ = features;
        road_ = road;
        run_config_ = config.run;
        run_config_.stop_at_limit = true;  // an exceeding run has said all it can
        runs_ = 0;
        steps_ = 0;
        over_front_x_m_ = Position<S>(0);
        run_status_ = ComfortRunStatus::ok;
        start_charge_ = config.run_start_steps;
        start_pending_ = false;
        charged_ = 0;
        if (sweep_.start(config.sweep, band) == LimitStatus::running) start_run();
        return sweep_.status();
    }

    // Advances the search by at most max_steps model steps, a run's start
    // counted as run_start_steps of them (the next run starts in this call
    // only while the allowance has room for it and a step of it).
    LimitStatus run(std::uint64_t max_steps) {
        std::uint64_t budget = max_steps;
        while (sweep_.status() == LimitStatus::running && budget > 0) {
            if (start_pending_) {
                if (budget <= start_charge_ && budget < max_steps) break;  // the next call's first work
                const std::uint64_t charge = budget > start_charge_ ? start_charge_ : budget - 1;
                budget -= charge;
                charged_ += charge;
                start_pending_ = false;
                start_run();
                continue;
            }
            const std::uint64_t taken = run_.advance(budget);
            budget -= taken;
            steps_ += taken;
            if (!run_.finished()) continue;
            ++runs_;
            if (run_.exceeded()) over_front_x_m_ = run_.simulation().front_x_m();
            if (sweep_.report(run_.exceeded(), run_.peak_level()) == LimitStatus::running)
                start_pending_ = true;
        }
        return sweep_.status();
    }

    LimitStatus status() const { return sweep_.status(); }
    double limit_kmh() const { return sweep_.limit_kmh(); }
    double rcl_at_limit_db() const { return sweep_.rcl_at_limit_db(); }
    double first_over_kmh() const { return sweep_.first_over_kmh(); }
    double checked_from_kmh() const { return sweep_.checked_from_kmh(); }
    bool reached_top() const { return sweep_.reached_top(); }
    // Where the front axle was when the last run over the limit first went over
    // (once found or below range: the run at first_over_kmh). Tells a monitor
    // where on a long road the limit comes from.
    Position<S> over_front_x_m() const { return over_front_x_m_; }
    std::uint64_t runs() const { return runs_; }
    std::uint64_t steps() const { return steps_; }
    // The steps and what the runs' starts were charged: what run() spent of its allowances.
    std::uint64_t spent() const { return steps_ + charged_; }
    ComfortRunStatus run_status() const { return run_status_; }
    const ComfortRun<S, RmsCapacity, IsoCapacity>& current_run() const { return run_; }

private:
    void start_run() {
        if constexpr (IsoCapacity > 0)
            run_status_ =
                run_.start(params_, features_, road_, sweep_.next_speed_kmh(), run_config_, this->judged_by);
        else
            run_status_ = run_.start(params_, features_, road_, sweep_.next_speed_kmh(), run_config_);
        if (run_status_ != ComfortRunStatus::ok) sweep_.fail();
    }

    VehicleParams params_{};
    ModelFeatures features_{};
    RoadSource<S> road_ = RoadSource<S>::flat();
    ComfortRunConfig run_config_{};
    SpeedLimitSweep sweep_{};
    ComfortRun<S, RmsCapacity, IsoCapacity> run_{};
    ComfortRunStatus run_status_ = ComfortRunStatus::ok;
    std::uint64_t runs_ = 0;
    std::uint64_t steps_ = 0;
    std::uint64_t start_charge_ = 0;
    std::uint64_t charged_ = 0;
    bool start_pending_ = false;  // the sweep's next run, to start in the next allowance
    Position<S> over_front_x_m_ = Position<S>(0);
};

}  // namespace halftruck
