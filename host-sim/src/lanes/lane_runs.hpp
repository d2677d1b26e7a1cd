// W constant-speed comfort runs of one truck over one road, side by side in SIMD
// lanes: each lane is a ComfortRun of the core (comfort_run.hpp) judged by the
// RCL, or by ISO 2631-1's MTVV through a Wk-weighted ring (start_weighted),
// stopping at its first sample over the limit, with its own speed. The model
// steps in lanes (lane_model.hpp), and so does the road under the wheels of
// most roads (lane_road_lookup.hpp); where each wheel is, the weighting and the
// running RMS stay per lane in the core's own code, so every lane's verdict,
// peak and steps are the core's run's. Host only, double and float.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "halftruck/comfort/comfort_metric.hpp"
#include "halftruck/comfort/comfort_run.hpp"
#include "halftruck/comfort/frequency_weighting.hpp"
#include "halftruck/road/road_source.hpp"
#include "lanes/lane_model.hpp"
#include "lanes/lane_road_lookup.hpp"
#include "lanes/settled_tail.hpp"
#include "ride/ride_run.hpp"

namespace halftruck::host {

// What one finished run gives a limit search.
struct LaneOutcome {
    bool failed = false;              // the run could not start (ComfortRun::start not ok)
    bool exceeded = false;            // its running RMS went over the limit
    double peak_level = 0.0;          // its peak in its metric's unit: the RCL in dB, or the MTVV in m/s^2
    std::uint64_t steps = 0;          // the core's run's: a settled run's whole length
    double over_front_x_m = 0.0;      // the front axle where it went over (exceeded)
    std::uint64_t settled_steps = 0;  // of `steps`, those not run: the run had settled (settled_tail.hpp)
};

// RunningRms (running_rms.hpp) of one lane, blocks of one sample, its ring
// only as long as the window (the core's holds kHostRmsCapacity: 1 MiB a lane
// to clear in double): the same sums in the same order.
template <typename S>
class LaneRms {
public:
    void initialize(std::size_t window_entries) {
        squares_.assign(window_entries, S(0));
        next_ = 0;
        sum_ = fresh_ = S(0);
    }
    // One sample; RunningRms::push_square.
    void push(S acc) {
        const S square = acc * acc;
        sum_ = sum_ + square - squares_[next_];
        fresh_ = fresh_ + square;
        squares_[next_] = square;
        if (++next_ == squares_.size()) {
            next_ = 0;
            sum_ = fresh_;
            fresh_ = S(0);
        }
    }
    S sum_of_squares() const { return max_of(sum_, S(0)); }

private:
    std::vector<S> squares_;
    std::size_t next_ = 0;
    S sum_ = 0, fresh_ = 0;
};

template <typename S, int W>
class LaneRuns {
public:
    static constexpr int kLanes = W;
    using P = Position<S>;

    // False when the runs cannot be laned (a window that does not fit,
    // decimated blocks, a model neither fully linear nor fully non-linear, an
    // ISO 2631-1 limit or step the core's weighted run would refuse): the
    // caller runs the core's search instead.
    bool setup(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
               const ComfortRunConfig& config, const MetricConfig& metric = MetricConfig{});

    // Starts a run at this speed in a free lane; false (and `failed`) when the
    // core's ComfortRun would not start it.
    bool start(int lane, double speed_kmh, LaneOutcome& failed);
    void stop(int lane) { lane_[lane].active = false; }
    bool active(int lane) const { return lane_[lane].active; }
    double speed_kmh(int lane) const { return lane_[lane].speed_kmh; }
    bool any_active() const;

    // Steps every running lane, up to max_steps or until one finishes; then
    // finished(lane) says which (their outcome in outcome(lane)). Returns the
    // lane steps taken (steps times running lanes). Chosen at run time for the
    // machine's vector width (AVX-512, AVX2 or SSE2: lane_runs.cpp).
    std::uint64_t advance(std::uint64_t max_steps);
    bool finished(int lane) const { return lane_[lane].finished; }
    // Runs judged by the RCL end once settled (settled_tail.hpp) unless this
    // is false; set before start().
    void allow_settling(bool on) { settle_ = on && can_settle_; }
    const LaneOutcome& outcome(int lane) const { return lane_[lane].outcome; }

    // The loop advance() dispatches to (public for the dispatch only).
    template <bool NL>
    [[gnu::always_inline]] inline std::uint64_t advance_lanes(std::uint64_t max_steps);
    bool nonlinear() const { return nonlinear_; }

private:
    using Sq = S;
    struct Lane {
        bool active = false;
        bool finished = false;
        double speed_kmh = 0.0;
        RoadPosition front{};
        std::uint32_t fraction = 0;
        FineDistance step_m{}, half_step_m{};
        typename RoadSource<S>::WheelCache front_cell{}, rear_cell{};
        std::uint64_t steps = 0, total_steps = 0;
        LaneRms<S> rms;
        WeightingHistory<S> wk{};  // the Wk filter's history (judged by ISO 2631-1)
        Sq peak_sum = 0;
        bool exceeded = false;
        std::uint64_t level_from_steps = UINT64_MAX;  // from this step both wheels are on level road for good
        LaneOutcome outcome{};
    };

    [[gnu::always_inline]] inline void sample(Lane& lane, S acc);
    bool settled(int l) const;
    static P position(RoadPosition x) {
        P p;
        as_position(x, p);
        return p;
    }

    HalfTruckModel<S> core_{};
    LaneModel<S> model_{};
    bool nonlinear_ = true;
    RoadSource<S> road_ = RoadSource<S>::flat();
    LaneRoadLookup<S, W> lookup_{};  // the road under every lane at once, where it can
    typename LaneRoadLookup<S, W>::Cells front_cells_{}, rear_cells_{};
    ComfortRunConfig config_{};
    RoadPosition wheelbase_{};
    double wheelbase_m_ = 0.0;
    std::size_t window_entries_ = 1;
    Sq limit_sum_ = 0;
    bool weighted_ = false;  // the ring holds Wk(acc), limit_sum_ is the MTVV's
    SettledTail tail_{};
    bool can_settle_ = false;  // judged by the RCL, a truck and a road the bound holds for
    bool settle_ = false;      // runs end once settled
    double level_from_m_ = 0.0, level_m_ = 0.0;
    WeightingCoefficients<S> wk_{};  // designed for the runs' step
    S h_ = 0, half_h_ = 0, sixth_h_ = 0;
    std::array<Lane, W> lane_{};
    LaneVectors<S, W> y_{}, k1_{};  // each lane's state and its rate there
    alignas(64) S speed_[W] = {};
};

// The widths: one AVX-512 register of doubles, of floats.
extern template class LaneRuns<double, 8>;
extern template class LaneRuns<float, 16>;

// "avx512f" (AVX-512 F with DQ), "avx2" or "sse2": the instruction set advance()
// runs on this machine.
const char* lane_instruction_set();

}  // namespace halftruck::host
