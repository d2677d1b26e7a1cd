// The truck's data (spec section 2). Calibration data: held in double, converted
// once into the model's own scalar when the model is initialised.
#pragma once

namespace halftruck {

struct VehicleParams {
    double sprung_mass_kg = 7000.0;
    double pitch_inertia_kgm2 = 30000.0;
    double front_unsprung_mass_kg = 600.0;
    double rear_unsprung_mass_kg = 900.0;
    double front_damping_nspm = 500.0;
    double rear_damping_nspm = 500.0;
    double front_tire_damping_nspm = 1000.0;
    double rear_tire_damping_nspm = 1000.0;
    double front_stiffness_npm = 450000.0;
    double rear_stiffness_npm = 700000.0;
    double front_tire_stiffness_npm = 3000000.0;
    double rear_tire_stiffness_npm = 3000000.0;
    double front_axle_x_m = 3.2;
    double rear_axle_x_m = -1.8;
    double front_mount_z_m = 0.0;
    double rear_mount_z_m = 0.0;
    double spring_beta_per_m = 0.3;
    double damper_alpha_s_per_m = 0.38;
    double front_bump_clearance_m = 0.08;
    double rear_bump_clearance_m = 0.08;
    // A bump-stop stiffness that was never given is 10 times the spring in use.
    double front_bump_stiffness_npm = 0.0;
    double rear_bump_stiffness_npm = 0.0;
    bool front_bump_stiffness_given = false;
    bool rear_bump_stiffness_given = false;
    double comfort_point_x_m = 0.0;
    double comfort_point_z_m = 0.0;
    double gravity_mps2 = 9.81;

    constexpr double wheelbase_m() const { return front_axle_x_m - rear_axle_x_m; }
    constexpr double front_bump_stiffness() const {
        return front_bump_stiffness_given ? front_bump_stiffness_npm : 10.0 * front_stiffness_npm;
    }
    constexpr double rear_bump_stiffness() const {
        return rear_bump_stiffness_given ? rear_bump_stiffness_npm : 10.0 * rear_stiffness_npm;
    }
};

// The paper's Table 2: the default truck.
constexpr VehicleParams paper_truck() {
    return VehicleParams{};
}

// Our damped example truck (spec section 2): body modes damped at about 17 and 20 %.
constexpr VehicleParams damped_example_truck() {
    VehicleParams p{};
    p.front_damping_nspm = 15000.0;
    p.rear_damping_nspm = 25000.0;
    return p;
}

}  // namespace halftruck
