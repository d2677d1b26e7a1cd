// One truck on one road: the model, the classic 4th-order Runge-Kutta step
// (spec section 9) and the truck's position. One call to step() advances exactly
// one fixed step: four model evaluations, the first reused from the step before.
#pragma once

#include <cstdint>

#include "halftruck/half_truck_model.hpp"
#include "halftruck/road_source.hpp"
#include "halftruck/scalar_traits.hpp"
#include "halftruck/vehicle_state.hpp"

namespace halftruck {

enum class SimStatus {
    ok,
    invalid_params,
    invalid_road,
    step_not_positive,  // dt must be finite and > 0
    speed_not_valid,    // speed must be finite and >= 0
};

constexpr const char* describe(SimStatus s) {
    switch (s) {
        case SimStatus::ok:
            return "ok";
        case SimStatus::invalid_params:
            return "invalid vehicle parameters";
        case SimStatus::invalid_road:
            return "invalid road";
        case SimStatus::step_not_positive:
            return "the time step must be finite and greater than zero";
        case SimStatus::speed_not_valid:
            return "the speed must be finite and not negative";
    }
    return "unknown";
}

struct SimSetup {
    SimStatus status = SimStatus::ok;
    ParamCheck params{};
    RoadStatus road = RoadStatus::ok;
    constexpr bool ok() const { return status == SimStatus::ok; }
};

template <typename S>
class RideSimulation {
public:
    using P = Position<S>;
    using Q = Quantities<S>;
    using V = typename Q::velocity;
    using H = typename Q::time;

    // Starts at rest in static equilibrium with the front axle at start_m.
    SimSetup initialize(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
                        double speed_mps, double dt_s, double start_m) {
        ready_ = false;
        SimSetup setup{};
        setup.params = model_.initialize(params, features);
        if (!setup.params.ok()) {
            setup.status = SimStatus::invalid_params;
            return setup;
        }
        setup.road = road.check();
        if (setup.road != RoadStatus::ok) {
            setup.status = SimStatus::invalid_road;
            return setup;
        }
        if (!is_finite(dt_s) || !(dt_s > 0.0)) {
            setup.status = SimStatus::step_not_positive;
            return setup;
        }
        if (!in_range<V>(speed_mps) || speed_mps < 0.0 || !is_finite(start_m)) {
            setup.status = SimStatus::speed_not_valid;
            return setup;
        }
        road_ = road;
        dt_s_ = dt_s;
        if (!in_range<H>(dt_s)) {
            setup.status = SimStatus::step_not_positive;
            return setup;
        }
        h_ = lit<H>(dt_s);
        half_h_ = lit<H>(0.5 * dt_s);
        sixth_h_ = lit<H>(dt_s / 6.0);
        speed_mps_ = lit<V>(speed_mps);
        speed_position_ = P(speed_mps);
        dt_position_ = P(dt_s);
        wheelbase_position_ = P(params.wheelbase_m());
        front_x_m_ = P(start_m);
        state_ = VehicleState<S>{};
        steps_ = 0;
        current_ = evaluate(state_, front_x_m_);
        ready_ = true;
        return setup;
    }

    // The speed is held constant within a step; it may change between steps.
    // The tire damping sees v r'(x), so the cached evaluation is redone.
    void set_speed_mps(V speed_mps) {
        if (speed_mps == speed_mps_) return;
        speed_mps_ = speed_mps;
        speed_position_ = P(as_double(speed_mps));
        if (ready_) current_ = evaluate(state_, front_x_m_);
    }

    void step() {
        if (!ready_) return;
        const StateRate<S>& k1 = current_.rate;
        // Positions advance in the position type, from the speed as given, so
        // every scalar puts the truck at the same place on the road.
        const P step_m = dt_position_ * speed_position_;
        const P mid_x = front_x_m_ + P(0.5) * step_m;
        const P end_x = front_x_m_ + step_m;
        const StateRate<S> k2 = evaluate(advanced(state_, k1, half_h_), mid_x).rate;
        const StateRate<S> k3 = evaluate(advanced(state_, k2, half_h_), mid_x).rate;
        const StateRate<S> k4 = evaluate(advanced(state_, k3, h_), end_x).rate;
        state_ = rk4_combined(state_, sixth_h_, k1, k2, k3, k4);
        front_x_m_ = end_x;
        ++steps_;
        current_ = evaluate(state_, front_x_m_);
    }

    bool ready() const { return ready_; }
    const VehicleState<S>& state() const { return state_; }
    // Forces, rates and the comfort-point acceleration at the current state.
    const ModelEvaluation<S>& current() const { return current_; }
    P front_x_m() const { return front_x_m_; }
    P rear_x_m() const { return front_x_m_ - wheelbase_position_; }
    V speed_mps() const { return speed_mps_; }
    std::uint64_t steps() const { return steps_; }
    double time_s() const { return static_cast<double>(steps_) * dt_s_; }
    double dt_s() const { return dt_s_; }
    const HalfTruckModel<S>& model() const { return model_; }
    const RoadSource<S>& road() const { return road_; }
    RoadPoint<S> road_front() const { return road_.at(front_x_m_); }
    RoadPoint<S> road_rear() const { return road_.at(rear_x_m()); }

private:
    ModelEvaluation<S> evaluate(const VehicleState<S>& y, P front_x) const {
        return model_.evaluate(y, road_.at(front_x), road_.at(front_x - wheelbase_position_), speed_mps_);
    }

    HalfTruckModel<S> model_{};
    RoadSource<S> road_ = RoadSource<S>::flat();
    VehicleState<S> state_{};
    ModelEvaluation<S> current_{};
    H h_ = lit<H>(0.0);
    H half_h_ = lit<H>(0.0);
    H sixth_h_ = lit<H>(0.0);
    V speed_mps_ = lit<V>(0.0);
    P front_x_m_ = P(0);
    P speed_position_ = P(0);  // the speed, in the position type
    P dt_position_ = P(0);     // the step, in the position type
    P wheelbase_position_ = P(0);
    double dt_s_ = 0.0;
    std::uint64_t steps_ = 0;
    bool ready_ = false;
};

}  // namespace halftruck
