// One truck on one road: the model, the classic 4th-order Runge-Kutta step
// (spec section 9) and the truck's position. One call to step() advances exactly
// one fixed step: four model evaluations, the first reused from the step before.
#pragma once

#include <cstdint>
#include <new>
#include <type_traits>

#include "halftruck/model/half_truck_model.hpp"
#include "halftruck/model/vehicle_state.hpp"
#include "halftruck/road/road_source.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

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
        front_cell_ = {};  // the cells were of the road before
        rear_cell_ = {};
        dt_s_ = dt_s;
        if (!in_range<H>(dt_s)) {
            setup.status = SimStatus::step_not_positive;
            return setup;
        }
        h_ = lit<H>(dt_s);
        half_h_ = lit<H>(0.5 * dt_s);
        sixth_h_ = lit<H>(dt_s / 6.0);
        speed_mps_ = lit<V>(speed_mps);
        dt_units_ = duration_units(dt_s);
        set_step_m(fine_distance(dt_s * speed_mps));
        wheelbase_ = RoadPosition(params.wheelbase_m());
        front_ = RoadPosition(start_m);
        front_fraction_ = 0;
        state_ = VehicleState<S>{};
        steps_ = 0;
        evaluate_current(wheels_at(front_));
        ready_ = true;
        return setup;
    }

    // The speed is held constant within a step; it may change between steps.
    // The tire damping sees v r'(x), so the cached evaluation is redone.
    void set_speed_mps(V speed_mps) {
        if (speed_mps == speed_mps_) return;
        speed_mps_ = speed_mps;
        set_step_m(distance_in_step(speed_mps));
        if (ready_) evaluate_current(wheels_at(front_));
    }

    void step() {
        if (!ready_) return;
        const StateRate<S>& k1 = current_.rate;
        // Positions advance on the grid (road_position.hpp) by a distance worked
        // out when the speed was set, so every scalar puts the truck at the same
        // place on the road, and a step costs two additions of integers.
        std::uint32_t mid_fraction = front_fraction_, end_fraction = front_fraction_;
        const RoadPosition mid_x = advanced_by(front_, mid_fraction, half_step_m_);
        const RoadPosition end_x = advanced_by(front_, end_fraction, step_m_);
        // The road under the wheels once per place: k2 and k3 share the midpoint,
        // k4 and the next step's k1 the end.
        const Wheels mid = wheels_at(mid_x);
        const Wheels end = wheels_at(end_x);
        const StateRate<S> k2 = rate(advanced(state_, k1, half_h_), mid);
        const StateRate<S> k3 = rate(advanced(state_, k2, half_h_), mid);
        const StateRate<S> k4 = rate(advanced(state_, k3, h_), end);
        state_ = rk4_combined(state_, sixth_h_, k1, k2, k3, k4);
        front_ = end_x;
        front_fraction_ = end_fraction;
        ++steps_;
        evaluate_current(end);
    }

    bool ready() const { return ready_; }
    const VehicleState<S>& state() const { return state_; }
    // Forces, rates and the comfort-point acceleration at the current state.
    const ModelEvaluation<S>& current() const { return current_; }
    P front_x_m() const { return position(front_); }
    P rear_x_m() const { return position(front_ - wheelbase_); }
    V speed_mps() const { return speed_mps_; }
    std::uint64_t steps() const { return steps_; }
    double time_s() const { return static_cast<double>(steps_) * dt_s_; }
    double dt_s() const { return dt_s_; }
    const HalfTruckModel<S>& model() const { return model_; }
    const RoadSource<S>& road() const { return road_; }
    RoadPoint<S> road_front() const { return road_.at(front_x_m()); }
    RoadPoint<S> road_rear() const { return road_.at(rear_x_m()); }

private:
    // The step's distance at a new speed: the double build as it always did, the
    // others in integer arithmetic (road_position.hpp).
    FineDistance distance_in_step(double speed_mps) const { return fine_distance(dt_s_ * speed_mps); }
    template <typename Speed>
    FineDistance distance_in_step(Speed speed_mps) const {
        return step_distance(speed_mps, dt_units_);
    }

    void set_step_m(const FineDistance& step_m) {
        step_m_ = step_m;
        half_step_m_ = half_of(step_m);
    }

    struct Wheels {
        RoadUnderWheel<S> front;
        RoadUnderWheel<S> rear;
    };
    static P position(RoadPosition x) {
        P p;
        as_position(x, p);
        return p;
    }
    // Each wheel keeps its cell of a route from one lookup to the next.
    Wheels wheels_at(RoadPosition front) {
        return {under_wheel(road_.at(position(front), front_cell_), speed_mps_),
                under_wheel(road_.at(position(front - wheelbase_), rear_cell_), speed_mps_)};
    }
    ModelEvaluation<S> evaluate(const VehicleState<S>& y, const Wheels& road) const {
        return model_.evaluate(y, road.front, road.rear);
    }
    StateRate<S> rate(const VehicleState<S>& y, const Wheels& road) const {
        return model_.rate(y, road.front, road.rear);
    }
    // The evaluation at the state made in place (C++17's guaranteed elision: the
    // model writes its result into current_), not on the stack and then copied
    // (92 bytes, 70 instructions a step on either ECU).
    void evaluate_current(const Wheels& road) {
        static_assert(std::is_trivially_destructible<ModelEvaluation<S>>::value, "reused in place");
        ::new (static_cast<void*>(&current_)) ModelEvaluation<S>(evaluate(state_, road));
    }

    HalfTruckModel<S> model_{};
    RoadSource<S> road_ = RoadSource<S>::flat();
    VehicleState<S> state_{};
    ModelEvaluation<S> current_{};
    H h_ = lit<H>(0.0);
    H half_h_ = lit<H>(0.0);
    H sixth_h_ = lit<H>(0.0);
    V speed_mps_ = lit<V>(0.0);
    RoadPosition front_{};              // the front axle, on the grid
    std::uint32_t front_fraction_ = 0;  // and its fraction of a unit
    FineDistance step_m_{};             // the distance of one step at the current speed
    FineDistance half_step_m_{};        // and half of it (the Runge-Kutta midpoint)
    std::uint64_t dt_units_ = 0;  // the step in 2^-56 s (integer positions: their distance from a speed)
    RoadPosition wheelbase_{};
    typename RoadSource<S>::WheelCache front_cell_{};  // the cell of a route each wheel was last in
    typename RoadSource<S>::WheelCache rear_cell_{};
    double dt_s_ = 0.0;
    std::uint64_t steps_ = 0;
    bool ready_ = false;
};

}  // namespace halftruck
