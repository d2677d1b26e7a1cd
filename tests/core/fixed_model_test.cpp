// The whole core in fixed point: deterministic to the bit, saturating (and
// counting) rather than misbehaving on an input far beyond its formats, and
// refusing a truck whose coefficients do not fit. Run under UBSan and ASan in
// the sanitizer build, so "no undefined behaviour" is checked, not assumed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "halftruck/comfort/comfort_run.hpp"
#include "halftruck/model/ride_simulation.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "halftruck/scalar/quantities.hpp"

namespace halftruck {
namespace {

struct TestSaturations {
    static inline std::uint64_t count = 0;
    static void add() { ++count; }
};
using CountedModelScalar = FixedScalar<CountSaturations<TestSaturations>>;

struct AbortOnOverflow {
    static void overflow(const char* operation, double a, double b) {
        std::fprintf(stderr, "fixed-point overflow in '%s' of %g and %g\n", operation, a, b);
        std::abort();
    }
};
using TrappingModelScalar = FixedScalar<TrapOnOverflow<AbortOnOverflow>>;

template <typename S>
RoadSource<S> road(double height_m, double length_m, double ramp_m) {
    return RoadSource<S>::trapezoid(lit<typename Quantities<S>::length>(height_m), length_m, ramp_m, 1.0);
}

// Every raw value of state and output, step by step.
template <typename S>
std::vector<std::int64_t> trace(double height_m, double speed_kmh, int steps) {
    RideSimulation<S> sim;
    EXPECT_TRUE(sim.initialize(damped_example_truck(), ModelFeatures::nonlinear(),
                               road<S>(height_m, 0.3, 0.05), speed_kmh / 3.6, 0.001, 0.0)
                    .ok());
    std::vector<std::int64_t> bits;
    for (int i = 0; i < steps; ++i) {
        sim.step();
        const auto& y = sim.state();
        for (std::int64_t v :
             {std::int64_t{y.z_m.raw()}, std::int64_t{y.theta_rad.raw()}, std::int64_t{y.zf_m.raw()},
              std::int64_t{y.zr_m.raw()}, std::int64_t{y.vz_mps.raw()}, std::int64_t{y.vtheta_radps.raw()},
              std::int64_t{y.vzf_mps.raw()}, std::int64_t{y.vzr_mps.raw()},
              std::int64_t{sim.current().comfort_acc_mps2.raw()}})
            bits.push_back(v);
    }
    return bits;
}

TEST(FixedModel, SameInputsGiveTheSameBitsRunAfterRun) {
    const auto first = trace<CountedModelScalar>(0.1, 60.0, 3000);
    const auto second = trace<CountedModelScalar>(0.1, 60.0, 3000);
    ASSERT_EQ(first.size(), second.size());
    EXPECT_EQ(first, second);
    // And the run moved: a trace of zeros would pass the comparison trivially.
    std::int64_t largest = 0;
    for (std::int64_t v : first) largest = v > largest ? v : largest;
    EXPECT_GT(largest, 1 << 20);
}

// The extreme case: a 1 m step at 150 km/h drives the tire far beyond any
// format. The core must saturate, say so through the counter, and stay defined.
TEST(FixedModel, OneMetreStepAt150KmhSaturatesAndIsCounted) {
    TestSaturations::count = 0;
    ComfortRun<CountedModelScalar, 2048> run;
    ComfortRunConfig config;
    ASSERT_EQ(run.start(paper_truck(), ModelFeatures::nonlinear(), road<CountedModelScalar>(1.0, 5.0, 0.0),
                        150.0, config),
              ComfortRunStatus::ok);
    while (!run.finished()) run.advance(1000);
    EXPECT_GT(TestSaturations::count, 0u);
    // Saturated values sit on the rails, never wrap: the state stays in its formats.
    const auto& y = run.simulation().state();
    EXPECT_LE(std::fabs(as_double(y.zf_m)), Quantities<CountedModelScalar>::length::kMax);
    EXPECT_TRUE(std::isfinite(run.peak_rcl_db()));
}

TEST(FixedModel, TheSameCaseInDoubleStaysWithinNoFormat) {
    // What saturates above is the physics, not the code: double reaches wheel
    // accelerations beyond the +-4096 m/s^2 of the acceleration format.
    RideSimulation<double> sim;
    ASSERT_TRUE(sim.initialize(paper_truck(), ModelFeatures::nonlinear(), road<double>(1.0, 5.0, 0.0),
                               150.0 / 3.6, 0.001, 0.0)
                    .ok());
    double largest = 0.0;
    for (int i = 0; i < 1000; ++i) {
        sim.step();
        largest = std::max(largest, std::fabs(sim.current().rate.vzf));
    }
    EXPECT_GT(largest, Quantities<CountedModelScalar>::accel::kMax);
}

TEST(FixedModelDeathTest, TrapPolicyStopsTheModelAtItsFirstOverflow) {
    EXPECT_DEATH(
        {
            RideSimulation<TrappingModelScalar> sim;
            (void)sim.initialize(paper_truck(), ModelFeatures::nonlinear(),
                                 road<TrappingModelScalar>(1.0, 5.0, 0.0), 150.0 / 3.6, 0.001, 0.0);
            for (int i = 0; i < 2000; ++i) sim.step();
        },
        "fixed-point overflow in '");
}

TEST(FixedModel, TheHardestParityObstacleNeverTraps) {
    // The parity set's largest bump (0.2 m, lift-off and bump stops) at 90 km/h, every overflow fatal.
    RideSimulation<TrappingModelScalar> sim;
    ASSERT_TRUE(sim.initialize(damped_example_truck(), ModelFeatures::nonlinear(),
                               RoadSource<TrappingModelScalar>::half_sine(
                                   lit<Quantities<TrappingModelScalar>::length>(0.2), 1.0, 1.0),
                               90.0 / 3.6, 0.001, 0.0)
                    .ok());
    for (int i = 0; i < 4000; ++i) sim.step();
    EXPECT_GT(std::fabs(as_double(sim.current().comfort_acc_mps2)), 0.0);
}

TEST(FixedModel, RefusesATruckWhoseCoefficientsDoNotFitNamingTheParameter) {
    VehicleParams p = paper_truck();
    p.front_tire_stiffness_npm = 2e7;  // 2e7 / 600 kg = 33000 1/s^2, beyond the stiffness format's 16384
    HalfTruckModel<CountedModelScalar> model;
    const ParamCheck check = model.initialize(p, ModelFeatures::nonlinear());
    EXPECT_EQ(check.status, ParamStatus::outside_scalar_range);
    EXPECT_STREQ(check.key, "front_tire_stiffness_npm");
    EXPECT_FALSE(model.ok());
    // The same truck is fine in double.
    HalfTruckModel<double> wide;
    EXPECT_TRUE(wide.initialize(p, ModelFeatures::nonlinear()).ok());
}

}  // namespace
}  // namespace halftruck
