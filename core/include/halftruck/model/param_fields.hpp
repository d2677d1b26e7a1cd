// The table of parameter keys (spec section 2): one row per key, naming the
// field and the rule it must obey. The file reader and the validator both use it,
// so a key cannot be readable and yet unchecked.
#pragma once

#include "halftruck/model/vehicle_params.hpp"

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
    // The plausible range, inclusive (docs/model.md): wide enough for any
    // vehicle from a scale model to a 1 000 t body, narrow enough that every
    // coefficient the model folds from them (ratios of stiffness, damping and
    // load to mass, the static compressions) is a finite double.
    double min;
    double max;
    const char* unit;
};

// The ranges' bounds, by kind of quantity.
inline constexpr double kMinPositive = 1e-3;  // a gram, a millinewton a metre: the positive keys' floor
inline constexpr double kMaxMassKg = 1e6;
inline constexpr double kMaxInertiaKgm2 = 1e8;
inline constexpr double kMaxDampingNspm = 1e8;
inline constexpr double kMaxStiffnessNpm = 1e10;
inline constexpr double kMaxBumpStiffnessNpm = 1e11;  // 10 x the stiffest spring
inline constexpr double kMaxGeometryM = 100.0;
inline constexpr double kMaxClearanceM = 10.0;
inline constexpr double kMaxShapePerM = 1e3;  // beta (1/m) and alpha (s/m)
inline constexpr double kMaxGravityMps2 = 100.0;

inline constexpr ParamField kParamFields[] = {
    {"sprung_mass_kg", &VehicleParams::sprung_mass_kg, ParamRule::positive, nullptr, kMinPositive, kMaxMassKg,
     "kg"},
    {"pitch_inertia_kgm2", &VehicleParams::pitch_inertia_kgm2, ParamRule::positive, nullptr, kMinPositive,
     kMaxInertiaKgm2, "kg m^2"},
    {"front_unsprung_mass_kg", &VehicleParams::front_unsprung_mass_kg, ParamRule::positive, nullptr,
     kMinPositive, kMaxMassKg, "kg"},
    {"rear_unsprung_mass_kg", &VehicleParams::rear_unsprung_mass_kg, ParamRule::positive, nullptr,
     kMinPositive, kMaxMassKg, "kg"},
    {"front_damping_nspm", &VehicleParams::front_damping_nspm, ParamRule::non_negative, nullptr, 0.0,
     kMaxDampingNspm, "N s/m"},
    {"rear_damping_nspm", &VehicleParams::rear_damping_nspm, ParamRule::non_negative, nullptr, 0.0,
     kMaxDampingNspm, "N s/m"},
    {"front_tire_damping_nspm", &VehicleParams::front_tire_damping_nspm, ParamRule::non_negative, nullptr,
     0.0, kMaxDampingNspm, "N s/m"},
    {"rear_tire_damping_nspm", &VehicleParams::rear_tire_damping_nspm, ParamRule::non_negative, nullptr, 0.0,
     kMaxDampingNspm, "N s/m"},
    {"front_stiffness_npm", &VehicleParams::front_stiffness_npm, ParamRule::positive, nullptr, kMinPositive,
     kMaxStiffnessNpm, "N/m"},
    {"rear_stiffness_npm", &VehicleParams::rear_stiffness_npm, ParamRule::positive, nullptr, kMinPositive,
     kMaxStiffnessNpm, "N/m"},
    {"front_tire_stiffness_npm", &VehicleParams::front_tire_stiffness_npm, ParamRule::positive, nullptr,
     kMinPositive, kMaxStiffnessNpm, "N/m"},
    {"rear_tire_stiffness_npm", &VehicleParams::rear_tire_stiffness_npm, ParamRule::positive, nullptr,
     kMinPositive, kMaxStiffnessNpm, "N/m"},
    {"front_axle_x_m", &VehicleParams::front_axle_x_m, ParamRule::finite, nullptr, -kMaxGeometryM,
     kMaxGeometryM, "m"},
    {"rear_axle_x_m", &VehicleParams::rear_axle_x_m, ParamRule::finite, nullptr, -kMaxGeometryM,
     kMaxGeometryM, "m"},
    {"front_mount_z_m", &VehicleParams::front_mount_z_m, ParamRule::finite, nullptr, -kMaxGeometryM,
     kMaxGeometryM, "m"},
    {"rear_mount_z_m", &VehicleParams::rear_mount_z_m, ParamRule::finite, nullptr, -kMaxGeometryM,
     kMaxGeometryM, "m"},
    {"spring_beta_per_m", &VehicleParams::spring_beta_per_m, ParamRule::non_negative, nullptr, 0.0,
     kMaxShapePerM, "1/m"},
    {"damper_alpha_s_per_m", &VehicleParams::damper_alpha_s_per_m, ParamRule::non_negative, nullptr, 0.0,
     kMaxShapePerM, "s/m"},
    {"front_bump_clearance_m", &VehicleParams::front_bump_clearance_m, ParamRule::non_negative, nullptr, 0.0,
     kMaxClearanceM, "m"},
    {"rear_bump_clearance_m", &VehicleParams::rear_bump_clearance_m, ParamRule::non_negative, nullptr, 0.0,
     kMaxClearanceM, "m"},
    {"front_bump_stiffness_npm", &VehicleParams::front_bump_stiffness_npm, ParamRule::non_negative,
     &VehicleParams::front_bump_stiffness_given, 0.0, kMaxBumpStiffnessNpm, "N/m"},
    {"rear_bump_stiffness_npm", &VehicleParams::rear_bump_stiffness_npm, ParamRule::non_negative,
     &VehicleParams::rear_bump_stiffness_given, 0.0, kMaxBumpStiffnessNpm, "N/m"},
    {"comfort_point_x_m", &VehicleParams::comfort_point_x_m, ParamRule::finite, nullptr, -kMaxGeometryM,
     kMaxGeometryM, "m"},
    {"comfort_point_z_m", &VehicleParams::comfort_point_z_m, ParamRule::finite, nullptr, -kMaxGeometryM,
     kMaxGeometryM, "m"},
    {"gravity_mps2", &VehicleParams::gravity_mps2, ParamRule::non_negative, nullptr, 0.0, kMaxGravityMps2,
     "m/s^2"},
};

inline constexpr int kParamFieldCount = sizeof(kParamFields) / sizeof(kParamFields[0]);

}  // namespace halftruck
