// The 4-DOF half truck (spec sections 3 to 7, 10): from a state and the road
// under each wheel to the state's rate, the forces and the comfort-point
// acceleration. Masses are folded into per-mass coefficients at initialisation,
// so a step needs no division and forces stay in the range of accelerations.
#pragma once

#include <cstdint>

#include "halftruck/model/model_features.hpp"
#include "halftruck/model/param_check.hpp"
#include "halftruck/model/static_equilibrium.hpp"
#include "halftruck/model/suspension_force.hpp"
#include "halftruck/model/tire_contact.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "halftruck/model/vehicle_state.hpp"
#include "halftruck/road/road_source.hpp"
#include "halftruck/scalar/quantities.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

#if defined(__arm__)
#define HALFTRUCK_ARGUMENTS_AS_WRITTEN [[gnu::noipa]]
#else
#define HALFTRUCK_ARGUMENTS_AS_WRITTEN
#endif

namespace halftruck {

// One axle's forces, each divided by the mass it is read against:
// suspension per body mass (N/kg = m/s^2), tire per unsprung mass.
template <typename S>
struct AxleForces {
    using G = typename Quantities<S>::accel;
    using L = typename Quantities<S>::length;
    G spring;               // S / M_s
    G damper;               // D / M_s
    G bump_stop;            // B / M_s
    G suspension;           // P / M_s = (S + D + B) / M_s
    G tire;                 // T / m_i
    L tire_compression_m;   // e_i: <= 0 means the wheel is off the road
    L suspension_travel_m;  // d_i - d_i0, positive in compression
};

// The road under one wheel as the model reads it: its height and how fast it
// rises under a wheel at the truck's speed (v r'(x), the tire damper's input).
// A step evaluates the model twice at each place (Runge-Kutta's midpoint, and
// the end that is the next step's start), so it works this out once a place.
template <typename S>
struct RoadUnderWheel {
    typename Quantities<S>::length elevation_m;
    typename Quantities<S>::velocity rise_mps;
};

template <typename S>
RoadUnderWheel<S> under_wheel(const RoadPoint<S>& road, typename Quantities<S>::velocity speed_mps) {
    return {road.elevation_m, mul<typename Quantities<S>::velocity>(speed_mps, road.slope)};
}

template <typename S>
struct ModelEvaluation {
    StateRate<S> rate;
    AxleForces<S> front;
    AxleForces<S> rear;
    typename Quantities<S>::accel
        comfort_acc_mps2;  // vertical acceleration of the comfort point (section 10)
};

template <typename S>
struct AxleCoefficients {
    using Q = Quantities<S>;
    typename Q::length x_m;                    // a_i
    typename Q::length mount_z_m;              // h_i
    typename Q::stiffness spring_per_body;     // k_i / M_s
    DamperLaw<S> damper;                       // c_i / M_s
    typename Q::stiffness bump_per_body;       // k_bi / M_s
    typename Q::length bump_clearance_m;       // g_i
    typename Q::length static_spring_m;        // d_i0
    typename Q::stiffness tire_k_per_wheel;    // k_ti / m_i
    typename Q::coefficient tire_c_per_wheel;  // c_ti / m_i
    typename Q::length static_tire_m;          // e_i0
    typename Q::coefficient body_per_wheel;    // M_s / m_i
};

template <typename S>
class HalfTruckModel {
public:
    using Q = Quantities<S>;
    using L = typename Q::length;
    using R = typename Q::ratio;
    using V = typename Q::velocity;
    using G = typename Q::accel;
    using K = typename Q::stiffness;
    using C = typename Q::coefficient;

    // Validates and folds the data into the model's scalar. Returns the first
    // invalid parameter (or the first whose folded coefficient does not fit the
    // scalar); on failure the model is left unusable (ok() is false).
    ParamCheck initialize(const VehicleParams& p, const ModelFeatures& features) {
        // The same truck again (every run of a limit search starts a model):
        // nothing to work out. Known by a 64-bit FNV-1a hash of its words, so
        // any difference, even in padding, works it all out again (two trucks
        // alike to the hash: by chance, never by one word), without a copy of them (208
        // bytes a model: an ECU's monitor holds two). An ECU saves 37 000
        // instructions a run (the parameter checks and the equilibrium, in
        // soft double); the hash costs a few hundred.
        const std::uint64_t hash = params_hash(p);
        if (ok_ && features == features_ && hash == params_hash_) return ParamCheck{};
        ok_ = false;
        ParamCheck check = check_params(p);
        if (!check.ok()) return check;
        features_ = features;
        params_hash_ = hash;
        wheelbase_m_ = p.wheelbase_m();
        equilibrium_ = static_equilibrium(p, features.spring);
        Folder fold{};
        front_ = axle(fold, p, equilibrium_.front, p.front_axle_x_m, p.front_mount_z_m, p.front_damping_nspm,
                      p.front_stiffness_npm, p.front_bump_stiffness(), p.front_bump_clearance_m,
                      p.front_tire_stiffness_npm, p.front_tire_damping_nspm, p.front_unsprung_mass_kg,
                      features.damper, true);
        rear_ = axle(fold, p, equilibrium_.rear, p.rear_axle_x_m, p.rear_mount_z_m, p.rear_damping_nspm,
                     p.rear_stiffness_npm, p.rear_bump_stiffness(), p.rear_bump_clearance_m,
                     p.rear_tire_stiffness_npm, p.rear_tire_damping_nspm, p.rear_unsprung_mass_kg,
                     features.damper, false);
        beta_ = fold.template as<C>(p.spring_beta_per_m, "spring_beta_per_m");
        body_per_inertia_ =
            fold.template as<C>(p.sprung_mass_kg / p.pitch_inertia_kgm2, "pitch_inertia_kgm2");
        gravity_ = fold.template as<G>(p.gravity_mps2, "gravity_mps2");
        comfort_x_m_ = fold.template as<L>(p.comfort_point_x_m, "comfort_point_x_m");
        comfort_z_m_ = fold.template as<L>(p.comfort_point_z_m, "comfort_point_z_m");
        if (!fold.check.ok()) return fold.check;
        ok_ = true;
        return check;
    }

    ModelEvaluation<S> evaluate(const VehicleState<S>& y, const RoadPoint<S>& road_front,
                                const RoadPoint<S>& road_rear, V speed_mps) const {
        return evaluated(y, under_wheel(road_front, speed_mps), under_wheel(road_rear, speed_mps), true);
    }
    ModelEvaluation<S> evaluate(const VehicleState<S>& y, const RoadUnderWheel<S>& front,
                                const RoadUnderWheel<S>& rear) const {
        return evaluated(y, front, rear, true);
    }

    // The state's rate alone, for the Runge-Kutta stages inside a step: the
    // forces and the comfort point's acceleration are read only at a step's
    // ends, and a comfort point off the CG is 7 of the body's 12 products (250
    // instructions a step on the M3). The rate is evaluate()'s, bit for bit.
    StateRate<S> rate(const VehicleState<S>& y, const RoadUnderWheel<S>& front,
                      const RoadUnderWheel<S>& rear) const {
        return evaluated(y, front, rear, false).rate;
    }

    bool ok() const { return ok_; }
    const ModelFeatures& features() const { return features_; }
    const StaticEquilibrium& equilibrium() const { return equilibrium_; }
    double wheelbase_m() const { return wheelbase_m_; }

    // FNV-1a over the parameters' 32-bit words (the set-up's cache key): a
    // quarter of the bytes' multiplies, 64-bit ones in software on the M3.
    // Each step is a bijection of the hash, so trucks that differ in one word
    // never collide; in several, by chance.
    static std::uint64_t params_hash(const VehicleParams& p) {
        static_assert(sizeof p % sizeof(std::uint32_t) == 0, "the parameters are whole words");
        std::uint32_t words[sizeof p / sizeof(std::uint32_t)];
        __builtin_memcpy(&words[0], &p, sizeof p);
        std::uint64_t h = 0xcbf29ce484222325u;
        for (std::uint32_t w : words) h = (h ^ w) * 0x100000001b3u;
        return h;
    }

private:
    // One body of code for both (one copy in an ECU's flash); without the
    // comfort point, its acceleration is the body's.
    ModelEvaluation<S> evaluated(const VehicleState<S>& y, const RoadUnderWheel<S>& road_front,
                                 const RoadUnderWheel<S>& road_rear, bool comfort_point) const {
        R sin_theta = y.theta_rad;
        R cos_theta = lit<R>(1.0);
        if (features_.large_angle) sin_cos(y.theta_rad, sin_theta, cos_theta);
        ModelEvaluation<S> out{};
        L arm_front = front_.x_m;
        L arm_rear = rear_.x_m;
        out.front = axle_forces(front_, y, y.zf_m, y.vzf_mps, road_front, sin_theta, cos_theta, arm_front);
        out.rear = axle_forces(rear_, y, y.zr_m, y.vzr_mps, road_rear, sin_theta, cos_theta, arm_rear);

        StateRate<S>& r = out.rate;
        r.z = y.vz_mps;
        r.theta = y.vtheta_radps;
        r.zf = y.vzf_mps;
        r.zr = y.vzr_mps;
        r.vz = out.front.suspension + out.rear.suspension - gravity_;
        r.vtheta = mul<G>(body_per_inertia_,
                          mul<G>(out.front.suspension, arm_front) + mul<G>(out.rear.suspension, arm_rear));
        r.vzf = out.front.tire - mul<G>(front_.body_per_wheel, out.front.suspension) - gravity_;
        r.vzr = out.rear.tire - mul<G>(rear_.body_per_wheel, out.rear.suspension) - gravity_;

        // At the CG (the spec's default) the comfort point's acceleration is the
        // body's: its products are all zero, and left out.
        out.comfort_acc_mps2 = r.vz;
        if (!comfort_point || (comfort_x_m_ == lit<L>(0.0) && comfort_z_m_ == lit<L>(0.0))) return out;
        if (features_.large_angle) {
            const L lever = mul<L>(comfort_x_m_, cos_theta) - mul<L>(comfort_z_m_, sin_theta);
            const L radial = mul<L>(comfort_x_m_, sin_theta) + mul<L>(comfort_z_m_, cos_theta);
            const G centripetal = mul<G>(y.vtheta_radps, y.vtheta_radps);  // rad^2/s^2
            out.comfort_acc_mps2 = r.vz + mul<G>(lever, r.vtheta) - mul<G>(radial, centripetal);
        } else {
            out.comfort_acc_mps2 = r.vz + mul<G>(comfort_x_m_, r.vtheta);
        }
        return out;
    }

    // Converts the folded data into the model's quantities, remembering the
    // first value that does not fit (fixed point has a finite range).
    struct Folder {
        ParamCheck check{};
        template <typename Out>
        bool fits(double v, const char* key) {
            if (in_range<Out>(v)) return true;
            if (check.ok()) check = {ParamStatus::outside_scalar_range, key, v};
            return false;
        }
        template <typename Out>
        Out as(double v, const char* key) {
            return fits<Out>(v, key) ? lit<Out>(v) : lit<Out>(0.0);
        }
    };

    [[gnu::cold]] static AxleCoefficients<S> axle(Folder& fold, const VehicleParams& p,
                                                  const AxleEquilibrium& eq, double x_m, double mount_z_m,
                                                  double damping, double stiffness, double bump_stiffness,
                                                  double clearance, double tire_stiffness,
                                                  double tire_damping, double wheel_mass,
                                                  bool nonlinear_damper, bool front) {
        const double body = p.sprung_mass_kg;
        AxleCoefficients<S> a{};
        a.x_m = fold.template as<L>(x_m, front ? "front_axle_x_m" : "rear_axle_x_m");
        a.mount_z_m = fold.template as<L>(mount_z_m, front ? "front_mount_z_m" : "rear_mount_z_m");
        a.spring_per_body =
            fold.template as<K>(stiffness / body, front ? "front_stiffness_npm" : "rear_stiffness_npm");
        a.damper = DamperLaw<S>::make(damping / body, p.damper_alpha_s_per_m, nonlinear_damper);
        // The damper law converts its own constants: only their ranges are checked here.
        fold.template fits<C>(damping / body, front ? "front_damping_nspm" : "rear_damping_nspm");
        if (nonlinear_damper && p.damper_alpha_s_per_m > 0.0) {
            fold.template fits<C>(p.damper_alpha_s_per_m, "damper_alpha_s_per_m");
            fold.template fits<V>(1.0 / (2.0 * p.damper_alpha_s_per_m), "damper_alpha_s_per_m");
            fold.template fits<G>(damping / body / (4.0 * p.damper_alpha_s_per_m), "damper_alpha_s_per_m");
        }
        a.bump_per_body = fold.template as<K>(bump_stiffness / body,
                                              front ? "front_bump_stiffness_npm" : "rear_bump_stiffness_npm");
        a.bump_clearance_m =
            fold.template as<L>(clearance, front ? "front_bump_clearance_m" : "rear_bump_clearance_m");
        a.static_spring_m = fold.template as<L>(eq.spring_compression_m,
                                                front ? "front_stiffness_npm" : "rear_stiffness_npm");
        a.tire_k_per_wheel = fold.template as<K>(
            tire_stiffness / wheel_mass, front ? "front_tire_stiffness_npm" : "rear_tire_stiffness_npm");
        a.tire_c_per_wheel = fold.template as<C>(
            tire_damping / wheel_mass, front ? "front_tire_damping_nspm" : "rear_tire_damping_nspm");
        a.static_tire_m = fold.template as<L>(eq.tire_compression_m,
                                              front ? "front_tire_stiffness_npm" : "rear_tire_stiffness_npm");
        a.body_per_wheel = fold.template as<C>(body / wheel_mass,
                                               front ? "front_unsprung_mass_kg" : "rear_unsprung_mass_kg");
        return a;
    }

    // Called twice an evaluation, on Arm with its arguments as written
    // (noipa): left to itself GCC passes the features' flags one by one
    // (IPA-SRA), 8 instructions more a call on the M3.
    HALFTRUCK_ARGUMENTS_AS_WRITTEN AxleForces<S> axle_forces(const AxleCoefficients<S>& a,
                                                             const VehicleState<S>& y, L wheel_z, V wheel_v,
                                                             const RoadUnderWheel<S>& road, R sin_theta,
                                                             R cos_theta, L& arm) const {
        // Mount point of the strut on the body (section 3) and the moment arm of its force.
        L mount_z = y.z_m + mul<L>(a.x_m, sin_theta);
        arm = a.x_m;
        if (features_.large_angle) {
            arm = mul<L>(a.x_m, cos_theta);
            // A mount at the CG's height (h_i = 0) adds nothing: left out, the
            // same values (a product with zero is exactly zero).
            if (a.mount_z_m != lit<L>(0.0)) {
                mount_z = mount_z - mul<L>(a.mount_z_m, lit<R>(1.0) - cos_theta);
                arm = arm - mul<L>(a.mount_z_m, sin_theta);
            }
        }
        const V mount_v = y.vz_mps + mul<V>(arm, y.vtheta_radps);

        AxleForces<S> f{};
        f.suspension_travel_m = wheel_z - mount_z;
        const L compression = a.static_spring_m + f.suspension_travel_m;
        const V compression_rate = wheel_v - mount_v;
        f.spring = spring_force<S>(a.spring_per_body, beta_, compression, features_.spring);
        f.damper = damper_force<S>(a.damper, compression_rate);
        f.bump_stop = features_.bump_stop
                          ? bump_stop_force<S>(a.bump_per_body, a.bump_clearance_m, f.suspension_travel_m)
                          : lit<G>(0.0);
        f.suspension = f.spring + f.damper + f.bump_stop;

        f.tire_compression_m = a.static_tire_m + road.elevation_m - wheel_z;
        const V tire_rate = road.rise_mps - wheel_v;
        f.tire = tire_force<S>(a.tire_k_per_wheel, a.tire_c_per_wheel, f.tire_compression_m, tire_rate,
                               features_.tire_liftoff);
        return f;
    }

    bool ok_ = false;
    ModelFeatures features_{};
    std::uint64_t params_hash_ = 0;  // of the parameters set up from (params_hash)
    double wheelbase_m_ = 0.0;
    StaticEquilibrium equilibrium_{};
    AxleCoefficients<S> front_{};
    AxleCoefficients<S> rear_{};
    C beta_ = lit<C>(0.0);
    C body_per_inertia_ = lit<C>(0.0);
    G gravity_ = lit<G>(0.0);
    L comfort_x_m_ = lit<L>(0.0);
    L comfort_z_m_ = lit<L>(0.0);
};

}  // namespace halftruck
