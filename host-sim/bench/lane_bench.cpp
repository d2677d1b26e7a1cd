// Lane-steps per second per core (host-sim/src/lanes/lane_runs.hpp: W runs of one
// truck side by side in SIMD lanes, the road under each wheel and the running
// RMS per lane) beside the core's scored steps per second (ComfortRun, one run
// at a time), in double (8 lanes) and float (16 lanes), on one thread; the
// label names the instruction set the lanes chose at run time. Then the whole
// comfort-limit search, the core's and in lanes on 1 and 2 threads.
#include <benchmark/benchmark.h>

#include <memory>

#include "halftruck/comfort/comfort_run.hpp"
#include "halftruck/limit/comfort_limit_search.hpp"
#include "lanes/batched_limit.hpp"
#include "lanes/lane_runs.hpp"
#include "ride/ride_run.hpp"
#include "road/iso8608_road.hpp"

namespace {

using halftruck::ComfortRun;
using halftruck::ComfortRunConfig;
using halftruck::ModelFeatures;
using halftruck::RoadSource;
using halftruck::host::kHostRmsCapacity;
using halftruck::host::LaneOutcome;
using halftruck::host::LaneRuns;

// The 200 m ISO 8608 class A road of the limit benchmark, in the scalar S.
template <typename S>
RoadSource<S> iso_road() {
    static const auto profile = halftruck::host::iso8608_profile('A', 200.0, 0.05, 1);
    static const std::vector<S> heights(profile.elevation_m.begin(), profile.elevation_m.end());
    return RoadSource<S>::profile({profile.distance_m.data(), profile.distance_m.size()},
                                  {heights.data(), heights.size()});
}

// Never over the limit: every run lasts its full length.
ComfortRunConfig unlimited() {
    ComfortRunConfig c;
    c.limit_db = 300.0;
    c.stop_at_limit = true;
    return c;
}

constexpr int kSteps = 10000;  // 10 s of road at 1 ms, at 20 to 27 km/h

template <typename S>
void scalar_steps(benchmark::State& state) {
    auto run = std::make_unique<ComfortRun<S, kHostRmsCapacity>>();
    const RoadSource<S> road = iso_road<S>();
    std::uint64_t steps = 0;
    int i = 0;
    for (auto _ : state) {
        run->start(halftruck::damped_example_truck(), ModelFeatures::nonlinear(), road, 20.0 + (i++ % 8),
                   unlimited());
        steps += run->advance(kSteps);
        benchmark::DoNotOptimize(run->peak_rcl_db());
    }
    state.counters["steps_per_s"] =
        benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

template <typename S, int W>
void lane_steps(benchmark::State& state) {
    auto lanes = std::make_unique<LaneRuns<S, W>>();
    lanes->setup(halftruck::damped_example_truck(), ModelFeatures::nonlinear(), iso_road<S>(), unlimited());
    std::uint64_t steps = 0;
    for (auto _ : state) {
        LaneOutcome failed;
        for (int l = 0; l < W; ++l) lanes->start(l, 20.0 + 7.0 * l / W, failed);
        steps += lanes->advance(kSteps);
        benchmark::DoNotOptimize(lanes->active(0));
    }
    state.counters["lane_steps_per_s"] =
        benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
    state.counters["lanes"] = W;
    state.SetLabel(halftruck::host::lane_instruction_set());
}

void BM_ScalarScoredStepsDouble(benchmark::State& state) {
    scalar_steps<double>(state);
}
void BM_ScalarScoredStepsFloat(benchmark::State& state) {
    scalar_steps<float>(state);
}
void BM_LaneStepsDouble(benchmark::State& state) {
    lane_steps<double, 8>(state);
}
void BM_LaneStepsFloat(benchmark::State& state) {
    lane_steps<float, 16>(state);
}

// The search: the core's (threads 0 here), in lanes on 1 or 2 threads.
template <typename S>
void search(benchmark::State& state, const RoadSource<S>& road) {
    const auto threads = static_cast<unsigned>(state.range(0));
    auto core = std::make_unique<halftruck::ComfortLimitSearch<S, kHostRmsCapacity>>();
    halftruck::host::BatchedLimit lanes;
    const halftruck::VehicleParams truck = halftruck::damped_example_truck();  // the search keeps its address
    for (auto _ : state) {
        if (threads == 0) {
            core->start(truck, ModelFeatures::nonlinear(), road, halftruck::LimitSearchConfig{});
            while (core->run(UINT64_MAX) == halftruck::LimitStatus::running) {
            }
            benchmark::DoNotOptimize(core->limit_kmh());
        } else {
            halftruck::host::batched_limit_search<S>(
                halftruck::damped_example_truck(), ModelFeatures::nonlinear(), road,
                halftruck::LimitSearchConfig{}, halftruck::SpeedBand{}, threads, lanes);
            const double limit = lanes.limit_kmh;  // a copy: DoNotOptimize may write to what it is given
            benchmark::DoNotOptimize(limit);
        }
    }
    const double limit_kmh = threads == 0 ? core->limit_kmh() : lanes.limit_kmh;
    state.counters["limit_kmh"] = limit_kmh;
    if (threads > 0) state.counters["lane_steps"] = static_cast<double>(lanes.lane_steps);
}
void BM_LimitIsoClassA200m(benchmark::State& state) {
    search<double>(state, iso_road<double>());
}
void BM_LimitGentleHump(benchmark::State& state) {
    search<double>(state, RoadSource<double>::half_sine(0.06, 10.0, 1.0));
}

BENCHMARK(BM_ScalarScoredStepsDouble)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LaneStepsDouble)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScalarScoredStepsFloat)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LaneStepsFloat)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LimitIsoClassA200m)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LimitGentleHump)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
