#include "c_api_drive.h"

/* sin^2(pi u) for u in [0, 1] by Bhaskara's approximation of sin (max error
 * 0.0016 of the amplitude: 0.1 mm of the hump's 60 mm, one count). */
static double sin_pi(double u) {
    const double v = u * (1.0 - u);
    return 16.0 * v / (5.0 - 4.0 * v);
}

void drive_route(int16_t counts[DRIVE_ROUTE_SAMPLES], halftruck_route* route) {
    size_t i;
    for (i = 0; i < DRIVE_ROUTE_SAMPLES; ++i) {
        const double x = 0.05 * (double)i;
        double z = 0.0;
        if (x > DRIVE_HUMP_START_M && x < DRIVE_HUMP_START_M + 10.0) {
            const double s = sin_pi((x - DRIVE_HUMP_START_M) / 10.0);
            z = 0.06 * s * s;
        }
        counts[i] = (int16_t)(z / 1e-4 + 0.5);
    }
    route->counts = counts;
    route->count = DRIVE_ROUTE_SAMPLES;
    route->spacing_m = 0.05;
    route->quantum_m = 1e-4;
    route->base_elevation_m = 0.0;
    route->begin_m = 0.0;
}

void drive_inputs(uint64_t tick, halftruck_inputs* in) {
    const double t = (double)tick * 1e-3 - 4.0;
    double v = t <= 0.0 ? 0.0 : 3.6 * 1.5 * t;
    if (v > 36.0) v = 36.0;
    in->time_us = tick * 1000u;
    in->speed_kmh = v;
    in->speed_valid = 1;
    in->speed_frame = (uint32_t)(tick / 10u);
    in->acc_mps2 = 0.0;
    in->acc_valid = 0;
    in->odometer_m = 0.0;
    in->odometer_valid = 0;
    in->sprung_mass_kg = 0.0;
    in->load_valid = 0;
    in->speed_error = 0;
    in->speed_timeout = 0;
    in->load_error = 0;
    in->load_timeout = 0;
}

static int16_t route_counts[DRIVE_ROUTE_SAMPLES];

void drive_run(halftruck_monitor* monitor, uint8_t metric, drive_result* r) {
    halftruck_route route;
    halftruck_vehicle truck;
    halftruck_calibration cal;
    halftruck_inputs in;
    halftruck_outputs out;
    uint64_t tick;
    drive_route(route_counts, &route);
    halftruck_vehicle_damped_example(&truck);
    halftruck_calibration_defaults(&cal);
    cal.budget_steps_per_tick = 25; /* the ECU's (docs/ecu.md) */
    cal.metric = metric;
    r->init_status = halftruck_monitor_init(monitor, &truck, &route, &cal, NULL);
    r->worst_step_status = HALFTRUCK_OK;
    r->warned_before_hump = 0;
    r->warning_on_x_m = -1.0;
    r->limit_at_warning_kmh = -1.0;
    r->fault_ticks = 0;
    r->max_steps_per_tick = 0;
    r->outputs_metric_matched = 1;
    r->max_predicted_wk_rms_mps2 = 0.0;
    if (r->init_status != HALFTRUCK_OK) return;
    for (tick = 0; tick < DRIVE_TICKS; ++tick) {
        halftruck_status s;
        drive_inputs(tick, &in);
        s = halftruck_monitor_step(monitor, &in, &out);
        if (s != HALFTRUCK_OK) {
            r->worst_step_status = s;
            return;
        }
        if (out.fault) ++r->fault_ticks;
        if (out.metric != metric) r->outputs_metric_matched = 0;
        if (out.predicted_wk_rms_mps2 > r->max_predicted_wk_rms_mps2)
            r->max_predicted_wk_rms_mps2 = out.predicted_wk_rms_mps2;
        if (out.steps_this_tick > r->max_steps_per_tick) r->max_steps_per_tick = out.steps_this_tick;
        if (out.warning && r->warning_on_x_m < 0.0) {
            r->warning_on_x_m = out.front_x_m;
            r->limit_at_warning_kmh = out.limit_ahead_kmh;
            r->warned_before_hump = out.front_x_m < DRIVE_HUMP_START_M;
        }
    }
}
