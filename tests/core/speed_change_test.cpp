// Spec sections 8 and 9: the speed is held constant within one integration step and
// may change between steps; every RK4 stage sees the road at its own time and
// position, and the road's rate under a wheel is r_dot = v r'(x) with the step's v.
#include <gtest/gtest.h>

#include <cmath>

#include "halftruck/model/ride_simulation.hpp"

namespace halftruck {
namespace {

// Where the front axle is after `steps` steps of h at v from 0, on the positions'
// grid with its fraction of a unit (road_position.hpp), as the core keeps it.
struct GridPlace {
    RoadPosition x{};
    std::uint32_t fraction = 0;
};
GridPlace after_steps(int steps, double v, double h) {
    GridPlace p;
    const FineDistance d = fine_distance(h * v);
    for (int i = 0; i < steps; ++i) p.x = advanced_by(p.x, p.fraction, d);
    return p;
}

// One RK4 step written out from the spec, at constant speed v from front position x:
// the stages at x + h v / 2 and x + h v, on the grid as the core puts them.
VehicleState<double> reference_step(const HalfTruckModel<double>& model, const RoadSource<double>& road,
                                    const VehicleState<double>& y, GridPlace x, double v, double h) {
    const RoadPosition b(model.wheelbase_m());
    auto rate = [&](const VehicleState<double>& s, RoadPosition front_x) {
        return model
            .evaluate(s, road.at(static_cast<double>(front_x)), road.at(static_cast<double>(front_x - b)), v)
            .rate;
    };
    const FineDistance step = fine_distance(h * v);
    std::uint32_t mid_fraction = x.fraction, end_fraction = x.fraction;
    const RoadPosition mid = advanced_by(x.x, mid_fraction, half_of(step));
    const RoadPosition end = advanced_by(x.x, end_fraction, step);
    const StateRate<double> k1 = rate(y, x.x);
    const StateRate<double> k2 = rate(advanced(y, k1, 0.5 * h), mid);
    const StateRate<double> k3 = rate(advanced(y, k2, 0.5 * h), mid);
    const StateRate<double> k4 = rate(advanced(y, k3, h), end);
    auto w = [](double a, double bb, double c, double d) { return a + 2.0 * (bb + c) + d; };
    const StateRate<double> k{
        w(k1.z, k2.z, k3.z, k4.z),         w(k1.theta, k2.theta, k3.theta, k4.theta),
        w(k1.zf, k2.zf, k3.zf, k4.zf),     w(k1.zr, k2.zr, k3.zr, k4.zr),
        w(k1.vz, k2.vz, k3.vz, k4.vz),     w(k1.vtheta, k2.vtheta, k3.vtheta, k4.vtheta),
        w(k1.vzf, k2.vzf, k3.vzf, k4.vzf), w(k1.vzr, k2.vzr, k3.vzr, k4.vzr)};
    return advanced(y, k, h / 6.0);
}

// Same arithmetic in the same order as the core's step: agreement to rounding, ~1e-16 of
// the state's O(0.1) components. 1e-12 absolute; the error looked for is ~1e-5 m/s.
constexpr double kSpeedChangeTol = 1e-12;

void expect_same(const VehicleState<double>& a, const VehicleState<double>& b) {
    EXPECT_NEAR(a.z_m, b.z_m, kSpeedChangeTol);
    EXPECT_NEAR(a.theta_rad, b.theta_rad, kSpeedChangeTol);
    EXPECT_NEAR(a.zf_m, b.zf_m, kSpeedChangeTol);
    EXPECT_NEAR(a.zr_m, b.zr_m, kSpeedChangeTol);
    EXPECT_NEAR(a.vz_mps, b.vz_mps, kSpeedChangeTol);
    EXPECT_NEAR(a.vtheta_radps, b.vtheta_radps, kSpeedChangeTol);
    EXPECT_NEAR(a.vzf_mps, b.vzf_mps, kSpeedChangeTol);
    EXPECT_NEAR(a.vzr_mps, b.vzr_mps, kSpeedChangeTol);
}

class SpeedChange : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(sim_.initialize(paper_truck(), ModelFeatures::linear(), road_, 5.0, h_, 0.0).ok());
        for (int i = 0; i < 300; ++i) sim_.step();  // front axle 0.5 m onto the bump's rising flank
    }
    const RoadSource<double> road_ = RoadSource<double>::half_sine(0.05, 4.0, 1.0);
    const double h_ = 1e-3;
    RideSimulation<double> sim_;
};

// Control: at constant speed the core's step is exactly the spec's RK4 step.
TEST_F(SpeedChange, ConstantSpeedStepIsTheSpecStep) {
    const VehicleState<double> expected =
        reference_step(sim_.model(), road_, sim_.state(), after_steps(300, 5.0, h_), 5.0, h_);
    sim_.step();
    expect_same(sim_.state(), expected);
}

// After set_speed_mps(10) the next step must be a step at 10 m/s throughout. The tire
// damping's share of the road rate, c_t v r'(x), makes a stale speed visible.
TEST_F(SpeedChange, StepAfterASpeedChangeUsesTheNewSpeedInEveryStage) {
    const VehicleState<double> expected =
        reference_step(sim_.model(), road_, sim_.state(), after_steps(300, 5.0, h_), 10.0, h_);
    sim_.set_speed_mps(10.0);
    sim_.step();
    expect_same(sim_.state(), expected);
}

// The rates reported for the current state follow the speed in use (the axles' rates
// hold the tire damping's c_t v r'(x)).
TEST_F(SpeedChange, CurrentEvaluationFollowsTheNewSpeed) {
    sim_.set_speed_mps(10.0);
    const ModelEvaluation<double> fresh =
        sim_.model().evaluate(sim_.state(), sim_.road_front(), sim_.road_rear(), 10.0);
    EXPECT_NEAR(sim_.current().rate.vzf, fresh.rate.vzf, kSpeedChangeTol);
    EXPECT_NEAR(sim_.current().rate.vzr, fresh.rate.vzr, kSpeedChangeTol);
}

}  // namespace
}  // namespace halftruck
