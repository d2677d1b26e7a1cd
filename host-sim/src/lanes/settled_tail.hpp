// When a run's last seconds cannot change its verdict or its peak: once both
// wheels are on level road for good, nothing feeds the truck energy. Springs,
// bump stops, tires and gravity store it, dampers only take it away (every
// force law of spec section 5 does: D*d' >= 0, and a tire that pulls nothing
// only loses what its spring held), so the energy E above the level road's
// equilibrium never grows. E bounds every element's share: with s = sin(theta)
// the deflections are linear in (z, s, z_f, z_r), the potential is convex in
// them and stationary at the equilibrium, so it splits into one non-negative
// Bregman term per spring, stop and tire, each at most E. From E follow the
// largest spring travel, damper speed and bump-stop force the truck can still
// reach, and so the largest comfort-point acceleration A(E) from now on.
// A run whose running sum of squares, plus kMargin A(E)^2 for every sample its
// window can still take, stays under its peak so far has its peak, and so its
// verdict: its remaining steps need not be run. Host only (the lanes, the
// limit search's core runs: settled_run.hpp); the margin covers what the
// continuous argument does not: Runge-Kutta's step and the scalar's rounding
// (tests/host/settled_tail_test.cpp checks the bound against every later
// sample).
#pragma once

#include <cmath>
#include <cstdint>

#include "halftruck/model/model_features.hpp"
#include "halftruck/model/static_equilibrium.hpp"
#include "halftruck/model/suspension_force.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "halftruck/model/vehicle_state.hpp"
#include "halftruck/road/road_source.hpp"

namespace halftruck::host {

// A state in double, as the model's is measured (spec section 1).
struct TailState {
    double z_m, theta_rad, zf_m, zr_m;
    double vz_mps, vtheta_radps, vzf_mps, vzr_mps;
};

template <typename S>
TailState tail_state(const VehicleState<S>& v) {
    return {static_cast<double>(v.z_m),     static_cast<double>(v.theta_rad),
            static_cast<double>(v.zf_m),    static_cast<double>(v.zr_m),
            static_cast<double>(v.vz_mps),  static_cast<double>(v.vtheta_radps),
            static_cast<double>(v.vzf_mps), static_cast<double>(v.vzr_mps)};
}

class SettledTail {
public:
    // A^2 is taken this many times over for the step's and the scalar's
    // departures from the continuous argument: without it the test finds the
    // bound at least 1.6 times the largest later square on every run it makes
    // (the paper truck's; the damped truck's 3.6).
    static constexpr double kMargin = 2.0;
    // A run is looked at this often, in steps: its bound costs a few dozen
    // operations and three square roots.
    static constexpr std::uint64_t kLookEvery = 16;

    // False (the bound never used) for a large-angle model with mounts off the
    // CG's height: there the deflections are not linear in sin(theta).
    bool setup(const VehicleParams& p, const ModelFeatures& f) {
        usable_ = !f.large_angle || (p.front_mount_z_m == 0.0 && p.rear_mount_z_m == 0.0);
        if (!usable_) return false;
        p_ = p;
        f_ = f;
        eq_ = static_equilibrium(p, f.spring);
        axle_[0] =
            axle(p.front_axle_x_m, p.front_stiffness_npm, p.front_bump_stiffness(), p.front_bump_clearance_m,
                 p.front_damping_nspm, p.front_unsprung_mass_kg, p.front_tire_stiffness_npm, eq_.front);
        axle_[1] =
            axle(p.rear_axle_x_m, p.rear_stiffness_npm, p.rear_bump_stiffness(), p.rear_bump_clearance_m,
                 p.rear_damping_nspm, p.rear_unsprung_mass_kg, p.rear_tire_stiffness_npm, eq_.rear);
        point_arm_m_ = std::hypot(p.comfort_point_x_m, p.comfort_point_z_m);
        return true;
    }
    bool usable() const { return usable_; }

    // E, J: kinetic energy plus every element's Bregman term, about the
    // equilibrium on level road at this elevation.
    double energy_j(const TailState& y, double level_m) const {
        const double s = f_.large_angle ? std::sin(y.theta_rad) : y.theta_rad;
        double e =
            0.5 * (p_.sprung_mass_kg * y.vz_mps * y.vz_mps +
                   p_.pitch_inertia_kgm2 * y.vtheta_radps * y.vtheta_radps +
                   axle_[0].mass_kg * y.vzf_mps * y.vzf_mps + axle_[1].mass_kg * y.vzr_mps * y.vzr_mps);
        const double axle_z[2] = {y.zf_m, y.zr_m};
        for (int i = 0; i < 2; ++i) {
            const Axle& a = axle_[i];
            const double d = a.d0_m + axle_z[i] - (y.z_m + a.x_m * s);
            e += spring_term(a, d);
            const double into_stop = d - a.d0_m - a.clearance_m;
            if (f_.bump_stop && into_stop > 0.0) e += 0.5 * a.bump_npm * into_stop * into_stop;
            e += tire_term(a, a.e0_m + level_m - axle_z[i]);
        }
        return e;
    }

    // The largest square of the comfort point's acceleration, (m/s^2)^2, that
    // a truck with energy E can reach on level road. The body feels each
    // axle's force beyond its static load, F_i = (S_i - S_i0) + D_i + B_i, at
    // g_i = 1/M + r_p |a_i| / I. Each share of E bounds a part: a spring term
    // of E_s its travel by sqrt(2 E_s / k) (the term is at least k x^2 / 2), a
    // stop term of E_b its force by sqrt(2 k_b E_b) (none where the travel
    // that E allows stays within the clearance), the kinetic energy K the
    // damper's speed by sqrt(2 K r_i), r_i = 1/m_i + 1/M + a_i^2/I. The parts
    // linear in those roots sum to at most sqrt(E * sum of their weights^2)
    // (Cauchy-Schwarz, the shares adding up to at most E); what is left, the
    // non-linear damper's alpha d'^2 and the pitch rate's theta'^2, is at most
    // linear in E.
    double acc_square_bound(double energy_j) const {
        if (std::isnan(energy_j)) return HUGE_VAL;  // a state gone bad never settles
        if (!(energy_j > 0.0)) return 0.0;          // at rest (or a rounding below it)
        double weights_squared = 0.0, kinetic_weight = 0.0, quadratic = 0.0;
        for (const Axle& a : axle_) {
            const double g =
                1.0 / p_.sprung_mass_kg + point_arm_m_ * std::fabs(a.x_m) / p_.pitch_inertia_kgm2;
            const double travel = std::sqrt(2.0 * energy_j / a.spring_npm);
            // The spring's stiffest within that travel.
            const double slope =
                f_.spring
                    ? a.spring_npm * (1.0 + 2.0 * p_.spring_beta_per_m * std::fmax(0.0, a.d0_m + travel))
                    : a.spring_npm;
            const double spring = g * slope * std::sqrt(2.0 / a.spring_npm);
            weights_squared += spring * spring;
            // A stop beyond the spring's reach never presses: in the tail,
            // where E is joules, the 8 cm clearance takes some 1 400 J.
            if (f_.bump_stop && travel > a.clearance_m) weights_squared += g * g * 2.0 * a.bump_npm;
            kinetic_weight += g * a.damping_nspm * std::sqrt(2.0 * a.rate_per_energy);
            // The rebound's c alpha d'^2, the larger side of the law.
            if (f_.damper)
                quadratic +=
                    g * a.damping_nspm * p_.damper_alpha_s_per_m * 2.0 * a.rate_per_energy * energy_j;
        }
        weights_squared += kinetic_weight * kinetic_weight;
        // The comfort point's theta'^2 term, theta'^2 <= 2 K / I.
        if (f_.large_angle) quadratic += point_arm_m_ * 2.0 * energy_j / p_.pitch_inertia_kgm2;
        const double acc = std::sqrt(energy_j * weights_squared) + quadratic;
        return acc * acc;
    }

    // Whether a run can end now with its peak: its window's sum of squares
    // `sum_now`, the peak sum so far (a positive one: a run that has not moved
    // never settles), `samples_left` the run's samples to come (its window
    // takes at most `window_entries` of them), `epsilon` the scalar's: its
    // running sums' rounding over the window, and an acceleration of 64
    // roundings of gravity for the forces' own.
    bool settled(double sum_now, double peak_sum, double energy_j, std::uint64_t samples_left,
                 std::uint64_t window_entries, double epsilon) const {
        if (!(peak_sum > 0.0)) return false;
        const std::uint64_t future_samples = samples_left < window_entries ? samples_left : window_entries;
        const double acc = std::sqrt(acc_square_bound(energy_j)) + 64.0 * epsilon * p_.gravity_mps2;
        const double rounding = 8.0 * static_cast<double>(window_entries) * epsilon * peak_sum;
        return sum_now + kMargin * acc * acc * static_cast<double>(future_samples) + rounding <= peak_sum;
    }

    // Where the road is level for good (both wheels beyond it: the rear axle at
    // x - wheelbase), and its elevation there; false for a road that never is
    // (a flat road is, everywhere).
    template <typename S>
    static bool level_from(const RoadSource<S>& road, double& from_m, double& elevation_m) {
        if (road.kind() == RoadKind::flat) {
            from_m = elevation_m = 0.0;
            return true;
        }
        from_m = static_cast<double>(road.end_m());
        // A profile or route window that runs out on a grade is level only
        // kRunOutM beyond its end.
        if (road.recorded() && road.shape().end_grade != 0.0) from_m += RoadSource<S>::kRunOutM;
        // Beyond it, by how each kind of road is defined; looked at twice
        // (not at from_m itself, where an obstacle's formula may still give a
        // rounding's height).
        const RoadPoint<S> at = road.at(Position<S>(from_m + 1.0));
        const RoadPoint<S> further = road.at(Position<S>(from_m + 2.0));
        elevation_m = static_cast<double>(at.elevation_m);
        return std::isfinite(elevation_m) && static_cast<double>(further.elevation_m) == elevation_m &&
               static_cast<double>(at.slope) == 0.0 && static_cast<double>(further.slope) == 0.0;
    }

    // The step from which both wheels of a run from `start_m` at this speed
    // are beyond `level_from_m` (one step late for the rounding of the
    // positions); UINT64_MAX for never within `max_steps`.
    static std::uint64_t level_from_steps(double level_from_m, double wheelbase_m, double start_m,
                                          double dt_s, double speed_mps, double max_steps) {
        const double to_go_m = level_from_m + wheelbase_m - start_m;
        const double per_step_m = dt_s * speed_mps;
        if (!(to_go_m > 0.0)) return 0;
        if (!(per_step_m > 0.0) || !(to_go_m / per_step_m < max_steps)) return UINT64_MAX;
        return static_cast<std::uint64_t>(to_go_m / per_step_m) + 2;
    }

private:
    struct Axle {
        double x_m = 0.0, spring_npm = 0.0, bump_npm = 0.0, damping_nspm = 0.0, mass_kg = 0.0, tire_npm = 0.0,
               d0_m = 0.0, e0_m = 0.0, clearance_m = 0.0;
        double spring_force0_n = 0.0, tire_force0_n = 0.0;
        double rate_per_energy = 0.0;  // |d'|^2 <= 2 E rate_per_energy (Cauchy-Schwarz)
    };
    Axle axle(double x_m, double k, double kb, double clearance_m, double c, double m, double kt,
              const AxleEquilibrium& e) const {
        Axle a;
        a.x_m = x_m;
        a.spring_npm = k;
        a.bump_npm = kb;
        a.damping_nspm = c;
        a.mass_kg = m;
        a.tire_npm = kt;
        a.d0_m = e.spring_compression_m;
        a.e0_m = e.tire_compression_m;
        a.clearance_m = clearance_m;
        a.spring_force0_n =
            spring_force<double>(k, p_.spring_beta_per_m, a.d0_m, f_.spring);  // the model's law
        a.tire_force0_n = kt * a.e0_m;
        a.rate_per_energy = 1.0 / m + 1.0 / p_.sprung_mass_kg + x_m * x_m / p_.pitch_inertia_kgm2;
        return a;
    }
    double spring_energy(const Axle& a, double d) const {
        double u = 0.5 * a.spring_npm * d * d;
        if (f_.spring && d > 0.0) u += a.spring_npm * p_.spring_beta_per_m * d * d * d / 3.0;
        return u;
    }
    // U(d) - U(d0) - S(d0)(d - d0), in the form that does not cancel where it can.
    double spring_term(const Axle& a, double d) const {
        const double x = d - a.d0_m;
        if (!f_.spring) return 0.5 * a.spring_npm * x * x;
        if (d >= 0.0 && a.d0_m >= 0.0)
            return 0.5 * a.spring_npm * x * x +
                   a.spring_npm * p_.spring_beta_per_m * x * x * (a.d0_m + x / 3.0);
        return spring_energy(a, d) - spring_energy(a, a.d0_m) - a.spring_force0_n * x;
    }
    double tire_term(const Axle& a, double e) const {
        const double x = e - a.e0_m;
        if (!f_.tire_liftoff || e > 0.0) return 0.5 * a.tire_npm * x * x;
        // Off the road: the spring's energy is gone, what is left of the term.
        return 0.5 * a.tire_npm * a.e0_m * a.e0_m - a.tire_force0_n * e;
    }

    bool usable_ = false;
    VehicleParams p_{};
    ModelFeatures f_{};
    StaticEquilibrium eq_{};
    Axle axle_[2]{};
    double point_arm_m_ = 0.0;
};

}  // namespace halftruck::host
