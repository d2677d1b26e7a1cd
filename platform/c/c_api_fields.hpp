// The fields the C interface's structs share with the core's, one list each:
// the conversions and their test (tests/host/c_api_fields_test.cpp) both come
// from these lists, so a field cannot be copied in one direction and not the other.
#pragma once

// X(c_name, cpp_name): the same number in both, as double (or the integer type).
#define HALFTRUCK_VEHICLE_FIELDS(X)                       \
    X(sprung_mass_kg, sprung_mass_kg)                     \
    X(pitch_inertia_kgm2, pitch_inertia_kgm2)             \
    X(front_unsprung_mass_kg, front_unsprung_mass_kg)     \
    X(rear_unsprung_mass_kg, rear_unsprung_mass_kg)       \
    X(front_damping_nspm, front_damping_nspm)             \
    X(rear_damping_nspm, rear_damping_nspm)               \
    X(front_tire_damping_nspm, front_tire_damping_nspm)   \
    X(rear_tire_damping_nspm, rear_tire_damping_nspm)     \
    X(front_stiffness_npm, front_stiffness_npm)           \
    X(rear_stiffness_npm, rear_stiffness_npm)             \
    X(front_tire_stiffness_npm, front_tire_stiffness_npm) \
    X(rear_tire_stiffness_npm, rear_tire_stiffness_npm)   \
    X(front_axle_x_m, front_axle_x_m)                     \
    X(rear_axle_x_m, rear_axle_x_m)                       \
    X(front_mount_z_m, front_mount_z_m)                   \
    X(rear_mount_z_m, rear_mount_z_m)                     \
    X(spring_beta_per_m, spring_beta_per_m)               \
    X(damper_alpha_s_per_m, damper_alpha_s_per_m)         \
    X(front_bump_clearance_m, front_bump_clearance_m)     \
    X(rear_bump_clearance_m, rear_bump_clearance_m)       \
    X(comfort_point_x_m, comfort_point_x_m)               \
    X(comfort_point_z_m, comfort_point_z_m)               \
    X(gravity_mps2, gravity_mps2)

// Numbers of the calibration (the sweep's four are its own list below).
#define HALFTRUCK_CALIBRATION_NUMBERS(X)                          \
    X(tick_period_s, tick_period_s)                               \
    X(model_dt_s, model_dt_s)                                     \
    X(search_dt_s, search_dt_s)                                   \
    X(late_tick_tolerance_s, late_tick_tolerance_s)               \
    X(rms_tau_s, rms_tau_s)                                       \
    X(rms_block_samples, rms_block_samples)                       \
    X(limit_db, limit_db)                                         \
    X(limit_mps2, limit_mps2)                                     \
    X(warning_margin_kmh, warning_margin_kmh)                     \
    X(warning_hysteresis_kmh, warning_hysteresis_kmh)             \
    X(measured_rcl_on_db, measured_rcl_on_db)                     \
    X(measured_rcl_hysteresis_db, measured_rcl_hysteresis_db)     \
    X(measured_iso_on_mps2, measured_iso_on_mps2)                 \
    X(measured_iso_hysteresis_mps2, measured_iso_hysteresis_mps2) \
    X(min_on_s, min_on_s)                                         \
    X(min_off_s, min_off_s)                                       \
    X(speed_fault_hold_s, speed_fault_hold_s)                     \
    X(window_length_m, window_length_m)                           \
    X(window_hop_m, window_hop_m)                                 \
    X(lead_time_s, lead_time_s)                                   \
    X(min_lookahead_m, min_lookahead_m)                           \
    X(feature_threshold_m, feature_threshold_m)                   \
    X(window_start_search_m, window_start_search_m)               \
    X(search_band_kmh, search_band_kmh)                           \
    X(search_accel_mps2, search_accel_mps2)                       \
    X(refine_steps_per_tick, refine_steps_per_tick)               \
    X(budget_steps_per_tick, budget_steps_per_tick)               \
    X(search_run_start_steps, search_run_start_steps)             \
    X(odometer_jump_m, odometer_jump_m)                           \
    X(odometer_correction_share, odometer_correction_share)       \
    X(odometer_correction_mps, odometer_correction_mps)           \
    X(max_speed_kmh, max_speed_kmh)                               \
    X(max_accel_mps2, max_accel_mps2)                             \
    X(max_decel_mps2, max_decel_mps2)                             \
    X(speed_jump_slack_kmh, speed_jump_slack_kmh)                 \
    X(stale_timeout_s, stale_timeout_s)                           \
    X(max_abs_acc_mps2, max_abs_acc_mps2)                         \
    X(recovery_s, recovery_s)

#define HALFTRUCK_CALIBRATION_FLAGS(X)      \
    X(search_speed_band, search_speed_band) \
    X(has_accelerometer, has_accelerometer) \
    X(has_load_sensor, has_load_sensor)

// Enumerations of the calibration, as uint8_t in C.
#define HALFTRUCK_CALIBRATION_ENUMS(X) X(metric, metric)

#define HALFTRUCK_SWEEP_FIELDS(X)     \
    X(sweep_from_kmh, v_lo_kmh)       \
    X(sweep_to_kmh, v_hi_kmh)         \
    X(sweep_step_kmh, sweep_step_kmh) \
    X(sweep_resolution_kmh, resolution_kmh)

#define HALFTRUCK_INPUT_NUMBERS(X) \
    X(time_us, time_us)            \
    X(speed_kmh, speed_kmh)        \
    X(speed_frame, speed_frame)    \
    X(acc_mps2, acc_mps2)          \
    X(odometer_m, odometer_m)      \
    X(sprung_mass_kg, sprung_mass_kg)

#define HALFTRUCK_INPUT_FLAGS(X)      \
    X(speed_valid, speed_valid)       \
    X(acc_valid, acc_valid)           \
    X(odometer_valid, odometer_valid) \
    X(load_valid, load_valid)         \
    X(speed_error, speed_error)       \
    X(speed_timeout, speed_timeout)   \
    X(load_error, load_error)         \
    X(load_timeout, load_timeout)

#define HALFTRUCK_OUTPUT_NUMBERS(X)                 \
    X(time_us, time_us)                             \
    X(speed_kmh, speed_kmh)                         \
    X(front_x_m, front_x_m)                         \
    X(predicted_acc_mps2, predicted_acc_mps2)       \
    X(predicted_rcl_db, predicted_rcl_db)           \
    X(limit_ahead_kmh, limit_ahead_kmh)             \
    X(limit_from_m, limit_from_m)                   \
    X(lookahead_m, lookahead_m)                     \
    X(measured_rcl_db, measured_rcl_db)             \
    X(predicted_wk_rms_mps2, predicted_wk_rms_mps2) \
    X(measured_wk_rms_mps2, measured_wk_rms_mps2)   \
    X(fault_bits, fault_bits)                       \
    X(steps_this_tick, steps_this_tick)             \
    X(twin_steps_this_tick, twin_steps_this_tick)   \
    X(total_steps, total_steps)                     \
    X(windows_searched, windows_searched)           \
    X(ticks, ticks)

#define HALFTRUCK_OUTPUT_FLAGS(X)             \
    X(warning, warning)                       \
    X(limit_known, limit_known)               \
    X(limit_below, limit_below)               \
    X(measured_rcl_valid, measured_rcl_valid) \
    X(fault, fault)                           \
    X(limit_from_map, limit_from_map)

#define HALFTRUCK_OUTPUT_ENUMS(X)     \
    X(warning_reason, warning_reason) \
    X(limit_state, limit_state)       \
    X(metric, metric)                 \
    X(fault_reason, fault_reason)
