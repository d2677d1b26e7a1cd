// How fast the model steps: steps per second of the core in double, float and
// fixed point, for both variants, over a bump (wheels leave the road) and a
// recorded profile.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "halftruck/comfort/whole_body_vibration.hpp"
#include "halftruck/model/ride_simulation.hpp"
#include "halftruck/scalar/quantities.hpp"

namespace {

using halftruck::ModelFeatures;
using halftruck::RideSimulation;
using halftruck::RoadSource;

template <typename T = double>
void run_steps(benchmark::State& state, const ModelFeatures& features, const RoadSource<T>& road,
               double speed_kmh) {
    constexpr int kSteps = 10000;  // 10 s of road at 1 ms
    for (auto _ : state) {
        RideSimulation<T> sim;
        sim.initialize(halftruck::paper_truck(), features, road, speed_kmh / 3.6, 0.001, 0.0);
        for (int i = 0; i < kSteps; ++i) sim.step();
        benchmark::DoNotOptimize(sim.current().comfort_acc_mps2);
    }
    state.counters["steps_per_s"] = benchmark::Counter(
        static_cast<double>(kSteps) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The same steps with ISO 2631-1's Wk weighting and its measures fed every
// step (what a run pays for iso2631; the bar: at most 15 % on a step).
template <typename T = double>
void run_weighted_steps(benchmark::State& state, const RoadSource<T>& road, double speed_kmh) {
    constexpr int kSteps = 10000;
    static halftruck::WholeBodyVibration<T, 1000> measures;
    for (auto _ : state) {
        RideSimulation<T> sim;
        sim.initialize(halftruck::paper_truck(), ModelFeatures::nonlinear(), road, speed_kmh / 3.6, 0.001,
                       0.0);
        measures.initialize(halftruck::kWeightingWk, 0.001, 1000);
        for (int i = 0; i < kSteps; ++i) {
            sim.step();
            measures.push(sim.current().comfort_acc_mps2);
        }
        benchmark::DoNotOptimize(measures.max_window_sum());
    }
    state.counters["steps_per_s"] = benchmark::Counter(
        static_cast<double>(kSteps) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_NonlinearHalfSine(benchmark::State& state) {
    run_steps(state, ModelFeatures::nonlinear(), RoadSource<double>::half_sine(0.2, 1.0, 1.0), 30.0);
}
void BM_LinearHalfSine(benchmark::State& state) {
    run_steps(state, ModelFeatures::linear(), RoadSource<double>::half_sine(0.2, 1.0, 1.0), 30.0);
}
void BM_NonlinearProfile(benchmark::State& state) {
    // 200 m of a wavy profile at 5 cm spacing: the binary search over 4001 samples.
    static std::vector<double> x, r;
    if (x.empty()) {
        for (int i = 0; i <= 4000; ++i) {
            x.push_back(0.05 * i);
            r.push_back(0.01 * std::sin(0.7 * x.back()) + 0.004 * std::sin(3.1 * x.back()));
        }
    }
    run_steps(state, ModelFeatures::nonlinear(),
              RoadSource<double>::profile({x.data(), x.size()}, {r.data(), r.size()}), 72.0);
}

void BM_NonlinearHalfSineFloat(benchmark::State& state) {
    run_steps<float>(state, ModelFeatures::nonlinear(), RoadSource<float>::half_sine(0.2f, 1.0, 1.0), 30.0);
}

// Fixed point as an ECU without an FPU runs it (saturating; no counter to feed).
using Fixed = halftruck::FixedScalar<>;
void BM_NonlinearHalfSineFixed(benchmark::State& state) {
    run_steps<Fixed>(
        state, ModelFeatures::nonlinear(),
        RoadSource<Fixed>::half_sine(halftruck::lit<halftruck::Quantities<Fixed>::length>(0.2), 1.0, 1.0),
        30.0);
}
void BM_LinearHalfSineFixed(benchmark::State& state) {
    run_steps<Fixed>(
        state, ModelFeatures::linear(),
        RoadSource<Fixed>::half_sine(halftruck::lit<halftruck::Quantities<Fixed>::length>(0.2), 1.0, 1.0),
        30.0);
}

void BM_NonlinearHalfSineWk(benchmark::State& state) {
    run_weighted_steps(state, RoadSource<double>::half_sine(0.2, 1.0, 1.0), 30.0);
}
void BM_NonlinearHalfSineFloatWk(benchmark::State& state) {
    run_weighted_steps<float>(state, RoadSource<float>::half_sine(0.2f, 1.0, 1.0), 30.0);
}
void BM_NonlinearHalfSineFixedWk(benchmark::State& state) {
    run_weighted_steps<Fixed>(
        state,
        RoadSource<Fixed>::half_sine(halftruck::lit<halftruck::Quantities<Fixed>::length>(0.2), 1.0, 1.0),
        30.0);
}

BENCHMARK(BM_NonlinearHalfSine)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NonlinearHalfSineWk)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NonlinearHalfSineFloatWk)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NonlinearHalfSineFixedWk)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NonlinearHalfSineFloat)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NonlinearHalfSineFixed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LinearHalfSineFixed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LinearHalfSine)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NonlinearProfile)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
