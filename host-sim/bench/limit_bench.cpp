// How long one comfort-limit search takes (issue: well under 0.2 s per obstacle,
// well under 2 s for 200 m of ISO 8608 class A road), double core, host.
#include <benchmark/benchmark.h>

#include <memory>

#include "halftruck/limit/comfort_limit_search.hpp"
#include "ride/ride_run.hpp"
#include "road/iso8608_road.hpp"

namespace {

using halftruck::ComfortLimitSearch;
using halftruck::LimitSearchConfig;
using halftruck::LimitStatus;
using halftruck::ModelFeatures;
using halftruck::RoadSource;
using halftruck::VehicleParams;

void search(benchmark::State& state, const VehicleParams& truck, const RoadSource<double>& road) {
    auto s = std::make_unique<ComfortLimitSearch<double, halftruck::host::kHostRmsCapacity>>();
    for (auto _ : state) {
        s->start(truck, ModelFeatures::nonlinear(), road, LimitSearchConfig{});
        while (s->run(UINT64_MAX) == LimitStatus::running) {
        }
        benchmark::DoNotOptimize(s->limit_kmh());
    }
    state.counters["limit_kmh"] = s->limit_kmh();
    state.counters["runs"] = static_cast<double>(s->runs());
    state.counters["model_steps"] = static_cast<double>(s->steps());
}

void BM_LimitPaperTrapezoid(benchmark::State& state) {
    search(state, halftruck::paper_truck(), RoadSource<double>::trapezoid(0.1, 0.3, 0.1, 1.0));
}
void BM_LimitPaperHalfSine10cm(benchmark::State& state) {
    search(state, halftruck::paper_truck(), RoadSource<double>::half_sine(0.1, 1.0, 1.0));
}
void BM_LimitPaperHalfSine5cm(benchmark::State& state) {
    search(state, halftruck::paper_truck(), RoadSource<double>::half_sine(0.05, 1.0, 1.0));
}
void BM_LimitDampedGentleHump(benchmark::State& state) {
    search(state, halftruck::damped_example_truck(), RoadSource<double>::half_sine(0.06, 10.0, 1.0));
}
void BM_LimitDampedIsoClassA200m(benchmark::State& state) {
    static const auto profile = halftruck::host::iso8608_profile('A', 200.0, 0.05, 1);
    search(state, halftruck::damped_example_truck(),
           RoadSource<double>::profile({profile.distance_m.data(), profile.distance_m.size()},
                                       {profile.elevation_m.data(), profile.elevation_m.size()}));
}

BENCHMARK(BM_LimitPaperTrapezoid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LimitPaperHalfSine10cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LimitPaperHalfSine5cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LimitDampedGentleHump)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LimitDampedIsoClassA200m)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
