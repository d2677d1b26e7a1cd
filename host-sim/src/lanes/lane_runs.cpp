// Built with -ffp-contract=off (host-sim/CMakeLists.txt): no fused multiply-add,
// as in the scalar build, so every lane is the core's run bit for bit.
#include "lanes/lane_runs.hpp"

#include <limits>

#include "halftruck/comfort/ride_comfort.hpp"
#include "halftruck/model/run_length.hpp"

namespace halftruck::host {

template <typename S, int W>
bool LaneRuns<S, W>::setup(const VehicleParams& params, const ModelFeatures& features,
                           const RoadSource<S>& road, const ComfortRunConfig& config,
                           const MetricConfig& metric) {
    if (!core_.initialize(params, features).ok() || road.check() != RoadStatus::ok) return false;
    if (config.block_samples != 1 || !config.stop_at_limit || !is_finite(config.dt_s) || !(config.dt_s > 0.0))
        return false;
    const double entries = config.tau_s / config.dt_s;
    if (!is_finite(entries) || !(entries >= 0.5) || !(entries < static_cast<double>(kHostRmsCapacity) + 0.5))
        return false;
    model_ = LaneModel<S>::fold(params, features);
    if (!model_.lanes_run(nonlinear_)) return false;
    road_ = road;
    lookup_.setup(road);
    front_cells_ = rear_cells_ = typename LaneRoadLookup<S, W>::Cells{};  // cells of this road only
    config_ = config;
    wheelbase_m_ = params.wheelbase_m();
    wheelbase_ = RoadPosition(wheelbase_m_);
    window_entries_ = static_cast<std::size_t>(entries + 0.5);
    limit_sum_ = lit<Sq>(mean_square_at_db(config.limit_db) * static_cast<double>(window_entries_));
    weighted_ = metric.metric == ComfortMetric::iso2631;
    if (weighted_) {
        // As ComfortLimitSearch::start designs Wk for its weighted runs, and as
        // ComfortRun::start_weighted refuses them: then the core's search runs.
        if (!(wk_.dt_s() == config.dt_s)) wk_.design(kWeightingWk, config.dt_s);
        if (!wk_.ready() || !(wk_.dt_s() == config.dt_s) || !is_finite(metric.limit_mps2) ||
            !(metric.limit_mps2 > 0.0))
            return false;
        limit_sum_ = lit<Sq>(metric.limit_mps2 * metric.limit_mps2 * static_cast<double>(window_entries_));
    }
    can_settle_ =
        !weighted_ && tail_.setup(params, features) && SettledTail::level_from(road, level_from_m_, level_m_);
    settle_ = can_settle_;
    h_ = lit<S>(config.dt_s);
    half_h_ = lit<S>(0.5 * config.dt_s);
    sixth_h_ = lit<S>(config.dt_s / 6.0);
    for (Lane& lane : lane_) lane.active = lane.finished = false;
    return true;
}

template <typename S, int W>
bool LaneRuns<S, W>::start(int l, double speed_kmh, LaneOutcome& failed) {
    Lane& lane = lane_[l];
    lane.active = lane.finished = false;
    failed = LaneOutcome{};
    failed.failed = true;
    // As ComfortRun::start and RideSimulation::initialize.
    const double speed_mps = speed_kmh / 3.6;
    const double start_m = default_start_m(road_);
    if (!in_range<S>(speed_mps) || speed_mps < 0.0 || !is_finite(start_m)) return false;
    const double duration = default_duration_s(road_, wheelbase_m_, speed_mps, start_m);
    if (duration < 0.0) return false;
    const double ratio = duration / config_.dt_s;
    if (!is_finite(ratio) || ratio > kMaxRunSteps) return false;
    lane.total_steps = static_cast<std::uint64_t>(run_steps(duration, config_.dt_s));
    lane.speed_kmh = speed_kmh;
    lane.step_m = fine_distance(config_.dt_s * speed_mps);
    lane.half_step_m = half_of(lane.step_m);
    lane.front = RoadPosition(start_m);
    lane.fraction = 0;
    lane.front_cell = {};
    lane.rear_cell = {};
    lane.steps = 0;
    lane.rms.initialize(window_entries_);
    lane.wk.reset();
    lane.peak_sum = lit<Sq>(0.0);
    lane.exceeded = false;
    lane.level_from_steps = settle_ ? SettledTail::level_from_steps(level_from_m_, wheelbase_m_, start_m,
                                                                    config_.dt_s, speed_mps, kMaxRunSteps)
                                    : UINT64_MAX;
    speed_[l] = lit<S>(speed_mps);
    // At rest in equilibrium: the core's own evaluation of the first sample.
    const VehicleState<S> rest{};
    const ModelEvaluation<S> first =
        core_.evaluate(rest, road_.at(position(lane.front), lane.front_cell),
                       road_.at(position(lane.front - wheelbase_), lane.rear_cell), speed_[l]);
    const S k[8] = {first.rate.z,  first.rate.theta,  first.rate.zf,  first.rate.zr,
                    first.rate.vz, first.rate.vtheta, first.rate.vzf, first.rate.vzr};
    for (int c = 0; c < 8; ++c) {
        y_.v[c][l] = S(0);
        k1_.v[c][l] = k[c];
    }
    lane.active = true;
    sample(lane, first.comfort_acc_mps2);
    return true;
}

template <typename S, int W>
bool LaneRuns<S, W>::any_active() const {
    for (const Lane& lane : lane_)
        if (lane.active) return true;
    return false;
}

// ComfortRun::take_sample, judged by the RCL or (weighted) by the MTVV.
template <typename S, int W>
[[gnu::always_inline]] inline void LaneRuns<S, W>::sample(Lane& lane, S acc) {
    if (weighted_) acc = lane.wk.step(wk_, acc);
    lane.rms.push(acc);
    const Sq sum = lane.rms.sum_of_squares();
    if (sum > lane.peak_sum) lane.peak_sum = sum;
    if (sum > limit_sum_) lane.exceeded = true;
}

// SettledTail::settled for this lane's run now.
template <typename S, int W>
bool LaneRuns<S, W>::settled(int l) const {
    const Lane& lane = lane_[l];
    TailState y;
    y.z_m = static_cast<double>(y_.v[0][l]);
    y.theta_rad = static_cast<double>(y_.v[1][l]);
    y.zf_m = static_cast<double>(y_.v[2][l]);
    y.zr_m = static_cast<double>(y_.v[3][l]);
    y.vz_mps = static_cast<double>(y_.v[4][l]);
    y.vtheta_radps = static_cast<double>(y_.v[5][l]);
    y.vzf_mps = static_cast<double>(y_.v[6][l]);
    y.vzr_mps = static_cast<double>(y_.v[7][l]);
    return tail_.settled(as_double(lane.rms.sum_of_squares()), as_double(lane.peak_sum),
                         tail_.energy_j(y, level_m_), lane.total_steps - lane.steps, window_entries_,
                         static_cast<double>(std::numeric_limits<S>::epsilon()));
}

template <typename S, int W>
template <bool NL>
[[gnu::always_inline]] inline std::uint64_t LaneRuns<S, W>::advance_lanes(std::uint64_t max_steps) {
    std::uint64_t lane_steps = 0;
    LaneRoad<S, W> mid{}, end{};
    LaneVectors<S, W> stage{}, k2{}, k3{}, k4{};
    RoadPosition end_x[W];
    std::uint32_t end_fraction[W];
    alignas(64) S acc[W];
    alignas(64) P at[4][W];  // the wheels at the midpoint (front, rear) and the end
    const bool together = lookup_.together();
    for (std::uint64_t n = 0; n < max_steps; ++n) {
        int running = 0;
        // Where each lane's wheels are at the midpoint and the end of the step,
        // and the road there (RideSimulation::step, per lane).
        for (int l = 0; l < W; ++l) {
            Lane& lane = lane_[l];
            if (!lane.active) {
                end_x[l] = lane.front;
                at[0][l] = at[1][l] = at[2][l] = at[3][l] = position(lane.front);
                continue;
            }
            ++running;
            std::uint32_t mid_fraction = lane.fraction;
            end_fraction[l] = lane.fraction;
            const RoadPosition mid_x = advanced_by(lane.front, mid_fraction, lane.half_step_m);
            end_x[l] = advanced_by(lane.front, end_fraction[l], lane.step_m);
            at[0][l] = position(mid_x);
            at[1][l] = position(mid_x - wheelbase_);
            at[2][l] = position(end_x[l]);
            at[3][l] = position(end_x[l] - wheelbase_);
            if (together) continue;
            const RoadPoint<S> mf = road_.at(at[0][l], lane.front_cell);
            const RoadPoint<S> mr = road_.at(at[1][l], lane.rear_cell);
            const RoadPoint<S> ef = road_.at(at[2][l], lane.front_cell);
            const RoadPoint<S> er = road_.at(at[3][l], lane.rear_cell);
            mid.front_elevation[l] = mf.elevation_m;
            mid.front_slope[l] = mf.slope;
            mid.rear_elevation[l] = mr.elevation_m;
            mid.rear_slope[l] = mr.slope;
            end.front_elevation[l] = ef.elevation_m;
            end.front_slope[l] = ef.slope;
            end.rear_elevation[l] = er.elevation_m;
            end.rear_slope[l] = er.slope;
        }
        if (running == 0) break;
        if (together) {
            S* const elevation[4] = {mid.front_elevation, mid.rear_elevation, end.front_elevation,
                                     end.rear_elevation};
            S* const slope[4] = {mid.front_slope, mid.rear_slope, end.front_slope, end.rear_slope};
            typename LaneRoadLookup<S, W>::Cells* const cells[4] = {&front_cells_, &rear_cells_,
                                                                    &front_cells_, &rear_cells_};
#pragma GCC unroll 1
            for (int p = 0; p < 4; ++p) lookup_.at(at[p], elevation[p], slope[p], *cells[p]);
        }
        // An idle lane sees a flat road (and is set back to rest below).
        for (int l = 0; l < W; ++l) {
            if (lane_[l].active) continue;
            mid.front_elevation[l] = mid.front_slope[l] = mid.rear_elevation[l] = mid.rear_slope[l] = S(0);
            end.front_elevation[l] = end.front_slope[l] = end.rear_elevation[l] = end.rear_slope[l] = S(0);
        }
        // The four stages in lanes; k1 is the last step's evaluation at its end.
        // One evaluation in the code, called four times: the loop is 51 KiB of
        // code rather than 137 with four copies, at the same speed (measured).
        const LaneVectors<S, W>* const slope_in[3] = {&k1_, &k2, &k3};
        LaneVectors<S, W>* const rate_out[4] = {&k2, &k3, &k4, &k1_};
        const S stage_h[3] = {half_h_, half_h_, h_};
        const LaneRoad<S, W>* const road_at[4] = {&mid, &mid, &end, &end};
#pragma GCC unroll 1
        for (int st = 0; st < 4; ++st) {
            if (st < 3)
                lane_advanced(y_, *slope_in[st], stage_h[st], stage);
            else
                lane_rk4(y_, sixth_h_, k1_, k2, k3, k4);
            lane_evaluate<NL>(model_, st < 3 ? stage : y_, *road_at[st], speed_, *rate_out[st], acc);
        }
        lane_steps += static_cast<std::uint64_t>(running);
        bool any_finished = false;
        for (int l = 0; l < W; ++l) {
            Lane& lane = lane_[l];
            if (!lane.active) {
                for (int c = 0; c < 8; ++c) y_.v[c][l] = k1_.v[c][l] = S(0);  // idle lanes stay at rest
                continue;
            }
            lane.front = end_x[l];
            lane.fraction = end_fraction[l];
            ++lane.steps;
            sample(lane, acc[l]);
            bool settled_now = false;
            if (settle_ && lane.steps >= lane.level_from_steps && lane.steps % SettledTail::kLookEvery == 0 &&
                lane.steps < lane.total_steps && !lane.exceeded)
                settled_now = settled(l);
            if (lane.steps >= lane.total_steps || lane.exceeded || settled_now) {
                lane.active = false;
                lane.finished = true;
                lane.outcome.failed = false;
                lane.outcome.exceeded = lane.exceeded;
                const double mean_square = as_double(lane.peak_sum) / static_cast<double>(window_entries_);
                // ComfortRun::peak_level: the MTVV of a weighted run, the RCL of another.
                if (weighted_)
                    lane.outcome.peak_level = __builtin_sqrt(mean_square);
                else
                    lane.outcome.peak_level =
                        mean_square > 0.0 ? rcl_db_of_mean_square(mean_square) : -__builtin_huge_val();
                lane.outcome.steps = settled_now ? lane.total_steps : lane.steps;
                lane.outcome.settled_steps = settled_now ? lane.total_steps - lane.steps : 0;
                lane.outcome.over_front_x_m = static_cast<double>(position(lane.front));
                any_finished = true;
            }
        }
        if (any_finished) break;
    }
    return lane_steps;
}

namespace {

enum class Isa { avx512f, avx2, sse2 };

Isa machine_isa() {
    __builtin_cpu_init();
    // DQ for the conversions between 64-bit integers (positions) and floating point.
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) return Isa::avx512f;
    if (__builtin_cpu_supports("avx2")) return Isa::avx2;
    return Isa::sse2;
}

const Isa kIsa = machine_isa();

template <typename S, int W>
[[gnu::target("avx512f,avx512dq")]] std::uint64_t advance_avx512(LaneRuns<S, W>& runs,
                                                                 std::uint64_t max_steps) {
    return runs.nonlinear() ? runs.template advance_lanes<true>(max_steps)
                            : runs.template advance_lanes<false>(max_steps);
}
template <typename S, int W>
[[gnu::target("avx2")]] std::uint64_t advance_avx2(LaneRuns<S, W>& runs, std::uint64_t max_steps) {
    return runs.nonlinear() ? runs.template advance_lanes<true>(max_steps)
                            : runs.template advance_lanes<false>(max_steps);
}
template <typename S, int W>
std::uint64_t advance_sse2(LaneRuns<S, W>& runs, std::uint64_t max_steps) {
    return runs.nonlinear() ? runs.template advance_lanes<true>(max_steps)
                            : runs.template advance_lanes<false>(max_steps);
}

}  // namespace

// The code for the machine's widest vectors, chosen once at start-up: no
// instruction the machine lacks is ever run (the build's baseline is x86-64).
template <typename S, int W>
std::uint64_t LaneRuns<S, W>::advance(std::uint64_t max_steps) {
    for (Lane& lane : lane_) lane.finished = false;
    switch (kIsa) {
        case Isa::avx512f:
            return advance_avx512(*this, max_steps);
        case Isa::avx2:
            return advance_avx2(*this, max_steps);
        case Isa::sse2:
            break;
    }
    return advance_sse2(*this, max_steps);
}

const char* lane_instruction_set() {
    switch (kIsa) {
        case Isa::avx512f:
            return "avx512f";
        case Isa::avx2:
            return "avx2";
        case Isa::sse2:
            break;
    }
    return "sse2";
}

template class LaneRuns<double, 8>;
template class LaneRuns<float, 16>;

}  // namespace halftruck::host
