#include "lanes/batched_limit.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

#include "halftruck/comfort/comfort_run.hpp"
#include "lanes/lane_runs.hpp"
#include "lanes/settled_run.hpp"
#include "threads/spread_thread.hpp"

namespace halftruck::host {

namespace {

// How likely a verdict is, for choosing what to run ahead: a sweep speed is
// mostly comfortable (the search climbs dozens of 1 km/h speeds to its first
// over: 0.02 ran 12 % fewer lane-steps on the hump and 8 % on the ISO road
// than 0.15, the bisections of slow speeds no longer run ahead), a bisection
// speed either way.
constexpr double kSweepOverChance = 0.02;
constexpr double kBisectionOverChance = 0.5;
// The decision tree is looked at this many nodes deep, best first.
constexpr int kTreeNodes = 256;

// What every thread shares: the core's search, fed verdicts in its order, and
// the runs done and running. Guarded by `mutex`.
class Speculation {
public:
    Speculation(const SweepConfig& sweep, const SpeedBand& band) { search_.start(sweep, band); }

    bool over() const { return search_.status() != LimitStatus::running; }

    // A run's verdict; then the search takes every verdict it can.
    void finish(double speed_kmh, const LaneOutcome& o) {
        running_.erase(speed_kmh);
        done_[speed_kmh] = o;
        ++lane_runs_;
        while (search_.status() == LimitStatus::running) {
            const auto it = done_.find(search_.next_speed_kmh());
            if (it == done_.end()) break;
            const LaneOutcome& r = it->second;
            if (r.failed) {  // ComfortLimitSearch::start_run: a run that cannot start
                search_.fail();
                break;
            }
            ++runs_;
            steps_ += r.steps;
            settled_steps_ += r.settled_steps;
            if (r.exceeded) over_front_x_m_ = r.over_front_x_m;
            search_.report(r.exceeded, r.peak_level);
        }
        ++generation_;
    }

    // Up to `want` speeds to run next, likeliest first, none done or running;
    // `reachable` (sorted) the speeds the search may still ask for. Under the
    // mutex (it works in scratch_).
    void plan(int want, std::vector<double>& picks, std::vector<double>& reachable) {
        picks.clear();
        reachable.clear();
        std::vector<Node>& nodes = scratch_.nodes;
        std::vector<Open>& open = scratch_.open;
        nodes.clear();
        open.clear();
        const auto push = [&](double chance, const SpeedLimitSweep& state) {
            nodes.push_back({chance, state});
            open.push_back({chance, static_cast<std::uint32_t>(nodes.size() - 1)});
            std::push_heap(open.begin(), open.end());
        };
        push(1.0, search_);
        for (int n = 0; n < kTreeNodes && !open.empty(); ++n) {
            std::pop_heap(open.begin(), open.end());
            const Open top = open.back();
            open.pop_back();
            const double chance = top.chance;
            const SpeedLimitSweep state = nodes[top.node].state;  // a copy: push() grows `nodes`
            if (state.status() != LimitStatus::running) continue;
            const double v = state.next_speed_kmh();
            reachable.push_back(v);
            const auto known = done_.find(v);
            if (known != done_.end()) {
                if (known->second.failed) continue;
                SpeedLimitSweep next = state;
                next.report(known->second.exceeded, known->second.peak_level);
                push(chance, next);
                continue;
            }
            if (static_cast<int>(picks.size()) < want && running_.count(v) == 0 &&
                std::find(picks.begin(), picks.end(), v) == picks.end())
                picks.push_back(v);
            const double p_over = state.bisecting() ? kBisectionOverChance : kSweepOverChance;
            SpeedLimitSweep comfortable = state, over = state;
            comfortable.report(false, 0.0);
            over.report(true, 0.0);
            push(chance * (1.0 - p_over), comfortable);
            push(chance * p_over, over);
        }
        std::sort(reachable.begin(), reachable.end());
        reachable.erase(std::unique(reachable.begin(), reachable.end()), reachable.end());
    }

    // The search's first speed, its slowest and longest run, claimed (as
    // running) for the core to run alone; once, whatever the threads' timing,
    // so which runs are the core's and which a lane's never depends on it.
    bool claim_first(double& v) {
        if (first_claimed_ || search_.status() != LimitStatus::running) return false;
        first_claimed_ = true;
        v = search_.next_speed_kmh();
        if (done_.count(v) != 0 || running_.count(v) != 0) return false;
        running_.insert(v);
        return true;
    }

    void mark_running(double v) { running_.insert(v); }
    void drop(double v) { running_.erase(v); }
    std::uint64_t generation() const { return generation_.load(std::memory_order_relaxed); }

    void result(BatchedLimit& out) const {
        out.status = search_.status();
        out.limit_kmh = search_.limit_kmh();
        out.rcl_at_limit_db = search_.rcl_at_limit_db();
        out.first_over_kmh = search_.first_over_kmh();
        out.checked_from_kmh = search_.checked_from_kmh();
        out.reached_top = search_.reached_top();
        out.over_front_x_m = over_front_x_m_;
        out.runs = runs_;
        out.steps = steps_;
        out.settled_steps = settled_steps_;
        out.lane_runs = lane_runs_;
    }

    std::mutex mutex;
    std::condition_variable changed;

private:
    // plan()'s tree: the nodes, and a heap of them by chance (of two as
    // likely, the one made first), kept from one plan to the next so that a
    // plan neither allocates nor moves whole searches about: a heap of
    // searches and a std::set of speeds took twice as long, under the mutex.
    struct Node {
        double chance;
        SpeedLimitSweep state;
    };
    struct Open {
        double chance;
        std::uint32_t node;
        bool operator<(const Open& o) const {
            return chance < o.chance || (chance == o.chance && node > o.node);
        }
    };
    struct Scratch {
        std::vector<Node> nodes;
        std::vector<Open> open;
    };

    SpeedLimitSweep search_{};
    Scratch scratch_{};
    std::map<double, LaneOutcome> done_;
    std::set<double> running_;
    std::uint64_t runs_ = 0, steps_ = 0, settled_steps_ = 0, lane_runs_ = 0;
    double over_front_x_m_ = 0.0;
    bool first_claimed_ = false;
    std::atomic<std::uint64_t> generation_{0};  // written under the mutex, read without it
};

// Steps between looks at what the other threads found (a lane no longer needed stops).
constexpr std::uint64_t kStepsBetweenLooks = 512;

// One run on the core alone (ComfortRun, as ComfortLimitSearch::start_run
// starts it): the reference itself. A lane steps W runs in the time the core
// steps three or four, so the search's first run, its slowest and longest,
// which every verdict after it waits on, ends sooner here while the other
// threads' lanes run ahead.
template <typename S>
class CoreRun {
public:
    CoreRun(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
            const ComfortRunConfig& config, const MetricConfig& metric, bool settle)
        : params_(params),
          features_(features),
          road_(road),
          config_(config),
          metric_(metric),
          settled_(params, features, road, config.dt_s, metric.metric == ComfortMetric::iso2631, settle) {
        if (metric.metric == ComfortMetric::iso2631) wk_.design(kWeightingWk, config.dt_s);
    }

    // Its ring as small as the window allows (with_rms_capacity): this run is
    // on the path everything waits on.
    LaneOutcome run(double speed_kmh) {
        return with_rms_capacity(config_.tau_s, config_.dt_s, [&](auto capacity) {
            auto run = std::make_unique<ComfortRun<S, decltype(capacity)::value>>();
            return run_in(*run, speed_kmh);
        });
    }

private:
    template <std::size_t Capacity>
    LaneOutcome run_in(ComfortRun<S, Capacity>& run, double speed_kmh) {
        const ComfortRunStatus status =
            metric_.metric == ComfortMetric::iso2631
                ? run.start_weighted(params_, features_, road_, speed_kmh, config_, wk_, metric_.limit_mps2)
                : run.start(params_, features_, road_, speed_kmh, config_);
        LaneOutcome o;
        if (status != ComfortRunStatus::ok) {
            o.failed = true;
            return o;
        }
        o.settled_steps = settled_.finish(run);
        o.steps = run.steps_done() + o.settled_steps;
        o.exceeded = run.exceeded();
        o.peak_level = run.peak_level();
        if (o.exceeded) o.over_front_x_m = static_cast<double>(run.simulation().front_x_m());
        return o;
    }

    const VehicleParams& params_;
    ModelFeatures features_;
    RoadSource<S> road_;
    ComfortRunConfig config_;
    MetricConfig metric_;
    WeightingCoefficients<S> wk_{};
    SettledRun<S> settled_;
};

template <typename S, int W>
std::uint64_t work(Speculation& spec, LaneRuns<S, W>& lanes, CoreRun<S>* core,
                   std::atomic<std::uint64_t>& core_steps) {
    std::uint64_t lane_steps = 0;
    std::vector<double> picks, reachable;
    std::unique_lock<std::mutex> lock(spec.mutex);
    while (!spec.over()) {
        double first = 0.0;
        if (core != nullptr && spec.claim_first(first)) {
            lock.unlock();
            const LaneOutcome o = core->run(first);
            core_steps += o.steps - o.settled_steps;
            lock.lock();
            spec.finish(first, o);
            spec.changed.notify_all();
            continue;
        }
        int free = 0;
        for (int l = 0; l < W; ++l) free += lanes.active(l) ? 0 : 1;
        spec.plan(free, picks, reachable);
        for (int l = 0; l < W; ++l)
            if (lanes.active(l) &&
                !std::binary_search(reachable.begin(), reachable.end(), lanes.speed_kmh(l))) {
                spec.drop(lanes.speed_kmh(l));
                lanes.stop(l);
            }
        std::size_t next = 0;
        for (int l = 0; l < W && next < picks.size(); ++l) {
            if (lanes.active(l)) continue;
            const double v = picks[next++];
            LaneOutcome failed;
            if (lanes.start(l, v, failed))
                spec.mark_running(v);
            else
                spec.finish(v, failed);
        }
        if (spec.over()) break;
        const std::uint64_t seen = spec.generation();
        if (!lanes.any_active()) {
            spec.changed.wait(lock, [&] { return spec.over() || spec.generation() != seen; });
            continue;
        }
        lock.unlock();
        bool any_finished = false;
        while (!any_finished && spec.generation() == seen) {
            lane_steps += lanes.advance(kStepsBetweenLooks);
            for (int l = 0; l < W; ++l) any_finished |= lanes.finished(l);
            if (!lanes.any_active()) break;
        }
        lock.lock();
        for (int l = 0; l < W; ++l)
            if (lanes.finished(l)) spec.finish(lanes.speed_kmh(l), lanes.outcome(l));
        spec.changed.notify_all();
    }
    spec.changed.notify_all();
    return lane_steps;
}

}  // namespace

template <typename S>
bool batched_limit_search(const VehicleParams& params, const ModelFeatures& features,
                          const RoadSource<S>& road, const LimitSearchConfig& config, const SpeedBand& band,
                          unsigned threads, BatchedLimit& out, bool settle) {
    constexpr int W = kLaneWidth<S>;
    ComfortRunConfig run = config.run;
    run.stop_at_limit = true;  // as ComfortLimitSearch::start
    if (threads < 1) threads = 1;
    std::vector<std::unique_ptr<LaneRuns<S, W>>> lanes;
    for (unsigned t = 0; t < threads; ++t) {
        lanes.push_back(std::make_unique<LaneRuns<S, W>>());
        if (!lanes.back()->setup(params, features, road, run, config.metric)) return false;
        lanes.back()->allow_settling(settle);
    }
    // On two threads and more the first thread to look takes the first run to
    // the core (one CoreRun: it is claimed once) while the others' lanes run
    // ahead; on one, the lanes must.
    std::unique_ptr<CoreRun<S>> core;
    if (threads > 1) core = std::make_unique<CoreRun<S>>(params, features, road, run, config.metric, settle);
    Speculation spec(config.sweep, band);
    std::atomic<std::uint64_t> lane_steps{0}, core_steps{0};
    std::vector<SpreadThread> pool;
    pool.reserve(threads);
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(t, [&, t] { lane_steps += work(spec, *lanes[t], core.get(), core_steps); });
    lane_steps += work(spec, *lanes[0], core.get(), core_steps);
    for (SpreadThread& t : pool) t.join();
    spec.result(out);
    out.lane_steps = lane_steps.load();
    out.core_steps = core_steps.load();
    return true;
}

template bool batched_limit_search<double>(const VehicleParams&, const ModelFeatures&,
                                           const RoadSource<double>&, const LimitSearchConfig&,
                                           const SpeedBand&, unsigned, BatchedLimit&, bool);
template bool batched_limit_search<float>(const VehicleParams&, const ModelFeatures&,
                                          const RoadSource<float>&, const LimitSearchConfig&,
                                          const SpeedBand&, unsigned, BatchedLimit&, bool);

}  // namespace halftruck::host
