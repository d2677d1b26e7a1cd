/* The C interface's test drive, shared by the host's C test and the ECU
 * image's (C99): a 100 m route at 5 cm with a 6 cm x 10 m half-sine hump at
 * 40 m (the damped truck's comfort limit there is 25.3 km/h), driven as the
 * firmware's self-test drives it: 4 s standing while the look-ahead
 * searches, then up at 1.5 m/s^2 to 36 km/h and over the hump. */
#ifndef HALFTRUCK_C_API_DRIVE_H
#define HALFTRUCK_C_API_DRIVE_H

#include <stddef.h>
#include <stdint.h>

#include "halftruck/halftruck.h"

#define DRIVE_ROUTE_SAMPLES 2001
#define DRIVE_TICKS 20000
#define DRIVE_HUMP_START_M 40.0

/* The route's counts of 0.1 mm, filled by drive_route(); a polynomial stands
 * in for the sine so that no libm is needed (within 0.1 mm of 0.06 sin^2). */
void drive_route(int16_t counts[DRIVE_ROUTE_SAMPLES], halftruck_route* route);
/* The drive's inputs at tick t (1 ms each). */
void drive_inputs(uint64_t tick, halftruck_inputs* in);

/* What a whole drive did, for the checks. */
typedef struct drive_result {
    halftruck_status init_status;
    halftruck_status worst_step_status;
    int warned_before_hump;      /* the speed warning was on before the front axle reached 40 m */
    double warning_on_x_m;       /* where it first came on */
    double limit_at_warning_kmh; /* the limit ahead when it came on */
    uint64_t fault_ticks;        /* ticks with any fault */
    uint32_t max_steps_per_tick;
    int outputs_metric_matched;       /* every tick's outputs named the calibration's metric */
    double max_predicted_wk_rms_mps2; /* the twin's MTVV (ISO 2631-1 only) */
} drive_result;

/* Runs the drive through the C interface with the ECU's budget (25 steps a
 * tick), judged by metric (HALFTRUCK_METRIC_RCL or HALFTRUCK_METRIC_ISO2631). */
void drive_run(halftruck_monitor* monitor, uint8_t metric, drive_result* result);

#endif
