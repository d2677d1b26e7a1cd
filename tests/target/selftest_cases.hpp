// The cases the emulated ECU runs and the host computes golden values for:
// the same code on both sides, so the golden file says what the core computes.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/limit/comfort_limit_search.hpp"
#include "halftruck/model/ride_simulation.hpp"
#include "halftruck/model/run_length.hpp"
#include "halftruck/scalar/quantities.hpp"

namespace halftruck::selftest {

// The fixed-point family the targets run: saturating (an ECU has no one to trap to).
using TargetFixed = FixedScalar<SaturateOnOverflow>;

inline constexpr int kTraceEvery = 100;  // one sample of the trace every 100 steps (0.1 s)
inline constexpr int kTraceMax = 64;

enum class TraceRoad { half_sine, trapezoid, profile };

struct TraceCase {
    const char* name;
    bool damped_truck;
    TraceRoad road;
    double height_m, length_m, speed_kmh;  // of the obstacle; a profile's are its own
};

// A smooth case (every wheel keeps contact) and a rough one (wheels leave the
// road, bump stops strike).
inline constexpr TraceCase kTraceCases[] = {
    {"damped truck, half-sine 0.06 m x 10 m at 30 km/h", true, TraceRoad::half_sine, 0.06, 10.0, 30.0},
    {"paper truck, half-sine 0.1 m x 1 m at 60 km/h", false, TraceRoad::half_sine, 0.1, 1.0, 60.0},
    {"damped truck, 20 m recorded profile at 40 km/h", true, TraceRoad::profile, 0.0, 0.0, 40.0},
};
inline constexpr int kTraceCaseCount = 3;

// A recorded profile as an ECU holds one: 20 m at 5 cm of a few millimetres of
// unevenness, from integer arithmetic only (the same numbers on every machine).
inline constexpr int kProfileSamples = 401;
template <typename S>
struct TraceProfile {
    double distance_m[kProfileSamples];
    typename Quantities<S>::length elevation_m[kProfileSamples];
    TraceProfile() {
        std::uint32_t state = 12345u;
        double z = 0.0;
        for (int i = 0; i < kProfileSamples; ++i) {
            state = state * 1664525u + 1013904223u;  // a linear congruential step
            const double u = static_cast<double>(state >> 8) / 16777216.0 - 0.5;  // in [-0.5, 0.5)
            z = 0.8 * z + 0.004 * u;
            distance_m[i] = 0.05 * i;
            elevation_m[i] = lit<typename Quantities<S>::length>(z);
        }
    }
};

template <typename S>
const TraceProfile<S>& trace_profile() {
    static const TraceProfile<S> p;  // static storage, as firmware keeps a road
    return p;
}

template <typename S>
RoadSource<S> road_of(const TraceCase& c) {
    using L = typename Quantities<S>::length;
    switch (c.road) {
        case TraceRoad::half_sine:
            return RoadSource<S>::half_sine(lit<L>(c.height_m), c.length_m, 1.0);
        case TraceRoad::trapezoid:
            return RoadSource<S>::trapezoid(lit<L>(c.height_m), c.length_m, c.length_m / 3.0, 1.0);
        case TraceRoad::profile:
            break;
    }
    const TraceProfile<S>& p = trace_profile<S>();
    return RoadSource<S>::profile({p.distance_m, kProfileSamples}, {p.elevation_m, kProfileSamples});
}

// The comfort-point acceleration every kTraceEvery steps over the spec's default
// run; returns the number of samples written. A fixed-point sample is exact in
// double (a 32-bit raw value over a power of two), so fixed traces compare bit for bit.
template <typename S>
int trace(const TraceCase& c, RideSimulation<S>& sim, double (&out)[kTraceMax]) {
    const VehicleParams p = c.damped_truck ? damped_example_truck() : paper_truck();
    const RoadSource<S> road = road_of<S>(c);
    if (!sim.initialize(p, ModelFeatures::nonlinear(), road, c.speed_kmh / 3.6, 0.001, 0.0).ok()) return -1;
    const double steps = run_steps(default_duration_s(road, p.wheelbase_m(), c.speed_kmh / 3.6, 0.0), 0.001);
    int count = 0;
    for (long n = 0; n <= static_cast<long>(steps) && count < kTraceMax; ++n) {
        if (n % kTraceEvery == 0) out[count++] = as_double(sim.current().comfort_acc_mps2);
        sim.step();
    }
    return count;
}

// The comfort limit of the gentle hump for the damped truck, in slices of 1000 steps.
template <typename S, std::size_t Capacity>
double hump_limit_kmh(ComfortLimitSearch<S, Capacity>& search) {
    static const VehicleParams truck = damped_example_truck();  // the search keeps it by address
    search.start(truck, ModelFeatures::nonlinear(),
                 RoadSource<S>::half_sine(lit<typename Quantities<S>::length>(0.06), 10.0, 1.0),
                 LimitSearchConfig{});
    while (search.run(1000) == LimitStatus::running) {
    }
    return search.status() == LimitStatus::found ? search.limit_kmh() : -1.0;
}

}  // namespace halftruck::selftest
