// Routes and drives for the monitor's tests: a compact route built from a
// height function, and a loop that drives the monitor tick by tick.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "halftruck/monitor/comfort_monitor.hpp"

namespace halftruck::test_support {

// A route of `length_m` at 5 cm, 0.1 mm counts, from the height function.
struct TestRoute {
    std::vector<std::int16_t> counts;
    CompactRoute route{};

    TestRoute(double length_m, const std::function<double(double)>& height_m) {
        const auto n = static_cast<std::size_t>(length_m / 0.05 + 0.5) + 1;
        for (std::size_t i = 0; i < n; ++i)
            counts.push_back(
                static_cast<std::int16_t>(std::lround(height_m(0.05 * static_cast<double>(i)) / 1e-4)));
        route.counts = counts.data();
        route.count = counts.size();
        route.spacing_m = 0.05;
        route.quantum_m = 1e-4;
    }
    TestRoute(const TestRoute&) = delete;
};

// A half-sine hump of height h and length l starting at x0.
inline std::function<double(double)> hump(double h, double l, double x0) {
    return [=](double x) {
        return x >= x0 && x <= x0 + l ? h * std::sin(3.14159265358979323846 * (x - x0) / l) : 0.0;
    };
}

using Monitor = ComfortMonitor<double>;

struct Tick {
    MonitorInputs in;
    MonitorOutputs out;
};

// Drives the monitor at 1 kHz for `seconds`, the bus frame advancing every
// 10 ms; `shape` may edit each tick's inputs (speed profile, faults).
template <typename M>
std::vector<MonitorOutputs> drive(M& m, double seconds,
                                  const std::function<void(std::uint64_t tick, MonitorInputs&)>& shape) {
    std::vector<MonitorOutputs> log;
    const auto ticks = static_cast<std::uint64_t>(seconds * 1000.0 + 0.5);
    for (std::uint64_t t = 0; t < ticks; ++t) {
        MonitorInputs in;
        in.time_us = t * 1000;
        in.speed_valid = true;
        in.speed_frame = static_cast<std::uint32_t>(t / 10);
        shape(t, in);
        log.push_back(m.step(in));
    }
    return log;
}

template <typename M = Monitor>
std::unique_ptr<M> monitor_on(const TestRoute& r,
                              const MonitorCalibration& cal,  // kept by address
                              const VehicleParams& truck = damped_example_truck()) {
    auto m = std::make_unique<M>();
    m->initialize(truck, ModelFeatures::nonlinear(), r.route, cal);
    return m;
}

}  // namespace halftruck::test_support
