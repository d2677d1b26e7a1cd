// The comfort speed limit of one road (spec section 11): SpeedLimitSweep decides
// which speed to try, a ComfortRun scores it. It works in bounded slices:
// run(max_steps) advances by at most that many model steps, so an ECU can call it
// in the background of its control loop, and the host to completion; the answer
// does not depend on the slice size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "halftruck/comfort/comfort_run.hpp"
#include "halftruck/limit/speed_limit_sweep.hpp"

namespace halftruck {

struct LimitSearchConfig {
    SweepConfig sweep{};
    ComfortRunConfig run{};
    // What a run's start (the model set up at its speed) is charged, in model
    // steps of the allowance: an ECU bounds a tick's work by its budget only
    // if set-up counts too (0: free, the host's searches). The answer, runs
    // and steps do not depend on it; only how many go in a call.
    std::uint32_t run_start_steps = 0;
    // What each run is judged by: the RCL against run.limit_db, or the MTVV
    // against metric.limit_mps2 (comfort_run.hpp).
    MetricConfig metric{};
};

// A search whose runs do not measure ISO 2631-1 (IsoCapacity 0) judges by the
// MTVV through a weighted ring (ComfortRun::start_weighted), with Wk designed
// here for the runs' step: once per step, not per run (a design is four
// tangents). An empty base where the runs have the measures.
template <typename S, std::size_t IsoCapacity>
struct LimitSearchWeighting {};
template <typename S>
struct LimitSearchWeighting<S, 0> {
    WeightingCoefficients<S> wk{};
};

// IsoCapacity > 0: runs that measure ISO 2631-1 beside the RCL (ComfortRun);
// either kind can be judged by the MTVV (LimitSearchConfig::metric).
// The vehicle's parameters are kept by address: they must outlive the search.
template <typename S, std::size_t RmsCapacity, std::size_t IsoCapacity = 0>
class ComfortLimitSearch : private LimitSearchWeighting<S, IsoCapacity> {
public:
    // Judged by the metric given (over the config's).
    LimitStatus start(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
                      const LimitSearchConfig& config, const MetricConfig& metric) {
        LimitSearchConfig judged = config;
        judged.metric = metric;
        return start(params, features, road, judged, SpeedBand{});
    }

    LimitStatus start(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
                      const LimitSearchConfig& config) {
        return start(params, features, road, config, SpeedBand{});
    }

    // Only the band's grid speeds, and below them only as far as needed
    // (SpeedLimitSweep::start with a band).
    LimitStatus start(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
                      const LimitSearchConfig& config, const SpeedBand& band) {
        params_ = &params;
        features_ = features;
        road_ = road;
        run_config_ = config.run;
        run_config_.stop_at_limit = true;  // an exceeding run has said all it can
        judged_by_ = config.metric;
        runs_ = 0;
        steps_ = 0;
        over_front_x_m_ = Position<S>(0);
        run_status_ = ComfortRunStatus::ok;
        start_charge_ = config.run_start_steps;
        start_pending_ = false;
        charged_ = 0;
        if constexpr (IsoCapacity == 0)
            if (judged_by_.metric == ComfortMetric::iso2631 && !(this->wk.dt_s() == run_config_.dt_s))
                this->wk.design(kWeightingWk, run_config_.dt_s);  // not ready: the first run refuses
        if (sweep_.start(config.sweep, band) == LimitStatus::running) start_run();
        return sweep_.status();
    }
    // The parameters are kept by address: a temporary would dangle.
    LimitStatus start(const VehicleParams&&, const ModelFeatures&, const RoadSource<S>&,
                      const LimitSearchConfig&, const MetricConfig&) = delete;
    LimitStatus start(const VehicleParams&&, const ModelFeatures&, const RoadSource<S>&,
                      const LimitSearchConfig&) = delete;
    LimitStatus start(const VehicleParams&&, const ModelFeatures&, const RoadSource<S>&,
                      const LimitSearchConfig&, const SpeedBand&) = delete;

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
    // The peak level of the run at the limit, in the metric's unit (dB, or the MTVV in m/s^2).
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
    const MetricConfig& metric() const { return judged_by_; }
    // The Wk coefficients the weighted runs use (IsoCapacity 0; designed at the
    // first start judged by the MTVV, ready() false before): the monitor's
    // twin and accelerometer filters share them.
    template <std::size_t I = IsoCapacity, typename = typename std::enable_if<I == 0>::type>
    const WeightingCoefficients<S>& weighting() const {
        return this->wk;
    }

private:
    void start_run() {
        const double speed_kmh = sweep_.next_speed_kmh();
        if constexpr (IsoCapacity > 0)
            run_status_ = run_.start(*params_, features_, road_, speed_kmh, run_config_, judged_by_);
        else if (judged_by_.metric == ComfortMetric::iso2631)
            run_status_ = run_.start_weighted(*params_, features_, road_, speed_kmh, run_config_, this->wk,
                                              judged_by_.limit_mps2);
        else
            run_status_ = run_.start(*params_, features_, road_, speed_kmh, run_config_);
        if (run_status_ != ComfortRunStatus::ok) sweep_.fail();
    }

    const VehicleParams* params_ = nullptr;
    MetricConfig judged_by_{};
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
