// The core and the platform seam used in one scalar family, so that static
// analysis (scripts/lib/static_analysis.sh) checks the template code as the
// tool and the ECUs instantiate it, not only its declarations: the core is
// header-only, and a template nobody instantiates is barely analysed.
// Included by core_double.cpp, core_float.cpp and core_fixed.cpp; never run.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/halftruck.hpp"
#include "halftruck/platform/can/j1939_node.hpp"
#include "halftruck/platform/controller_loop.hpp"
#include "halftruck/platform/controller_platform.hpp"

namespace halftruck::static_analysis {

// What a run's results sum to, so nothing is discarded unused.
struct Tally {
    double sum = 0.0;
    std::uint64_t count = 0;
    void add(double v) { sum += v; }
    void add(bool b) { count += b ? 1U : 0U; }
};

template <typename S>
void use_simulation(const VehicleParams& params, const RoadSource<S>& road, Tally& t) {
    RideSimulation<S> sim;
    const SimSetup setup = sim.initialize(params, ModelFeatures::nonlinear(), road, 20.0 / 3.6, 0.001, 0.0);
    t.add(setup.ok());
    for (int i = 0; i < 10; ++i) sim.step();
    t.add(as_double(sim.current().comfort_acc_mps2));
}

template <typename S, std::size_t Iso>
void use_search(const VehicleParams& params, const RoadSource<S>& road, const MetricConfig& metric,
                Tally& t) {
    ComfortLimitSearch<S, kEcuRmsCapacity, Iso> search;
    const LimitSearchConfig config{};
    LimitStatus s = Iso > 0 ? search.start(params, ModelFeatures::nonlinear(), road, config, metric)
                            : search.start(params, ModelFeatures::nonlinear(), road, config);
    while (s == LimitStatus::running) s = search.run(1000);
    t.add(search.limit_kmh());
    t.add(search.first_over_kmh());
    t.add(search.current_run().peak_level());
}

template <typename S>
void use_vibration(Tally& t) {
    WholeBodyVibration<S, 1000> wbv;
    t.add(wbv.initialize(kWeightingWk, 0.001, 1000) == WeightingStatus::ok);
    using G = typename Quantities<S>::accel;
    for (int i = 0; i < 10; ++i) t.add(as_double(wbv.push(lit<G>(0.01 * i))));
    t.add(wbv.aw_mps2());
    t.add(wbv.mtvv_mps2());
    t.add(wbv.vdv_mps175());
    t.add(wbv.crest_factor());
}

template <typename S, typename Bus>
void use_monitor(ControllerPlatform& platform, Bus* bus, const VehicleParams& params,
                 const CompactRoute& route, const MonitorCalibration& cal, const std::uint8_t* map,
                 std::size_t map_bytes, Tally& t) {
    using Monitor = ComfortMonitor<S>;
    static Monitor monitor;  // as on the ECU: static storage, too big for a stack
    ControllerLoop<Monitor, Bus> loop(platform, monitor);
    t.add(loop.initialize(params, ModelFeatures::nonlinear(), route, cal).ok());
    t.add(monitor.attach_map(map, map_bytes) == MapStatus::ok);
    if (bus != nullptr) loop.attach_bus(*bus);
    while (loop.step()) t.add(monitor.outputs().limit_ahead_kmh);
    t.add(monitor.sustained_speed_kmh());
}

// Everything above, in the scalar family S.
template <typename S>
double use_core(ControllerPlatform& platform, const CompactRoute& route, const std::uint8_t* map,
                std::size_t map_bytes) {
    Tally t;
    const VehicleParams params = damped_example_truck();
    using L = typename Quantities<S>::length;
    const RoadSource<S> hump = RoadSource<S>::half_sine(lit<L>(0.06), 10.0, 1.0);
    const RoadSource<S> window =
        RoadSource<S>::route(&route, Position<S>(route.begin_m), Position<S>(route.begin_m + 50.0));
    use_simulation(params, hump, t);
    use_simulation(params, window, t);
    use_search<S, 0>(params, hump, MetricConfig{}, t);
    use_search<S, 1000>(params, window, MetricConfig{ComfortMetric::iso2631, kIsoComfortLimitMps2}, t);
    use_vibration<S>(t);
    use_monitor<S, NoBus>(platform, nullptr, params, route, kDefaultMonitorCalibration, map, map_bytes, t);
    j1939::Node node;
    use_monitor<S, j1939::Node>(platform, &node, params, route, kDefaultMonitorCalibration, map, map_bytes,
                                t);
    return t.sum + static_cast<double>(t.count);
}

}  // namespace halftruck::static_analysis
