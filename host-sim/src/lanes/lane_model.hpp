// The half-truck model of core/include/halftruck/model/half_truck_model.hpp for W runs
// side by side in SIMD lanes (host only; the ECU core is not touched): a
// structure of arrays, every lane its own state, road and speed, one truck. The
// contact, lift-off, bump-stop and blow-off branches are selects the compiler
// turns into masks. Each lane does the core's operations in the core's order,
// so built without fused multiply-adds (-ffp-contract=off, as the scalar build
// has none) a lane's numbers are the core's bit for bit. Double and float only.
#pragma once

#include <cstddef>

#include "halftruck/model/half_truck_model.hpp"
#include "halftruck/model/model_features.hpp"
#include "halftruck/model/static_equilibrium.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "lanes/lane_trig.hpp"

namespace halftruck::host {

// One axle's folded coefficients, as HalfTruckModel::axle() folds them.
template <typename S>
struct LaneAxle {
    S x_m, mount_z_m, spring_per_body, damping, alpha, blowoff_rate, blowoff_force, bump_per_body,
        bump_clearance_m, static_spring_m, tire_k, tire_c, static_tire_m, body_per_wheel;
    bool nonlinear_damper;
};

template <typename S>
struct LaneModel {
    LaneAxle<S> front{}, rear{};
    S beta = 0, body_per_inertia = 0, gravity = 0, comfort_x = 0, comfort_z = 0;
    ModelFeatures features{};

    // Whether the lanes run this model: non-linear (nonlinear = true) or linear.
    bool lanes_run(bool& nonlinear) const {
        const bool damper = front.nonlinear_damper && rear.nonlinear_damper;
        nonlinear = features == ModelFeatures::nonlinear() && damper;
        return nonlinear ||
               (features == ModelFeatures::linear() && !front.nonlinear_damper && !rear.nonlinear_damper);
    }

    // The same divisions in double, then the same conversion, as the core's
    // initialize(): the caller has checked the parameters with it.
    static LaneModel fold(const VehicleParams& p, const ModelFeatures& f) {
        const StaticEquilibrium eq = static_equilibrium(p, f.spring);
        LaneModel m;
        m.features = f;
        m.front =
            axle(p, eq.front, p.front_axle_x_m, p.front_mount_z_m, p.front_damping_nspm,
                 p.front_stiffness_npm, p.front_bump_stiffness(), p.front_bump_clearance_m,
                 p.front_tire_stiffness_npm, p.front_tire_damping_nspm, p.front_unsprung_mass_kg, f.damper);
        m.rear = axle(p, eq.rear, p.rear_axle_x_m, p.rear_mount_z_m, p.rear_damping_nspm,
                      p.rear_stiffness_npm, p.rear_bump_stiffness(), p.rear_bump_clearance_m,
                      p.rear_tire_stiffness_npm, p.rear_tire_damping_nspm, p.rear_unsprung_mass_kg, f.damper);
        m.beta = lit<S>(p.spring_beta_per_m);
        m.body_per_inertia = lit<S>(p.sprung_mass_kg / p.pitch_inertia_kgm2);
        m.gravity = lit<S>(p.gravity_mps2);
        m.comfort_x = lit<S>(p.comfort_point_x_m);
        m.comfort_z = lit<S>(p.comfort_point_z_m);
        return m;
    }

private:
    static LaneAxle<S> axle(const VehicleParams& p, const AxleEquilibrium& eq, double x_m, double mount_z_m,
                            double damping, double stiffness, double bump_stiffness, double clearance,
                            double tire_stiffness, double tire_damping, double wheel_mass, bool nonlinear) {
        const double body = p.sprung_mass_kg;
        const DamperLaw<S> law = DamperLaw<S>::make(damping / body, p.damper_alpha_s_per_m, nonlinear);
        return {lit<S>(x_m),
                lit<S>(mount_z_m),
                lit<S>(stiffness / body),
                law.damping,
                law.alpha_s_per_m,
                law.blowoff_rate,
                law.blowoff_force,
                lit<S>(bump_stiffness / body),
                lit<S>(clearance),
                lit<S>(eq.spring_compression_m),
                lit<S>(tire_stiffness / wheel_mass),
                lit<S>(tire_damping / wheel_mass),
                lit<S>(eq.tire_compression_m),
                lit<S>(body / wheel_mass),
                law.nonlinear};
    }
};

// The eight coordinates of W states (or their rates: velocities, then
// accelerations), component c of lane l at v[c][l], in VehicleState's order.
template <typename S, int W>
struct LaneVectors {
    alignas(64) S v[8][W];
};

// The road under each wheel of each lane.
template <typename S, int W>
struct LaneRoad {
    alignas(64) S front_elevation[W], front_slope[W], rear_elevation[W], rear_slope[W];
};

// out = y + h k, every coordinate of every lane (vehicle_state.hpp's advanced()).
template <typename S, int W>
[[gnu::always_inline]] inline void lane_advanced(const LaneVectors<S, W>& y, const LaneVectors<S, W>& k, S h,
                                                 LaneVectors<S, W>& out) {
    for (int c = 0; c < 8; ++c)
        for (int l = 0; l < W; ++l) out.v[c][l] = y.v[c][l] + h * k.v[c][l];
}

// y += h6 (k1 + 2 (k2 + k3) + k4) (rk4_update).
template <typename S, int W>
[[gnu::always_inline]] inline void lane_rk4(LaneVectors<S, W>& y, S h6, const LaneVectors<S, W>& k1,
                                            const LaneVectors<S, W>& k2, const LaneVectors<S, W>& k3,
                                            const LaneVectors<S, W>& k4) {
    for (int c = 0; c < 8; ++c)
        for (int l = 0; l < W; ++l)
            y.v[c][l] = y.v[c][l] + h6 * (k1.v[c][l] + S(2) * (k2.v[c][l] + k3.v[c][l]) + k4.v[c][l]);
}

// One axle's suspension and tire force per mass, and its moment arm, in lane l
// (HalfTruckModel::axle_forces; the branches as selects).
template <typename S>
struct LaneAxleForce {
    S suspension, tire, arm;
};

// NL: the non-linear model (every feature on, a damper with alpha > 0) or the
// linear one (every feature off): the only two the lanes run, each its own code.
template <bool NL, typename S>
[[gnu::always_inline]] inline LaneAxleForce<S> lane_axle(const LaneAxle<S>& a, S z, S vz, S vtheta, S wheel_z,
                                                         S wheel_v, S elevation, S slope, S speed, S sin_t,
                                                         S cos_t, S beta) {
    // Every branch's value computed, then selected: no control flow in the lane loop.
    const S zero = S(0);
    const S mount_small = z + a.x_m * sin_t;
    const S mount_large = mount_small - a.mount_z_m * (S(1) - cos_t);
    const S arm_large = a.x_m * cos_t - a.mount_z_m * sin_t;
    const S mount_z = NL ? mount_large : mount_small;
    const S arm = NL ? arm_large : a.x_m;
    const S mount_v = vz + arm * vtheta;
    const S travel = wheel_z - mount_z;
    const S compression = a.static_spring_m + travel;
    const S rate = wheel_v - mount_v;
    // spring_force: max_of(compression, 0)
    const S spring_linear = a.spring_per_body * compression;
    const S spring_hard = spring_linear * (S(1) + beta * (compression < zero ? zero : compression));
    const S spring = NL ? spring_hard : spring_linear;
    // damper_force
    const S damper_linear = a.damping * rate;
    const S damper_curve = damper_linear * (S(1) - a.alpha * rate);
    const S damper_blown = rate > a.blowoff_rate ? a.blowoff_force : damper_curve;
    const S damper = NL ? damper_blown : damper_linear;
    // bump_stop_force: max_of(0, travel - clearance)
    const S past = travel - a.bump_clearance_m;
    const S bump_force = a.bump_per_body * (zero < past ? past : zero);
    const S bump = NL ? bump_force : zero;
    const S suspension = spring + damper + bump;
    // tire_force: no load off the road (NaN included), and a tire never pulls
    const S tire_compression = a.static_tire_m + elevation - wheel_z;
    const S tire_rate = speed * slope - wheel_v;
    const S bilateral = a.tire_k * tire_compression + a.tire_c * tire_rate;
    const S pushing = zero < bilateral ? bilateral : zero;
    const S unilateral = tire_compression > zero ? pushing : zero;
    return {suspension, NL ? unilateral : bilateral, arm};
}

// The rates of W states and each lane's comfort-point acceleration
// (HalfTruckModel::evaluate).
template <bool NL, typename S, int W>
[[gnu::always_inline]] inline void lane_evaluate(const LaneModel<S>& model, const LaneVectors<S, W>& y,
                                                 const LaneRoad<S, W>& road, const S* speed,
                                                 LaneVectors<S, W>& __restrict rate,
                                                 S* __restrict comfort_acc) {
    const LaneModel<S> m = model;  // a local copy: the stores below cannot change it
    alignas(64) S sin_t[W], cos_t[W];
    if (NL) {
        lane_sin_cos<W>(y.v[1], sin_t, cos_t);
    } else {
        for (int l = 0; l < W; ++l) {
            sin_t[l] = y.v[1][l];
            cos_t[l] = S(1);
        }
    }
    for (int l = 0; l < W; ++l) {
        const S z = y.v[0][l], zf = y.v[2][l], zr = y.v[3][l];
        const S vz = y.v[4][l], vtheta = y.v[5][l], vzf = y.v[6][l], vzr = y.v[7][l];
        const LaneAxleForce<S> front =
            lane_axle<NL>(m.front, z, vz, vtheta, zf, vzf, road.front_elevation[l], road.front_slope[l],
                          speed[l], sin_t[l], cos_t[l], m.beta);
        const LaneAxleForce<S> rear = lane_axle<NL>(m.rear, z, vz, vtheta, zr, vzr, road.rear_elevation[l],
                                                    road.rear_slope[l], speed[l], sin_t[l], cos_t[l], m.beta);
        const S avz = front.suspension + rear.suspension - m.gravity;
        const S avtheta = m.body_per_inertia * (front.suspension * front.arm + rear.suspension * rear.arm);
        rate.v[0][l] = vz;
        rate.v[1][l] = vtheta;
        rate.v[2][l] = vzf;
        rate.v[3][l] = vzr;
        rate.v[4][l] = avz;
        rate.v[5][l] = avtheta;
        rate.v[6][l] = front.tire - m.front.body_per_wheel * front.suspension - m.gravity;
        rate.v[7][l] = rear.tire - m.rear.body_per_wheel * rear.suspension - m.gravity;
        const S lever = m.comfort_x * cos_t[l] - m.comfort_z * sin_t[l];
        const S radial = m.comfort_x * sin_t[l] + m.comfort_z * cos_t[l];
        const S centripetal = vtheta * vtheta;
        const S acc_large = avz + lever * avtheta - radial * centripetal;
        const S acc_small = avz + m.comfort_x * avtheta;
        comfort_acc[l] = NL ? acc_large : acc_small;
    }
}

}  // namespace halftruck::host
