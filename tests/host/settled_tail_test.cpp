// When a run's tail may end early (settled_tail.hpp): the energy bound against
// every later sample of the core's own runs, and the limit search with and
// without it.
//
// The bound is a continuous-time argument applied to Runge-Kutta steps; the
// search takes it kMargin (2) times over. So the test asks it to hold with no
// margin at all: on every run below, at every step once both wheels are on
// level road, A(E)^2 at least the largest square of the comfort point's
// acceleration at any later step, over the run's tail and 3 s more.
#include "lanes/settled_tail.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "halftruck/model/ride_simulation.hpp"
#include "halftruck/model/run_length.hpp"
#include "lanes/batched_limit.hpp"
#include "ride/ride_run.hpp"

namespace halftruck::host {
namespace {

template <typename S>
struct TailCase {
    std::string name;
    VehicleParams truck;
    ModelFeatures features;
    RoadSource<S> road;
    double speed_kmh;
};

// The smallest ratio of the bound to the largest later square over the tail.
template <typename S>
double smallest_bound_ratio(const TailCase<S>& c) {
    SettledTail tail;
    EXPECT_TRUE(tail.setup(c.truck, c.features));
    double level_from_m = 0.0, level_m = 0.0;
    EXPECT_TRUE(SettledTail::level_from(c.road, level_from_m, level_m));
    const double dt = 0.001, speed_mps = c.speed_kmh / 3.6, start_m = default_start_m(c.road);
    RideSimulation<S> sim;
    EXPECT_TRUE(sim.initialize(c.truck, c.features, c.road, speed_mps, dt, start_m).ok());
    const std::uint64_t from = SettledTail::level_from_steps(level_from_m, c.truck.wheelbase_m(), start_m, dt,
                                                             speed_mps, kMaxRunSteps);
    const double duration = default_duration_s(c.road, c.truck.wheelbase_m(), speed_mps, start_m) + 3.0;
    const auto steps = static_cast<std::uint64_t>(run_steps(duration, dt));
    std::vector<double> bound, square;
    for (std::uint64_t n = 1; n <= steps; ++n) {
        sim.step();
        if (n < from) continue;
        EXPECT_GE(static_cast<double>(sim.rear_x_m()), level_from_m) << c.name << ": the level road's start";
        bound.push_back(tail.acc_square_bound(tail.energy_j(tail_state(sim.state()), level_m)));
        const auto acc = static_cast<double>(sim.current().comfort_acc_mps2);
        square.push_back(acc * acc);
    }
    double later = 0.0, smallest = HUGE_VAL;
    for (std::size_t i = bound.size(); i-- > 0;) {
        if (i + 1 < square.size()) later = std::max(later, square[i + 1]);
        if (later > 0.0) smallest = std::min(smallest, bound[i] / later);
    }
    EXPECT_FALSE(bound.empty()) << c.name;
    return smallest;
}

template <typename S>
std::vector<TailCase<S>> tail_cases() {
    const auto h = [](double m) { return lit<typename Quantities<S>::length>(m); };
    const VehicleParams damped = damped_example_truck(), paper = paper_truck();
    const ModelFeatures nl = ModelFeatures::nonlinear(), linear = ModelFeatures::linear();
    VehicleParams off_cg = damped;  // a seat ahead of and above the CG
    off_cg.comfort_point_x_m = 2.5;
    off_cg.comfort_point_z_m = 1.0;
    VehicleParams mounts = damped;  // mounts off the CG's height: small angles only
    mounts.front_mount_z_m = 0.3;
    mounts.rear_mount_z_m = -0.2;
    ModelFeatures small_angle = nl;
    small_angle.large_angle = false;
    const RoadSource<S> hump = RoadSource<S>::half_sine(h(0.06), 10.0, 1.0);
    std::vector<TailCase<S>> cases;
    for (double v : {5.0, 15.0, 25.0, 40.0, 90.0})
        cases.push_back({"damped truck, hump 0.06 x 10 m, " + std::to_string(static_cast<int>(v)) + " km/h",
                         damped, nl, hump, v});
    cases.push_back({"paper truck (under 1 % damped), the hump at 25 km/h", paper, nl, hump, 25.0});
    cases.push_back({"paper truck, half-sine 0.1 x 1 m at 30 km/h: wheels off the road", paper, nl,
                     RoadSource<S>::half_sine(h(0.1), 1.0, 1.0), 30.0});
    cases.push_back({"damped truck, half-sine 0.25 x 2 m at 40 km/h: bump stops and lift-off", damped, nl,
                     RoadSource<S>::half_sine(h(0.25), 2.0, 1.0), 40.0});
    cases.push_back({"linear model, the hump at 25 km/h", damped, linear, hump, 25.0});
    cases.push_back({"a comfort point 2.5 m ahead, 1 m up, the hump at 25 km/h", off_cg, nl, hump, 25.0});
    cases.push_back(
        {"small angles, mounts off the CG's height, the hump at 25 km/h", mounts, small_angle, hump, 25.0});
    cases.push_back({"damped truck, trapezoid 0.1 x 3 m at 60 km/h", damped, nl,
                     RoadSource<S>::trapezoid(h(0.1), 3.0, 1.0, 1.0), 60.0});
    return cases;
}

TEST(SettledTail, BoundsEveryLaterAccelerationOnceTheRoadIsLevel) {
    for (const TailCase<double>& c : tail_cases<double>()) {
        const double ratio = smallest_bound_ratio(c);
        EXPECT_GE(ratio, 1.0) << c.name;
        std::printf("  %-80s bound / later max >= %.1f\n", c.name.c_str(), ratio);
    }
}

// The float lanes' and float core runs' trajectories are float's: the bound,
// worked out in double from their state, holds for them too.
TEST(SettledTail, BoundsEveryLaterAccelerationOfAFloatRun) {
    for (const TailCase<float>& c : tail_cases<float>()) {
        const double ratio = smallest_bound_ratio(c);
        EXPECT_GE(ratio, 1.0) << c.name << ", float";
        std::printf("  %-80s float: >= %.1f\n", c.name.c_str(), ratio);
    }
}

// A profile that ends 5 cm higher than it starts: the level road is there,
// and the equilibrium the energy is measured from rises with it.
TEST(SettledTail, ARoadThatEndsHigherIsLevelAtItsLastHeight) {
    const std::vector<double> x = {0.0, 10.0, 12.0, 30.0};
    const std::vector<double> r = {0.0, 0.0, 0.05, 0.05};
    const RoadSource<double> step_up =
        RoadSource<double>::profile({x.data(), x.size()}, {r.data(), r.size()});
    double from_m = 0.0, level_m = 0.0;
    ASSERT_TRUE(SettledTail::level_from(step_up, from_m, level_m));
    EXPECT_EQ(from_m, 30.0);
    EXPECT_EQ(level_m, 0.05);
    const double ratio =
        smallest_bound_ratio(TailCase<double>{"damped truck, 5 cm step up at 30 km/h", damped_example_truck(),
                                              ModelFeatures::nonlinear(), step_up, 30.0});
    EXPECT_GE(ratio, 1.0);
    // At rest on the higher road the truck has no energy left above it.
    SettledTail tail;
    ASSERT_TRUE(tail.setup(damped_example_truck(), ModelFeatures::nonlinear()));
    const TailState raised{0.05, 0.0, 0.05, 0.05, 0.0, 0.0, 0.0, 0.0};
    EXPECT_NEAR(tail.energy_j(raised, 0.05), 0.0, 1e-9);
    EXPECT_GT(tail.energy_j(raised, 0.0), 1.0);  // measured from the lower road it has plenty
}

TEST(SettledTail, WhereTheRoadIsLevelForGood) {
    double from_m = -1.0, level_m = -1.0;
    ASSERT_TRUE(SettledTail::level_from(RoadSource<double>::half_sine(0.06, 10.0, 1.0), from_m, level_m));
    EXPECT_EQ(from_m, 11.0);  // the hump's end
    EXPECT_EQ(level_m, 0.0);
    ASSERT_TRUE(SettledTail::level_from(RoadSource<double>::flat(), from_m, level_m));
    EXPECT_EQ(level_m, 0.0);
    // A profile seen on its run-out grade is level only kRunOutM beyond its end.
    const std::vector<double> x = {0.0, 10.0}, r = {0.0, 0.1};
    RoadSource<double> graded = RoadSource<double>::profile({x.data(), x.size()}, {r.data(), r.size()});
    graded.with_run_out_grade(0.01);
    ASSERT_TRUE(SettledTail::level_from(graded, from_m, level_m));
    EXPECT_EQ(from_m, 10.0 + RoadSource<double>::kRunOutM);
    EXPECT_NEAR(level_m, 0.1 + 0.01 * RoadSource<double>::kRunOutM, 1e-12);
}

TEST(SettledTail, ALargeAngleTruckWithMountsOffTheCgHeightIsNeverSettled) {
    VehicleParams mounts = damped_example_truck();
    mounts.front_mount_z_m = 0.3;
    SettledTail tail;
    EXPECT_FALSE(tail.setup(mounts, ModelFeatures::nonlinear()));
    EXPECT_FALSE(tail.usable());
}

TEST(SettledTail, ARunWithNoPeakYetOrAStateGoneBadNeverSettles) {
    SettledTail tail;
    ASSERT_TRUE(tail.setup(damped_example_truck(), ModelFeatures::nonlinear()));
    EXPECT_FALSE(tail.settled(0.0, 0.0, 0.0, 1000, 1000, 1e-16));
    EXPECT_TRUE(tail.settled(0.0, 1.0, 0.0, 1000, 1000, 1e-16));
    // A window still over its peak's share, or energy enough to reach it, does not.
    EXPECT_FALSE(tail.settled(1.0, 1.0, 0.0, 1000, 1000, 1e-16));
    EXPECT_FALSE(tail.settled(0.5, 1.0, 1.0, 1000, 1000, 1e-16));
    // A NaN in the state (so in its energy or its window's sum) or an infinite energy.
    EXPECT_FALSE(tail.settled(0.0, 1.0, __builtin_nan(""), 1000, 1000, 1e-16));
    EXPECT_FALSE(tail.settled(__builtin_nan(""), 1.0, 0.0, 1000, 1000, 1e-16));
    EXPECT_FALSE(tail.settled(0.0, 1.0, HUGE_VAL, 1000, 1000, 1e-16));
    const TailState bad{__builtin_nan(""), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    EXPECT_FALSE(tail.settled(0.0, 1.0, tail.energy_j(bad, 0.0), 1000, 1000, 1e-16));
}

// The search with settling and without: the same answer, runs and steps,
// and the steps settled not run.
TEST(SettledTail, TheSearchGivesTheSameAnswerInFewerSteps) {
    const RoadSource<double> hump = RoadSource<double>::half_sine(0.06, 10.0, 1.0);
    for (unsigned threads : {1u, 2u}) {
        BatchedLimit settled, whole;
        ASSERT_TRUE(batched_limit_search<double>(damped_example_truck(), ModelFeatures::nonlinear(), hump,
                                                 LimitSearchConfig{}, SpeedBand{}, threads, settled, true));
        ASSERT_TRUE(batched_limit_search<double>(damped_example_truck(), ModelFeatures::nonlinear(), hump,
                                                 LimitSearchConfig{}, SpeedBand{}, threads, whole, false));
        EXPECT_EQ(settled.status, whole.status);
        EXPECT_EQ(settled.limit_kmh, whole.limit_kmh);
        EXPECT_EQ(settled.rcl_at_limit_db, whole.rcl_at_limit_db);
        EXPECT_EQ(settled.first_over_kmh, whole.first_over_kmh);
        EXPECT_EQ(settled.runs, whole.runs);
        EXPECT_EQ(settled.steps, whole.steps);
        EXPECT_EQ(whole.settled_steps, 0u);
        // A tenth of the hump's steps at least: every comfortable run's tail
        // is 3 s, and the truck is still within a bound of its peak for about
        // 1.5 s of it.
        EXPECT_GT(settled.settled_steps, settled.steps / 10) << threads << " threads";
    }
    // Judged by ISO 2631-1 the ring holds Wk(acc), which the bound does not cover.
    LimitSearchConfig iso;
    iso.metric = {ComfortMetric::iso2631, kIsoComfortLimitMps2};
    BatchedLimit weighted;
    ASSERT_TRUE(batched_limit_search<double>(damped_example_truck(), ModelFeatures::nonlinear(), hump, iso,
                                             SpeedBand{}, 2, weighted));
    EXPECT_EQ(weighted.settled_steps, 0u);
}

}  // namespace
}  // namespace halftruck::host
