// Real-time factor of `halftruck replay` (simulated time / wall time) on the
// bundled demo route and drive, for each scalar, and the look-ahead's cost.
#include <benchmark/benchmark.h>

#include <string>

#include "replay/drive_file.hpp"
#include "replay/replay_run.hpp"
#include "road/road_file.hpp"
#include "road/route_table.hpp"

namespace {

using namespace halftruck::host;

const std::string kData = HALFTRUCK_DATA_DIR;

void replay(benchmark::State& state, Scalar scalar) {
    static const RoadFile road = read_road_file(kData + "/routes/demo_route.csv", {});
    static const RouteTable route = RouteTable::from_profile(road.profile, "demo_route.csv");
    static const Drive drive = read_drive_file(kData + "/routes/demo_drive.csv");
    ReplayConfig config;
    config.params = halftruck::damped_example_truck();
    config.scalar = scalar;
    ReplaySummary s;
    for (auto _ : state) {
        s = run_replay(route, drive, config, {});
        benchmark::DoNotOptimize(s.warnings);
    }
    state.counters["realtime_factor"] = s.realtime_factor;
    state.counters["drive_s"] = s.duration_s;
    state.counters["model_steps"] = static_cast<double>(s.total_steps);
    state.counters["windows"] = static_cast<double>(s.windows_searched);
    state.counters["steps_per_window"] =
        static_cast<double>(s.total_steps - s.ticks) / static_cast<double>(s.windows_searched);
    state.counters["warnings"] = static_cast<double>(s.warnings);
}

void BM_ReplayDemoDouble(benchmark::State& state) {
    replay(state, Scalar::double_precision);
}
void BM_ReplayDemoFloat(benchmark::State& state) {
    replay(state, Scalar::single_precision);
}

void BM_ReplayDemoFixed(benchmark::State& state) {
    replay(state, Scalar::fixed_point);
}

BENCHMARK(BM_ReplayDemoDouble)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ReplayDemoFloat)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ReplayDemoFixed)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
