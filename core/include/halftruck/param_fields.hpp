// The table of parameter keys (spec section 2): one row per key, naming the
// field and the rule it must obey. The file reader and the validator both use it,
// so a key cannot be readable and yet unchecked.
#pragma once

#include "halftruck/vehicle_params.hpp"

namespace halftruck {

enum class ParamRule {
    positive,      // masses, inertia, stiffnesses: finite and > 0
    non_negative,  // dampings, beta, alpha, clearances, bump stiffnesses, gravity: finite and >= 0
    finite,        // geometry: any finite value
};

struct ParamField {
    const char* key;
    double VehicleParams::*member;
    ParamRule rule;
    bool VehicleParams::*given;  // set when the key is read, or nullptr
};

inline constexpr ParamField kParamFields[] = {
    {"sprung_mass_kg", &VehicleParams::sprung_mass_kg, ParamRule::positive, nullptr},
    {"pitch_inertia_kgm2", &VehicleParams::pitch_inertia_kgm2, ParamRule::positive, nullptr},
    {"front_unsprung_mass_kg", &VehicleParams::front_unsprung_mass_kg, ParamRule::positive, nullptr},
    {"rear_unsprung_mass_kg", &VehicleParams::rear_unsprung_mass_kg, ParamRule::positive, nullptr},
    {"front_damping_nspm", &VehicleParams::front_damping_nspm, ParamRule::non_negative, nullptr},
    {"rear_damping_nspm", &VehicleParams::rear_damping_nspm, ParamRule::non_negative, nullptr},
    {"front_tire_damping_nspm", &VehicleParams::front_tire_damping_nspm, ParamRule::non_negative, nullptr},
    {"rear_tire_damping_nspm", &VehicleParams::rear_tire_damping_nspm, ParamRule::non_negative, nullptr},
    {"front_stiffness_npm", &VehicleParams::front_stiffness_npm, ParamRule::positive, nullptr},
    {"rear_stiffness_npm", &VehicleParams::rear_stiffness_npm, ParamRule::positive, nullptr},
    {"front_tire_stiffness_npm", &VehicleParams::front_tire_stiffness_npm, ParamRule::positive, nullptr},
    {"rear_tire_stiffness_npm", &VehicleParams::rear_tire_stiffness_npm, ParamRule::positive, nullptr},
    {"front_axle_x_m", &VehicleParams::front_axle_x_m, ParamRule::finite, nullptr},
    {"rear_axle_x_m", &VehicleParams::rear_axle_x_m, ParamRule::finite, nullptr},
    {"front_mount_z_m", &VehicleParams::front_mount_z_m, ParamRule::finite, nullptr},
    {"rear_mount_z_m", &VehicleParams::rear_mount_z_m, ParamRule::finite, nullptr},
    {"spring_beta_per_m", &VehicleParams::spring_beta_per_m, ParamRule::non_negative, nullptr},
    {"damper_alpha_s_per_m", &VehicleParams::damper_alpha_s_per_m, ParamRule::non_negative, nullptr},
    {"front_bump_clearance_m", &VehicleParams::front_bump_clearance_m, ParamRule::non_negative, nullptr},
    {"rear_bump_clearance_m", &VehicleParams::rear_bump_clearance_m, ParamRule::non_negative, nullptr},
    {"front_bump_stiffness_npm", &VehicleParams::front_bump_stiffness_npm, ParamRule::non_negative,
     &VehicleParams::front_bump_stiffness_given},
    {"rear_bump_stiffness_npm", &VehicleParams::rear_bump_stiffness_npm, ParamRule::non_negative,
     &VehicleParams::rear_bump_stiffness_given},
    {"comfort_point_x_m", &VehicleParams::comfort_point_x_m, ParamRule::finite, nullptr},
    {"comfort_point_z_m", &VehicleParams::comfort_point_z_m, ParamRule::finite, nullptr},
    {"gravity_mps2", &VehicleParams::gravity_mps2, ParamRule::non_negative, nullptr},
};

inline constexpr int kParamFieldCount = sizeof(kParamFields) / sizeof(kParamFields[0]);

}  // namespace halftruck
