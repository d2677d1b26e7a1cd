// One constant-speed run scored for comfort: the model, stepped in bounded
// slices, feeds the running RMS; the run keeps its peak and overall levels and
// can stop as soon as the comfort limit is exceeded (all a limit search needs).
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/comfort/comfort_metric.hpp"
#include "halftruck/comfort/ride_comfort.hpp"
#include "halftruck/comfort/running_rms.hpp"
#include "halftruck/comfort/whole_body_vibration.hpp"
#include "halftruck/model/ride_simulation.hpp"
#include "halftruck/model/run_length.hpp"
#include "halftruck/scalar/run_sum.hpp"

namespace halftruck {

struct ComfortRunConfig {
    double dt_s = 0.001;
    double tau_s = 1.0;             // running-RMS window (ISO 2631-1's 1 s)
    std::size_t block_samples = 1;  // > 1: feed the window block mean squares
    double limit_db = kComfortLimitDb;
    bool stop_at_limit = false;  // end the run at the first sample over the limit
    double duration_s = -1.0;    // negative: the spec's default for the road
};

enum class ComfortRunStatus {
    ok,
    invalid_setup,       // see sim_setup
    window_not_fitting,  // tau / (dt * block) is below 1 or above the capacity
    never_ends,          // speed 0 over a road with an end, and no duration
    too_long,            // more than kMaxRunSteps steps
    no_iso2631,          // the iso2631 metric asked of a run that cannot weight (see iso_status)
};

// The ISO 2631-1 measures of a run and its metric, where its IsoCapacity (the
// window of their running RMS) is not zero; an empty base, no memory and no code,
// where it is (the ECU's look-ahead).
template <typename S, std::size_t IsoCapacity>
struct ComfortRunIso {
    static constexpr bool kEnabled = true;
    WholeBodyVibration<S, IsoCapacity> measures{};
    WeightingStatus weighting_status = WeightingStatus::bad_parameters;
    MetricConfig judged_by{};
    typename Quantities<S>::square mtvv_limit_sum = lit<typename Quantities<S>::square>(0.0);
};
// Without the measures a run can still be judged by the MTVV (the ECU's
// look-ahead, the map's window searches): its one ring, the RCL's, is then fed
// the Wk-weighted acceleration through a filter history of its own and a set
// of coefficients the caller keeps (start_weighted). The window's sums, its
// peak and the first sample over are those of the measures' ring of a run
// with IsoCapacity > 0 to the bit: the same filter, the same ring, the same
// comparison.
template <typename S>
struct ComfortRunIso<S, 0> {
    static constexpr bool kEnabled = false;
    WeightingHistory<S> wk_history{};
    const WeightingCoefficients<S>* weighted_by = nullptr;  // non-null: the ring holds Wk(acc)
};

inline constexpr double kMaxRunSteps = 2e9;  // a bound on one run's work

// With IsoCapacity > 0 every run also measures ISO 2631-1's weighted
// acceleration (whole_body_vibration.hpp) beside the RCL, with the same window
// and blocks, and can be judged by its MTVV (start with a MetricConfig).
template <typename S, std::size_t RmsCapacity, std::size_t IsoCapacity = 0>
class ComfortRun : private ComfortRunIso<S, IsoCapacity> {
    using Iso = ComfortRunIso<S, IsoCapacity>;

public:
    using G = typename Quantities<S>::accel;
    using Sq = typename Quantities<S>::square;

    // Judged by the metric (IsoCapacity > 0 only).
    ComfortRunStatus start(const VehicleParams& params, const ModelFeatures& features,
                           const RoadSource<S>& road, double speed_kmh, const ComfortRunConfig& config,
                           const MetricConfig& metric) {
        static_assert(Iso::kEnabled, "a run judged by ISO 2631-1 needs IsoCapacity > 0");
        const bool iso = metric.metric == ComfortMetric::iso2631;
        if (iso && (!is_finite(metric.limit_mps2) || !(metric.limit_mps2 > 0.0))) {
            finished_ = true;
            return ComfortRunStatus::no_iso2631;
        }
        // start() judges its first sample (t = 0) already: against this limit,
        // set there once the window is known (not the last run's, nor none:
        // a float run's first sample is rarely exactly 0).
        this->judged_by = metric;
        const ComfortRunStatus status = start(params, features, road, speed_kmh, config);
        if (status != ComfortRunStatus::ok) return status;
        if (iso && this->weighting_status != WeightingStatus::ok) {
            finished_ = true;
            return ComfortRunStatus::no_iso2631;
        }
        return status;
    }

    // Judged by the MTVV against limit_mps2 without the measures (IsoCapacity
    // 0 only): the ring is fed the acceleration weighted by wk, designed for
    // config.dt_s, which must outlive the run. The levels (peak_rcl_db(),
    // running_rcl_db()) are then of the weighted acceleration; peak_level()
    // is the MTVV.
    ComfortRunStatus start_weighted(const VehicleParams& params, const ModelFeatures& features,
                                    const RoadSource<S>& road, double speed_kmh,
                                    const ComfortRunConfig& config, const WeightingCoefficients<S>& wk,
                                    double limit_mps2) {
        static_assert(!Iso::kEnabled, "a run with the measures is judged through its MetricConfig");
        this->weighted_by = nullptr;
        const ComfortRunStatus status = start(params, features, road, speed_kmh, config);
        if (status != ComfortRunStatus::ok) return status;
        if (!wk.ready() || !(wk.dt_s() == config.dt_s) || !is_finite(limit_mps2) || !(limit_mps2 > 0.0)) {
            finished_ = true;
            return ComfortRunStatus::no_iso2631;
        }
        this->weighted_by = &wk;
        this->wk_history.reset();
        limit_sum_ = lit<Sq>(limit_mps2 * limit_mps2 * window());
        // The first sample again, weighted (start() took it unweighted).
        rms_.reset();
        peak_sum_ = lit<Sq>(0.0);
        overall_sum_ = RunSum<Sq>{};
        samples_ = 0;
        exceeded_ = false;
        take_sample();
        return status;
    }

    // Judged by the RCL (and with IsoCapacity > 0 by the metric last given).
    ComfortRunStatus start(const VehicleParams& params, const ModelFeatures& features,
                           const RoadSource<S>& road, double speed_kmh, const ComfortRunConfig& config) {
        if constexpr (!Iso::kEnabled) this->weighted_by = nullptr;
        finished_ = true;
        exceeded_ = false;
        const double speed_mps = speed_kmh / 3.6;
        const double start_m = default_start_m(road);
        sim_setup_ = sim_.initialize(params, features, road, speed_mps, config.dt_s, start_m);
        if (!sim_setup_.ok()) return ComfortRunStatus::invalid_setup;
        const double entries = config.tau_s / (config.dt_s * static_cast<double>(config.block_samples));
        if (!is_finite(entries) || config.block_samples < 1 || !(entries >= 0.5) ||
            !(entries < static_cast<double>(RmsCapacity) + 0.5))
            return ComfortRunStatus::window_not_fitting;
        // NOLINTNEXTLINE(bugprone-incorrect-roundings): at least 0.5 and below the capacity (above).
        rms_.initialize(static_cast<std::size_t>(entries + 0.5), config.block_samples);
        if constexpr (Iso::kEnabled) {
            const std::size_t window_entries = rms_.window_entries();
            this->weighting_status = window_entries <= IsoCapacity
                                         ? this->measures.initialize(kWeightingWk, config.dt_s,
                                                                     window_entries, config.block_samples)
                                         : WeightingStatus::bad_step;
            if (this->judged_by.metric == ComfortMetric::iso2631 &&
                this->weighting_status != WeightingStatus::ok)
                return ComfortRunStatus::no_iso2631;
            this->mtvv_limit_sum = lit<Sq>(this->judged_by.limit_mps2 * this->judged_by.limit_mps2 *
                                           static_cast<double>(window_entries));
        }
        double duration = config.duration_s;
        if (!(duration > 0.0)) {
            duration = default_duration_s(road, params.wheelbase_m(), speed_mps, start_m);
            if (duration < 0.0) return ComfortRunStatus::never_ends;
        }
        const double ratio = duration / config.dt_s;
        if (!is_finite(ratio) || ratio > kMaxRunSteps) return ComfortRunStatus::too_long;
        total_steps_ = static_cast<std::uint64_t>(run_steps(duration, config.dt_s));
        // The limit's mean square once per limit (a pow: 7 800 instructions on an ECU).
        if (!(config.limit_db == limit_db_)) {
            limit_db_ = config.limit_db;
            limit_mean_square_ = mean_square_at_db(config.limit_db);
        }
        limit_sum_ = lit<Sq>(limit_mean_square_ * static_cast<double>(rms_.window_entries()));
        stop_at_limit_ = config.stop_at_limit;
        peak_sum_ = lit<Sq>(0.0);
        overall_sum_ = RunSum<Sq>{};
        samples_ = 0;
        speed_kmh_ = speed_kmh;
        finished_ = false;
        take_sample();  // t = 0
        return ComfortRunStatus::ok;
    }

    // Advances by at most max_steps model steps; returns the steps taken.
    std::uint64_t advance(std::uint64_t max_steps) {
        std::uint64_t taken = 0;
        while (!finished_ && taken < max_steps) {
            sim_.step();
            ++taken;
            take_sample();
            if (sim_.steps() >= total_steps_ || (stop_at_limit_ && exceeded_)) finished_ = true;
        }
        return taken;
    }

    bool finished() const { return finished_; }
    bool exceeded() const { return exceeded_; }  // the running RMS passed the limit
    double speed_kmh() const { return speed_kmh_; }
    std::uint64_t total_steps() const { return total_steps_; }
    std::uint64_t steps_done() const { return sim_.steps(); }
    const SimSetup& sim_setup() const { return sim_setup_; }
    const RideSimulation<S>& simulation() const { return sim_; }
    const RunningRms<S, RmsCapacity>& running_rms() const { return rms_; }
    // The largest window sum of squares so far (peak_rcl_db()'s), in the ring's terms.
    Sq peak_sum_of_squares() const { return peak_sum_; }

    // Whether the ISO 2631-1 measures run (ok), or why not; the measures.
    WeightingStatus iso_status() const {
        if constexpr (Iso::kEnabled)
            return this->weighting_status;
        else
            return WeightingStatus::bad_parameters;
    }
    const WholeBodyVibration<S, IsoCapacity>& iso() const { return this->measures; }
    ComfortMetric metric() const {
        if constexpr (Iso::kEnabled)
            return this->judged_by.metric;
        else
            return this->weighted_by != nullptr ? ComfortMetric::iso2631 : ComfortMetric::rcl;
    }

    // The run's peak in its metric's own unit: the peak RCL in dB, or the MTVV in m/s^2.
    double peak_level() const {
        if constexpr (Iso::kEnabled) {
            if (this->judged_by.metric == ComfortMetric::iso2631) return this->measures.mtvv_mps2();
        } else {
            if (this->weighted_by != nullptr) return __builtin_sqrt(as_double(peak_sum_) / window());
        }
        return peak_rcl_db();
    }

    // Largest running RMS so far, as a level. (An early-stopped run reports the
    // level where it stopped: at least the limit.)
    double peak_rcl_db() const { return db_of(as_double(peak_sum_) / window()); }
    // RMS over every sample of the run so far.
    double overall_rcl_db() const {
        return db_of(as_double(overall_sum_.value()) / static_cast<double>(samples_));
    }
    // The running RMS now, as a level.
    double running_rcl_db() const { return db_of(as_double(rms_.sum_of_squares()) / window()); }

private:
    static double db_of(double mean_square) {
        return mean_square > 0.0 ? rcl_db_of_mean_square(mean_square) : -__builtin_huge_val();  // no motion
    }
    double window() const { return static_cast<double>(rms_.window_entries()); }

    void take_sample() {
        G acc = sim_.current().comfort_acc_mps2;
        overall_sum_.add(square_of<Sq>(acc));
        ++samples_;
        bool judged_by_rcl = true;
        if constexpr (!Iso::kEnabled) {
            if (this->weighted_by != nullptr)
                acc = this->wk_history.step(*this->weighted_by, acc);  // limit_sum_ is the MTVV's
        } else {
            judged_by_rcl = this->judged_by.metric == ComfortMetric::rcl;
            if (this->weighting_status == WeightingStatus::ok) {
                this->measures.push(acc);
                if (!judged_by_rcl && this->measures.window_sum() > this->mtvv_limit_sum) exceeded_ = true;
            }
        }
        if (!rms_.push(acc)) return;
        const Sq sum = rms_.sum_of_squares();
        if (sum > peak_sum_) peak_sum_ = sum;
        if (judged_by_rcl && sum > limit_sum_) exceeded_ = true;
    }

    RideSimulation<S> sim_{};
    RunningRms<S, RmsCapacity> rms_{};
    SimSetup sim_setup_{};
    Sq limit_sum_ = lit<Sq>(0.0);
    double limit_db_ = __builtin_nan("");  // the limit limit_mean_square_ is for (none yet)
    double limit_mean_square_ = 0.0;
    Sq peak_sum_ = lit<Sq>(0.0);
    RunSum<Sq> overall_sum_{};  // compensated in float (run_sum.hpp)
    std::uint64_t total_steps_ = 0;
    std::uint64_t samples_ = 0;
    double speed_kmh_ = 0.0;
    bool stop_at_limit_ = false;
    bool finished_ = true;
    bool exceeded_ = false;
};

}  // namespace halftruck
