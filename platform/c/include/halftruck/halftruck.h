/* halftruck's C interface: the comfort monitor for an ECU project in C, in
 * the manner of generated ECU code. Initialise once, step once a tick:
 *
 *     static halftruck_monitor monitor;          // static storage, no heap
 *     halftruck_calibration cal;
 *     halftruck_calibration_defaults(&cal);
 *     cal.budget_steps_per_tick = 25;            // the part's budget (docs/ecu.md)
 *     cal.search_dt_s = 0.005;                   // the search's step (docs/monitor.md)
 *     halftruck_vehicle truck;
 *     halftruck_vehicle_damped_example(&truck);
 *     if (halftruck_monitor_init(&monitor, &truck, &route, &cal, &setup) != HALFTRUCK_OK) ...
 *     each tick: halftruck_monitor_step(&monitor, &inputs, &outputs);
 *
 * C99, no allocation, nothing thrown across it; every function checks its
 * pointers and returns a status. The monitor computes in the scalar the
 * library was built for (halftruck_scalar(): "double", "float" or "fixed");
 * its storage size and alignment are constants of halftruck_config.h,
 * written by the build for that scalar and target. docs/integration.md. */
#ifndef HALFTRUCK_H
#define HALFTRUCK_H

#include <stddef.h>
#include <stdint.h>

#include "halftruck/halftruck_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The calibration's and the outputs' metric. */
#define HALFTRUCK_METRIC_RCL 0
#define HALFTRUCK_METRIC_ISO2631 1

/* What a call returns. */
typedef enum halftruck_status {
    HALFTRUCK_OK = 0,
    HALFTRUCK_NULL_ARGUMENT = 1,       /* a pointer that must not be null was */
    HALFTRUCK_INVALID_CALIBRATION = 2, /* setup->calibration_field names it */
    HALFTRUCK_INVALID_VEHICLE = 3,     /* setup->vehicle_field and setup->vehicle_problem say why */
    HALFTRUCK_INVALID_ROUTE = 4,       /* the route's table or heights */
    HALFTRUCK_WINDOW_NOT_FITTING = 5,  /* rms_tau_s / (model_dt_s * rms_block_samples) too large */
    HALFTRUCK_SEARCH_NOT_STARTING = 6, /* a window's limit search refused its set-up */
    HALFTRUCK_NOT_INITIALIZED = 7,     /* step or attach before a successful init */
    HALFTRUCK_MAP_REFUSED = 8          /* the map did not open: setup->map_problem; own search goes on */
} halftruck_status;

/* The truck (docs/model.md, the parameter file's fields of the same names). */
typedef struct halftruck_vehicle {
    double sprung_mass_kg;
    double pitch_inertia_kgm2;
    double front_unsprung_mass_kg;
    double rear_unsprung_mass_kg;
    double front_damping_nspm;
    double rear_damping_nspm;
    double front_tire_damping_nspm;
    double rear_tire_damping_nspm;
    double front_stiffness_npm;
    double rear_stiffness_npm;
    double front_tire_stiffness_npm;
    double rear_tire_stiffness_npm;
    double front_axle_x_m;
    double rear_axle_x_m;
    double front_mount_z_m;
    double rear_mount_z_m;
    double spring_beta_per_m;
    double damper_alpha_s_per_m;
    double front_bump_clearance_m;
    double rear_bump_clearance_m;
    double front_bump_stiffness_npm; /* 0: ten times the spring's */
    double rear_bump_stiffness_npm;  /* 0: ten times the spring's */
    double comfort_point_x_m;
    double comfort_point_z_m;
    double gravity_mps2;
} halftruck_vehicle;

/* The route in flash: heights as 16-bit counts of quantum_m above
 * base_elevation_m, every spacing_m from begin_m. Caller-owned: it must
 * outlive the monitor. */
typedef struct halftruck_route {
    const int16_t* counts;
    size_t count;
    double spacing_m;
    double quantum_m;
    double base_elevation_m;
    double begin_m;
} halftruck_route;

/* The monitor's calibration (docs/monitor.md: each field, its unit and range). */
typedef struct halftruck_calibration {
    double tick_period_s;
    double model_dt_s;
    double search_dt_s; /* the look-ahead search's step: a whole number of them in rms_block_samples *
                           model_dt_s */
    double late_tick_tolerance_s;
    double rms_tau_s;
    uint32_t rms_block_samples;
    double limit_db;
    /* What comfort is judged by: HALFTRUCK_METRIC_RCL (limit_db,
     * measured_rcl_on_db) or HALFTRUCK_METRIC_ISO2631, ISO 2631-1's MTVV of the
     * Wk-weighted acceleration (limit_mps2, measured_iso_on_mps2; it needs
     * tick_period_s == model_dt_s). */
    uint8_t metric;
    double limit_mps2;
    double warning_margin_kmh;
    double warning_hysteresis_kmh;
    double measured_rcl_on_db;
    double measured_rcl_hysteresis_db;
    double measured_iso_on_mps2;
    double measured_iso_hysteresis_mps2;
    double min_on_s;
    double min_off_s;
    double speed_fault_hold_s;
    double window_length_m;
    double window_hop_m;
    double lead_time_s;
    double min_lookahead_m;
    double feature_threshold_m;
    double window_start_search_m;
    double sweep_from_kmh;
    double sweep_to_kmh;
    double sweep_step_kmh;
    double sweep_resolution_kmh;
    uint8_t search_speed_band; /* 0 or 1 */
    double search_band_kmh;
    double search_accel_mps2;
    uint32_t refine_steps_per_tick;
    uint32_t budget_steps_per_tick;
    uint32_t search_run_start_steps;
    double odometer_jump_m;
    double odometer_correction_share;
    double odometer_correction_mps;
    uint8_t has_accelerometer; /* 0 or 1 */
    uint8_t has_load_sensor;   /* 0 or 1 */
    double max_speed_kmh;
    double max_accel_mps2;
    double max_decel_mps2;
    double speed_jump_slack_kmh;
    double stale_timeout_s;
    double max_abs_acc_mps2;
    double recovery_s;
} halftruck_calibration;

/* What the monitor reads each tick. The flags are 0 or 1. */
typedef struct halftruck_inputs {
    uint64_t time_us; /* the platform's clock at the tick */
    double speed_kmh; /* from the bus, with its validity and frame counter */
    uint8_t speed_valid;
    uint32_t speed_frame;
    double acc_mps2; /* the body's measured vertical acceleration, if fitted */
    uint8_t acc_valid;
    double odometer_m; /* distance along the route, if given */
    uint8_t odometer_valid;
    double sprung_mass_kg; /* from the axle loads, if measured */
    uint8_t load_valid;
    /* Why a speed or load is not valid, where the bus says (docs/can.md): the
     * sender's error indicator, or its message stopped coming. Neither: not available. */
    uint8_t speed_error;
    uint8_t speed_timeout;
    uint8_t load_error;
    uint8_t load_timeout;
} halftruck_inputs;

/* What the monitor decided this tick (docs/monitor.md). The reasons and
 * states are numbers whose names halftruck_*_name() give. */
typedef struct halftruck_outputs {
    uint64_t time_us;
    uint8_t warning;
    uint8_t warning_reason; /* halftruck_warning_reason_name() */
    double speed_kmh;
    double front_x_m;
    double predicted_acc_mps2;
    double predicted_rcl_db;
    uint8_t limit_state; /* halftruck_limit_state_name() */
    double limit_ahead_kmh;
    uint8_t limit_known;
    uint8_t limit_below;
    double limit_from_m;
    double lookahead_m;
    double measured_rcl_db;
    uint8_t measured_rcl_valid; /* the measured window is full (either metric) */
    /* The calibration's metric; with HALFTRUCK_METRIC_ISO2631 the twin's and
     * the accelerometer's 1 s running RMS of the Wk-weighted acceleration
     * (m/s^2; the rcl_db fields stay 0), with HALFTRUCK_METRIC_RCL these stay 0. */
    uint8_t metric;
    double predicted_wk_rms_mps2;
    double measured_wk_rms_mps2;
    uint8_t fault;
    uint8_t fault_reason; /* halftruck_fault_name() */
    uint32_t fault_bits;  /* bit n: fault reason n */
    uint32_t steps_this_tick;
    uint32_t twin_steps_this_tick;
    uint64_t total_steps;
    uint64_t windows_searched;
    uint64_t ticks;
    uint8_t limit_from_map;
} halftruck_outputs;

/* Why an init or a map was refused, in words (static strings, never null). */
typedef struct halftruck_setup {
    halftruck_status status;
    const char* calibration_field; /* "" unless HALFTRUCK_INVALID_CALIBRATION */
    const char* vehicle_field;     /* "" unless HALFTRUCK_INVALID_VEHICLE */
    const char* vehicle_problem;
    const char* route_problem; /* "" unless HALFTRUCK_INVALID_ROUTE */
    const char* map_problem;   /* "" unless a map was refused */
} halftruck_setup;

/* The monitor: static storage whose size and alignment the build knows. */
typedef struct halftruck_monitor {
    union {
        unsigned char bytes[HALFTRUCK_MONITOR_BYTES];
        HALFTRUCK_MONITOR_ALIGN_TYPE align;
    } storage;
    uint32_t magic; /* set by a successful init */
} halftruck_monitor;

/* The CMake project's version, "MAJOR.MINOR.PATCH". */
const char* halftruck_version(void);
/* The scalar the monitor computes in: "double", "float" or "fixed". */
const char* halftruck_scalar(void);

halftruck_status halftruck_calibration_defaults(halftruck_calibration* calibration);
/* The damped example truck of docs/model.md (the bundled drives' truck). */
halftruck_status halftruck_vehicle_damped_example(halftruck_vehicle* vehicle);

/* Checks everything, then readies the monitor (the twin at rest at the
 * route's start, the look-ahead empty). setup may be null. Not for the tick:
 * it costs a search's set-up. */
halftruck_status halftruck_monitor_init(halftruck_monitor* monitor, const halftruck_vehicle* vehicle,
                                        const halftruck_route* route,
                                        const halftruck_calibration* calibration, halftruck_setup* setup);
/* A comfort-limit map (`halftruck map --image`) for the route, after init.
 * Refused (CRC, route checksum, format): HALFTRUCK_MAP_REFUSED, the fault
 * map_refused stays on and the monitor keeps its own search. */
halftruck_status halftruck_monitor_attach_map(halftruck_monitor* monitor, const uint8_t* image, size_t bytes,
                                              halftruck_setup* setup);
/* One tick. Bounded work: at most budget_steps_per_tick model steps. */
halftruck_status halftruck_monitor_step(halftruck_monitor* monitor, const halftruck_inputs* inputs,
                                        halftruck_outputs* outputs);

const char* halftruck_status_name(halftruck_status status);
const char* halftruck_fault_name(uint8_t fault_reason);
const char* halftruck_warning_reason_name(uint8_t warning_reason);
const char* halftruck_limit_state_name(uint8_t limit_state);

#ifdef __cplusplus
}
#endif

#endif /* HALFTRUCK_H */
