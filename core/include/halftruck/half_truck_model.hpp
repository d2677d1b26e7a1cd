// The 4-DOF half truck (spec sections 3 to 7, 10): from a state and the road
// under each wheel to the state's rate, the forces and the comfort-point
// acceleration. Masses are folded into per-mass coefficients at initialisation,
// so a step needs no division and forces stay in the range of accelerations.
#pragma once

#include "halftruck/model_features.hpp"
#include "halftruck/param_check.hpp"
#include "halftruck/road_source.hpp"
#include "halftruck/scalar_traits.hpp"
#include "halftruck/static_equilibrium.hpp"
#include "halftruck/suspension_force.hpp"
#include "halftruck/tire_contact.hpp"
#include "halftruck/vehicle_params.hpp"
#include "halftruck/vehicle_state.hpp"

namespace halftruck {

// One axle's forces, each divided by the mass it is read against:
// suspension per body mass (N/kg = m/s^2), tire per unsprung mass.
template <typename T>
struct AxleForces {
    T spring;               // S / M_s
    T damper;               // D / M_s
    T bump_stop;            // B / M_s
    T suspension;           // P / M_s = (S + D + B) / M_s
    T tire;                 // T / m_i
    T tire_compression_m;   // e_i: <= 0 means the wheel is off the road
    T suspension_travel_m;  // d_i - d_i0, positive in compression
};

template <typename T>
struct ModelEvaluation {
    StateRate<T> rate;
    AxleForces<T> front;
    AxleForces<T> rear;
    T comfort_acc_mps2;  // vertical acceleration of the comfort point (section 10)
};

template <typename T>
struct AxleCoefficients {
    T x_m;                // a_i
    T mount_z_m;          // h_i
    T spring_per_body;    // k_i / M_s
    DamperLaw<T> damper;  // c_i / M_s
    T bump_per_body;      // k_bi / M_s
    T bump_clearance_m;   // g_i
    T static_spring_m;    // d_i0
    T tire_k_per_wheel;   // k_ti / m_i
    T tire_c_per_wheel;   // c_ti / m_i
    T static_tire_m;      // e_i0
    T body_per_wheel;     // M_s / m_i
};

template <typename T>
class HalfTruckModel {
public:
    // Validates and folds the data into the model's scalar. Returns the first
    // invalid parameter; on failure the model is left unusable (ok() is false).
    ParamCheck initialize(const VehicleParams& p, const ModelFeatures& features) {
        ok_ = false;
        const ParamCheck check = check_params(p);
        if (!check.ok()) return check;
        features_ = features;
        params_ = p;
        equilibrium_ = static_equilibrium(p, features.spring);
        front_ = axle(p, equilibrium_.front, p.front_axle_x_m, p.front_mount_z_m, p.front_damping_nspm,
                      p.front_stiffness_npm, p.front_bump_stiffness(), p.front_bump_clearance_m,
                      p.front_tire_stiffness_npm, p.front_tire_damping_nspm, p.front_unsprung_mass_kg,
                      features.damper);
        rear_ = axle(p, equilibrium_.rear, p.rear_axle_x_m, p.rear_mount_z_m, p.rear_damping_nspm,
                     p.rear_stiffness_npm, p.rear_bump_stiffness(), p.rear_bump_clearance_m,
                     p.rear_tire_stiffness_npm, p.rear_tire_damping_nspm, p.rear_unsprung_mass_kg,
                     features.damper);
        beta_ = lit<T>(p.spring_beta_per_m);
        body_per_inertia_ = lit<T>(p.sprung_mass_kg / p.pitch_inertia_kgm2);
        gravity_ = lit<T>(p.gravity_mps2);
        comfort_x_m_ = lit<T>(p.comfort_point_x_m);
        comfort_z_m_ = lit<T>(p.comfort_point_z_m);
        ok_ = true;
        return check;
    }

    ModelEvaluation<T> evaluate(const VehicleState<T>& y, const RoadPoint<T>& road_front,
                                const RoadPoint<T>& road_rear, T speed_mps) const {
        T sin_theta = y.theta_rad;
        T cos_theta = lit<T>(1.0);
        if (features_.large_angle) {
            sin_theta = ScalarTraits<T>::sin(y.theta_rad);
            cos_theta = ScalarTraits<T>::cos(y.theta_rad);
        }
        ModelEvaluation<T> out{};
        T arm_front = front_.x_m;
        T arm_rear = rear_.x_m;
        out.front =
            axle_forces(front_, y, y.zf_m, y.vzf_mps, road_front, speed_mps, sin_theta, cos_theta, arm_front);
        out.rear =
            axle_forces(rear_, y, y.zr_m, y.vzr_mps, road_rear, speed_mps, sin_theta, cos_theta, arm_rear);

        StateRate<T>& r = out.rate;
        r.z = y.vz_mps;
        r.theta = y.vtheta_radps;
        r.zf = y.vzf_mps;
        r.zr = y.vzr_mps;
        r.vz = out.front.suspension + out.rear.suspension - gravity_;
        r.vtheta = body_per_inertia_ * (out.front.suspension * arm_front + out.rear.suspension * arm_rear);
        r.vzf = out.front.tire - front_.body_per_wheel * out.front.suspension - gravity_;
        r.vzr = out.rear.tire - rear_.body_per_wheel * out.rear.suspension - gravity_;

        if (features_.large_angle) {
            const T lever = comfort_x_m_ * cos_theta - comfort_z_m_ * sin_theta;
            const T radial = comfort_x_m_ * sin_theta + comfort_z_m_ * cos_theta;
            out.comfort_acc_mps2 = r.vz + lever * r.vtheta - radial * y.vtheta_radps * y.vtheta_radps;
        } else {
            out.comfort_acc_mps2 = r.vz + comfort_x_m_ * r.vtheta;
        }
        return out;
    }

    bool ok() const { return ok_; }
    const ModelFeatures& features() const { return features_; }
    const VehicleParams& params() const { return params_; }
    const StaticEquilibrium& equilibrium() const { return equilibrium_; }
    T wheelbase_m() const { return lit<T>(params_.wheelbase_m()); }

private:
    static AxleCoefficients<T> axle(const VehicleParams& p, const AxleEquilibrium& eq, double x_m,
                                    double mount_z_m, double damping, double stiffness, double bump_stiffness,
                                    double clearance, double tire_stiffness, double tire_damping,
                                    double wheel_mass, bool nonlinear_damper) {
        const double body = p.sprung_mass_kg;
        AxleCoefficients<T> a{};
        a.x_m = lit<T>(x_m);
        a.mount_z_m = lit<T>(mount_z_m);
        a.spring_per_body = lit<T>(stiffness / body);
        a.damper = DamperLaw<T>::make(damping / body, p.damper_alpha_s_per_m, nonlinear_damper);
        a.bump_per_body = lit<T>(bump_stiffness / body);
        a.bump_clearance_m = lit<T>(clearance);
        a.static_spring_m = lit<T>(eq.spring_compression_m);
        a.tire_k_per_wheel = lit<T>(tire_stiffness / wheel_mass);
        a.tire_c_per_wheel = lit<T>(tire_damping / wheel_mass);
        a.static_tire_m = lit<T>(eq.tire_compression_m);
        a.body_per_wheel = lit<T>(body / wheel_mass);
        return a;
    }

    AxleForces<T> axle_forces(const AxleCoefficients<T>& a, const VehicleState<T>& y, T wheel_z, T wheel_v,
                              const RoadPoint<T>& road, T speed_mps, T sin_theta, T cos_theta, T& arm) const {
        // Mount point of the strut on the body (section 3) and the moment arm of its force.
        T mount_z = y.z_m + a.x_m * sin_theta;
        arm = a.x_m;
        if (features_.large_angle) {
            mount_z = mount_z - a.mount_z_m * (lit<T>(1.0) - cos_theta);
            arm = a.x_m * cos_theta - a.mount_z_m * sin_theta;
        }
        const T mount_v = y.vz_mps + arm * y.vtheta_radps;

        AxleForces<T> f{};
        f.suspension_travel_m = wheel_z - mount_z;
        const T compression = a.static_spring_m + f.suspension_travel_m;
        const T compression_rate = wheel_v - mount_v;
        f.spring = spring_force(a.spring_per_body, beta_, compression, features_.spring);
        f.damper = damper_force(a.damper, compression_rate);
        f.bump_stop = features_.bump_stop
                          ? bump_stop_force(a.bump_per_body, a.bump_clearance_m, f.suspension_travel_m)
                          : lit<T>(0.0);
        f.suspension = f.spring + f.damper + f.bump_stop;

        f.tire_compression_m = a.static_tire_m + road.elevation_m - wheel_z;
        const T tire_rate = speed_mps * road.slope - wheel_v;
        f.tire = tire_force(a.tire_k_per_wheel, a.tire_c_per_wheel, f.tire_compression_m, tire_rate,
                            features_.tire_liftoff);
        return f;
    }

    bool ok_ = false;
    ModelFeatures features_{};
    VehicleParams params_{};
    StaticEquilibrium equilibrium_{};
    AxleCoefficients<T> front_{};
    AxleCoefficients<T> rear_{};
    T beta_ = lit<T>(0.0);
    T body_per_inertia_ = lit<T>(0.0);
    T gravity_ = lit<T>(0.0);
    T comfort_x_m_ = lit<T>(0.0);
    T comfort_z_m_ = lit<T>(0.0);
};

}  // namespace halftruck
