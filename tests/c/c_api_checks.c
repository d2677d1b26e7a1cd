#include "c_api_checks.h"

#include <string.h>

#include "c_api_drive.h"

#define CHECK(cond)                      \
    do {                                 \
        if (!(cond)) {                   \
            report(__FILE__ ": " #cond); \
            ++failed;                    \
        }                                \
    } while (0)

/* Static storage, as an ECU holds it: no heap anywhere. */
static halftruck_monitor drive_monitor;
static halftruck_monitor refusal_monitor;
static halftruck_monitor fresh_monitor;

int check_identity(report_fn report, const char* expected_version, const char* expected_scalar) {
    int failed = 0;
    CHECK(strcmp(halftruck_version(), expected_version) == 0);
    CHECK(strcmp(halftruck_scalar(), expected_scalar) == 0);
    CHECK(sizeof(drive_monitor.storage) >= HALFTRUCK_MONITOR_BYTES);
    CHECK(strcmp(halftruck_status_name(HALFTRUCK_OK), "ok") == 0);
    CHECK(strcmp(halftruck_status_name(HALFTRUCK_MAP_REFUSED), "map_refused") == 0);
    CHECK(strcmp(halftruck_fault_name(0), "none") == 0);
    CHECK(strcmp(halftruck_fault_name(255), "unknown") == 0);
    CHECK(strcmp(halftruck_warning_reason_name(1), "limit_ahead") == 0);
    CHECK(strcmp(halftruck_warning_reason_name(3), "measured_iso2631") == 0);
    CHECK(strcmp(halftruck_warning_reason_name(4), "unknown") == 0);
    CHECK(strcmp(halftruck_limit_state_name(1), "ready") == 0);
    return failed;
}

/* What every drive must give, whatever it is judged by: a clean run that warns
 * before the hump, within the ECU's budget, every tick naming the metric. */
static int check_drive_common(report_fn report, const drive_result* r) {
    int failed = 0;
    CHECK(r->init_status == HALFTRUCK_OK);
    CHECK(r->worst_step_status == HALFTRUCK_OK);
    CHECK(r->warned_before_hump);
    CHECK(r->fault_ticks == 0);
    CHECK(r->max_steps_per_tick <= 25);
    CHECK(r->outputs_metric_matched);
    return failed;
}

/* The drive warns before the hump, within the tick's budget, with no fault.
 * The limit ahead when it warns is no lower than the hump's (25.3 km/h, less
 * the ECU search's 0.5 km/h resolution) and below the truck's 36 km/h less
 * the 2 km/h margin: the band search asks only about the speeds the truck
 * can reach, and a bound below them is answer enough to warn. */
int check_drive(report_fn report) {
    drive_result r;
    int failed;
    drive_run(&drive_monitor, HALFTRUCK_METRIC_RCL, &r);
    failed = check_drive_common(report, &r);
    CHECK(r.warning_on_x_m > 0.0);
    CHECK(r.limit_at_warning_kmh >= 25.3 - 0.5 && r.limit_at_warning_kmh <= 36.0 - 2.0);
    CHECK(r.max_predicted_wk_rms_mps2 == 0.0);
    return failed;
}

/* The same drive judged by ISO 2631-1 (MTVV at most 0.315 m/s^2): it warns
 * before the hump too, its limit ahead no lower than the hump's ISO limit
 * (ISO_HUMP_LIMIT_KMH, from halftruck limit --metric iso2631 on the same
 * hump, less the 0.5 km/h resolution) and under 38 km/h: it warns when the
 * speed, at most 36 km/h, is above the limit less the 2 km/h margin (the
 * band search's answer may be a bound above the true limit, 34.06 km/h here).
 * The twin's running RMS over the hump at 36 km/h, above that limit, exceeds
 * 0.315 m/s^2. */
#define ISO_HUMP_LIMIT_KMH 28.3
int check_iso_drive(report_fn report) {
    drive_result r;
    int failed;
    drive_run(&drive_monitor, HALFTRUCK_METRIC_ISO2631, &r);
    failed = check_drive_common(report, &r);
    CHECK(r.limit_at_warning_kmh >= ISO_HUMP_LIMIT_KMH - 0.5 && r.limit_at_warning_kmh < 36.0 + 2.0);
    CHECK(r.max_predicted_wk_rms_mps2 > 0.315);
    return failed;
}

int check_refusals(report_fn report) {
    int failed = 0;
    static int16_t counts[DRIVE_ROUTE_SAMPLES];
    static const uint8_t not_a_map[64] = {0};
    halftruck_route route;
    halftruck_vehicle truck;
    halftruck_calibration cal;
    halftruck_setup setup;
    halftruck_inputs in;
    halftruck_outputs out;

    drive_route(counts, &route);
    halftruck_vehicle_damped_example(&truck);
    halftruck_calibration_defaults(&cal);
    drive_inputs(0, &in);

    /* Null pointers and a monitor never initialised. */
    CHECK(halftruck_calibration_defaults(NULL) == HALFTRUCK_NULL_ARGUMENT);
    CHECK(halftruck_monitor_init(NULL, &truck, &route, &cal, &setup) == HALFTRUCK_NULL_ARGUMENT);
    CHECK(setup.status == HALFTRUCK_NULL_ARGUMENT);
    CHECK(halftruck_monitor_init(&refusal_monitor, &truck, NULL, &cal, &setup) == HALFTRUCK_NULL_ARGUMENT);
    CHECK(halftruck_monitor_step(&fresh_monitor, &in, &out) == HALFTRUCK_NOT_INITIALIZED);
    CHECK(halftruck_monitor_step(&fresh_monitor, NULL, &out) == HALFTRUCK_NULL_ARGUMENT);
    CHECK(halftruck_monitor_attach_map(&fresh_monitor, not_a_map, sizeof not_a_map, &setup) ==
          HALFTRUCK_NOT_INITIALIZED);

    /* A calibration field out of range is named. */
    cal.model_dt_s = 0.0;
    CHECK(halftruck_monitor_init(&refusal_monitor, &truck, &route, &cal, &setup) ==
          HALFTRUCK_INVALID_CALIBRATION);
    CHECK(strcmp(setup.calibration_field, "model_dt_s") == 0);
    /* Refused, the monitor does not step. */
    CHECK(halftruck_monitor_step(&refusal_monitor, &in, &out) == HALFTRUCK_NOT_INITIALIZED);
    halftruck_calibration_defaults(&cal);
    CHECK(cal.metric == HALFTRUCK_METRIC_RCL);
    CHECK(cal.limit_mps2 == 0.315);

    /* A metric that is neither, and ISO 2631-1 at a tick that is not the model's step. */
    cal.metric = 7;
    CHECK(halftruck_monitor_init(&refusal_monitor, &truck, &route, &cal, &setup) ==
          HALFTRUCK_INVALID_CALIBRATION);
    CHECK(strcmp(setup.calibration_field, "metric") == 0);
    cal.metric = HALFTRUCK_METRIC_ISO2631;
    cal.tick_period_s = 10.0 * cal.model_dt_s;
    CHECK(halftruck_monitor_init(&refusal_monitor, &truck, &route, &cal, &setup) ==
          HALFTRUCK_INVALID_CALIBRATION);
    CHECK(strcmp(setup.calibration_field, "metric") == 0);
    halftruck_calibration_defaults(&cal);
    cal.limit_mps2 = -0.315;
    CHECK(halftruck_monitor_init(&refusal_monitor, &truck, &route, &cal, &setup) ==
          HALFTRUCK_INVALID_CALIBRATION);
    CHECK(strcmp(setup.calibration_field, "limit_mps2") == 0);
    halftruck_calibration_defaults(&cal);

    /* So is a vehicle's parameter, with why. */
    truck.sprung_mass_kg = -1.0;
    CHECK(halftruck_monitor_init(&refusal_monitor, &truck, &route, &cal, &setup) ==
          HALFTRUCK_INVALID_VEHICLE);
    CHECK(strcmp(setup.vehicle_field, "sprung_mass_kg") == 0);
    CHECK(strlen(setup.vehicle_problem) > 0);
    halftruck_vehicle_damped_example(&truck);

    /* A route of one sample. */
    route.count = 1;
    CHECK(halftruck_monitor_init(&refusal_monitor, &truck, &route, &cal, &setup) == HALFTRUCK_INVALID_ROUTE);
    CHECK(strlen(setup.route_problem) > 0);
    route.count = DRIVE_ROUTE_SAMPLES;

    /* A map that is not one: refused, the fault map_refused on, the own search kept. */
    CHECK(halftruck_monitor_init(&refusal_monitor, &truck, &route, &cal, &setup) == HALFTRUCK_OK);
    CHECK(setup.status == HALFTRUCK_OK);
    CHECK(halftruck_monitor_attach_map(&refusal_monitor, not_a_map, sizeof not_a_map, &setup) ==
          HALFTRUCK_MAP_REFUSED);
    CHECK(strlen(setup.map_problem) > 0);
    CHECK(halftruck_monitor_step(&refusal_monitor, &in, &out) == HALFTRUCK_OK);
    CHECK(out.fault == 1);
    CHECK(strcmp(halftruck_fault_name(out.fault_reason), "map_refused") == 0);
    CHECK(out.limit_from_map == 0);
    return failed;
}

int check_all(report_fn report, const char* expected_version, const char* expected_scalar) {
    int failed = check_identity(report, expected_version, expected_scalar);
    failed += check_drive(report);
    failed += check_iso_drive(report);
    failed += check_refusals(report);
    return failed;
}
