// The comfort monitor's calibration: every threshold, margin, budget and window
// in one constant struct, as calibration data lives in flash (one
// `constexpr MonitorCalibration` per truck variant). Held in double: these are
// decisions about time, speed and distance, never model arithmetic.
#pragma once

#include <cstdint>

#include "halftruck/base/setup_code.hpp"
#include "halftruck/comfort/comfort_metric.hpp"
#include "halftruck/comfort/frequency_weighting.hpp"
#include "halftruck/comfort/ride_comfort.hpp"
#include "halftruck/limit/speed_limit_sweep.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

struct MonitorCalibration {
    // Timing. The task runs every tick_period_s; the model steps at model_dt_s,
    // as many steps per tick as the time since the last one holds.
    double tick_period_s = 0.001;
    double model_dt_s = 0.001;
    // The look-ahead search's runs step at search_dt_s: each step costs the
    // same instructions, so a longer one searches a window in fewer. Near the
    // comfort limit the spec's Runge-Kutta changes a run's peak RCL by a few
    // thousandths of a dB from 1 to 5 ms (docs/monitor.md). The search's ring
    // is fed blocks as long in time as the twin's (rms_block_samples of
    // model_dt_s), so those must be a whole number of search steps.
    double search_dt_s = 0.001;
    double late_tick_tolerance_s = 0.0005;  // a tick more than this after its due time is late

    // Comfort estimator: the 1 s running RMS, fed block mean squares of 10 steps
    // (100 entries a second: the "1 s window at 100 Hz" that fits an ECU's RAM).
    double rms_tau_s = 1.0;
    std::uint32_t rms_block_samples = 10;
    double limit_db = kComfortLimitDb;
    // What comfort is judged by, ahead and measured: the RCL (limit_db and
    // measured_rcl_on_db) or ISO 2631-1's MTVV, the largest 1 s running RMS of
    // the Wk-weighted acceleration, against limit_mps2 (the look-ahead's
    // search, a map's metric) and measured_iso_on_mps2 (the accelerometer's
    // warning; off below it less measured_iso_hysteresis_mps2). The weighting
    // runs at the model's step on the twin and the accelerometer alike, so
    // iso2631 needs the tick to be that step, and a step below 5 ms (the
    // 100 Hz band limit).
    ComfortMetric metric = ComfortMetric::rcl;
    double limit_mps2 = kIsoComfortLimitMps2;

    // Warning on speed: on when speed > limit ahead - margin; off only when
    // speed <= limit ahead - margin - hysteresis. Measured RCL: on above
    // measured_rcl_on_db, off below it minus its hysteresis.
    double warning_margin_kmh = 2.0;
    double warning_hysteresis_kmh = 2.0;
    double measured_rcl_on_db = kComfortLimitDb;
    double measured_rcl_hysteresis_db = 1.0;
    double measured_iso_on_mps2 = kIsoComfortLimitMps2;
    double measured_iso_hysteresis_mps2 = 0.035;  // about the RCL's 1 dB at 0.315 m/s^2
    double min_on_s = 2.0;                        // a warning once raised stays at least this long
    double min_off_s = 1.0;                       // and once cleared stays off at least this long
    // A speed fault holds the speed warning as it was for at most this long;
    // the measured-RCL warning keeps working through it.
    double speed_fault_hold_s = 5.0;

    // Look-ahead: the route is cut into windows of window_length_m every
    // window_hop_m; each is searched alone for its comfort limit. A window stands
    // for the middle hop of itself (its "core"): the rest is run-up and run-out.
    double window_length_m = 60.0;
    double window_hop_m = 30.0;
    // How far ahead the limit is wanted: lead_time_s at the current speed, at
    // least min_lookahead_m (see docs/monitor.md for why this is ready in time).
    double lead_time_s = 4.0;
    double min_lookahead_m = 20.0;
    // A window's limit applies from where its road first leaves a straight line
    // by this much (see lookahead_limits.hpp).
    double feature_threshold_m = 0.002;
    // A window that would start in a feature starts up to this much earlier.
    double window_start_search_m = 10.0;
    // The search of one window: a coarse sweep from 5 km/h in 10 km/h steps up
    // to 125 km/h, then bisection to 0.5 km/h (the spec's sweep is 1 km/h steps
    // to 150 and bisection to 0.1: about three times the work).
    SweepConfig sweep{5.0, 125.0, 10.0, 0.5};
    // Ask only about the speeds the truck can reach while a window is ahead:
    // the band of sweep speeds from the truck's speed less search_band_kmh to
    // the speed it reaches at the window's end accelerating at
    // search_accel_mps2, plus the warning's margin, hysteresis and
    // search_band_kmh (lookahead_limits.hpp). A window's answer holds while
    // the truck's speed stays in its band; beyond, the window is searched
    // again. The budget left over refines band answers into the spec's, at
    // most refine_steps_per_tick a tick (0: never; an ECU saves its mean load).
    // Off: the whole sweep for every window (the spec's limit, as a map holds it).
    bool search_speed_band = true;
    double search_band_kmh = 5.0;
    double search_accel_mps2 = 1.5;  // a brisk truck: faster, windows are searched again
    std::uint32_t refine_steps_per_tick = 1000000;
    // Model steps a tick may do in all: the digital twin's first, the look-ahead
    // search gets the rest.
    std::uint32_t budget_steps_per_tick = 200;
    // What the search charges the budget for a run's start (the model set up
    // at the run's speed), in model steps: on a part where a start costs
    // several steps' instructions, the worst tick is then the budget's, not
    // the budget and a start (0: a start is free, the host).
    std::uint32_t search_run_start_steps = 0;

    // Position: the speed integrated, corrected towards the odometer where the
    // truck has one. A new reading's difference from the integrated position is
    // made up at most odometer_correction_share of the speed plus
    // odometer_correction_mps, so a coarse odometer (1 m, 5 m steps as J1939
    // gives) moves the twin smoothly; a difference beyond odometer_jump_m is a
    // jump: the position takes the reading, and the twin and look-ahead restart there.
    double odometer_jump_m = 20.0;
    double odometer_correction_share = 0.2;
    double odometer_correction_mps = 0.5;

    // Input faults.
    bool has_accelerometer = false;  // acc_missing is a fault only when there is one
    // A load sensor gives the sprung mass that picks the map's payloads; without
    // one the map is read for the calibrated vehicle's mass.
    bool has_load_sensor = false;
    double max_speed_kmh = 150.0;       // above: speed_implausible
    double max_accel_mps2 = 4.0;        // a laden truck's best acceleration
    double max_decel_mps2 = 10.0;       // full braking, with some slack
    double speed_jump_slack_kmh = 1.0;  // on top of the rate: the bus signal's resolution
    double stale_timeout_s = 2.0;       // the speed frame counter must advance within this
    double max_abs_acc_mps2 = 30.0;     // a body acceleration beyond 3 g is a sensor fault
    double recovery_s = 1.0;            // good inputs for this long clear a fault
};

// The longest search step check_calibration() takes: at 10 ms a run's peak
// RCL near the limit is still within a hundredth of a dB of 1 ms's on the
// bundled route's roads (docs/monitor.md). Longer steps were not measured.
inline constexpr double kMaxSearchDtS = 0.01;

// The search's ring block in search steps: the twin's block in time
// (rms_block_samples * model_dt_s) over search_dt_s when that is a whole
// number (to a part in 10^9, as decimal steps give), else 0.
HALFTRUCK_SETUP constexpr std::uint32_t search_block_samples(const MonitorCalibration& c) {
    if (!(c.search_dt_s > 0.0) || !(c.model_dt_s > 0.0)) return 0;
    const double ratio = static_cast<double>(c.rms_block_samples) * c.model_dt_s / c.search_dt_s;
    if (!(ratio >= 1.0 - 1e-9) || ratio > 100000.0) return 0;
    // The whole number next to the ratio, below or above it.
    const auto below = static_cast<std::uint32_t>(ratio);
    const double tolerance = 1e-9 * ratio;
    if (ratio - static_cast<double>(below) < tolerance) return below;
    if (static_cast<double>(below) + 1.0 - ratio < tolerance) return below + 1;
    return 0;
}

// The ECU's calibration: the defaults.
inline constexpr MonitorCalibration kDefaultMonitorCalibration{};

struct CalibrationCheck {
    const char* field = nullptr;  // the first invalid field, or null
    constexpr bool ok() const { return field == nullptr; }
};

// The first field out of its range, by name.
HALFTRUCK_SETUP constexpr CalibrationCheck check_calibration(const MonitorCalibration& c) {
    const auto positive = [](double v) { return is_finite(v) && v > 0.0; };
    const auto not_negative = [](double v) { return is_finite(v) && v >= 0.0; };
    if (!positive(c.tick_period_s) || c.tick_period_s > 1.0) return {"tick_period_s"};
    if (!positive(c.model_dt_s) || c.model_dt_s > c.tick_period_s) return {"model_dt_s"};
    if (!not_negative(c.late_tick_tolerance_s)) return {"late_tick_tolerance_s"};
    if (!positive(c.rms_tau_s)) return {"rms_tau_s"};
    if (c.rms_block_samples < 1 || c.rms_block_samples > 100000) return {"rms_block_samples"};
    if (!positive(c.search_dt_s) || c.search_dt_s > kMaxSearchDtS || search_block_samples(c) == 0)
        return {"search_dt_s"};
    if (!is_finite(c.limit_db)) return {"limit_db"};
    if (c.metric != ComfortMetric::rcl && c.metric != ComfortMetric::iso2631) return {"metric"};
    if (c.metric == ComfortMetric::iso2631 &&
        (!(c.model_dt_s == c.tick_period_s) || !(c.model_dt_s * kWeightingWk.f2_hz < 0.5) ||
         !(c.search_dt_s * kWeightingWk.f2_hz < 0.5)))
        return {"metric"};
    if (!positive(c.limit_mps2) || c.limit_mps2 > 100.0) return {"limit_mps2"};
    if (!not_negative(c.warning_margin_kmh)) return {"warning_margin_kmh"};
    if (!not_negative(c.warning_hysteresis_kmh)) return {"warning_hysteresis_kmh"};
    if (!is_finite(c.measured_rcl_on_db)) return {"measured_rcl_on_db"};
    if (!not_negative(c.measured_rcl_hysteresis_db)) return {"measured_rcl_hysteresis_db"};
    if (!positive(c.measured_iso_on_mps2) || c.measured_iso_on_mps2 > 100.0) return {"measured_iso_on_mps2"};
    if (!not_negative(c.measured_iso_hysteresis_mps2) ||
        !(c.measured_iso_hysteresis_mps2 < c.measured_iso_on_mps2))
        return {"measured_iso_hysteresis_mps2"};
    if (!not_negative(c.min_on_s)) return {"min_on_s"};
    if (!not_negative(c.min_off_s)) return {"min_off_s"};
    if (!not_negative(c.speed_fault_hold_s) || c.speed_fault_hold_s > 3600.0) return {"speed_fault_hold_s"};
    if (!positive(c.window_length_m) || c.window_length_m > 10000.0) return {"window_length_m"};
    // Windows must overlap: the overlap is the run-up before an obstacle at a
    // window's start (lookahead_limits.hpp); hop == length leaves none.
    if (!positive(c.window_hop_m) || !(c.window_hop_m < c.window_length_m)) return {"window_hop_m"};
    if (!not_negative(c.lead_time_s) || c.lead_time_s > 600.0) return {"lead_time_s"};
    if (!not_negative(c.min_lookahead_m)) return {"min_lookahead_m"};
    if (!positive(c.feature_threshold_m)) return {"feature_threshold_m"};
    if (!not_negative(c.window_start_search_m) || c.window_start_search_m > 100.0)
        return {"window_start_search_m"};
    switch (check_sweep(c.sweep)) {  // a search that can end (speed_limit_sweep.hpp)
        case SweepField::v_lo_kmh:
            return {"sweep.v_lo_kmh"};
        case SweepField::v_hi_kmh:
            return {"sweep.v_hi_kmh"};
        case SweepField::sweep_step_kmh:
            return {"sweep.sweep_step_kmh"};
        case SweepField::resolution_kmh:
            return {"sweep.resolution_kmh"};
        case SweepField::none:
            break;
    }
    if (!not_negative(c.search_band_kmh) || c.search_band_kmh > 1000.0) return {"search_band_kmh"};
    if (!not_negative(c.search_accel_mps2) || c.search_accel_mps2 > 100.0) return {"search_accel_mps2"};
    // And one a window's search can afford: at most 1000 sweep speeds.
    if ((c.sweep.v_hi_kmh - c.sweep.v_lo_kmh) / c.sweep.sweep_step_kmh > 1000.0)
        return {"sweep.sweep_step_kmh"};
    // The twin needs its steps of a nominal tick, the search at least one more.
    if (static_cast<double>(c.budget_steps_per_tick) < c.tick_period_s / c.model_dt_s + 1.0)
        return {"budget_steps_per_tick"};
    if (c.search_run_start_steps > c.budget_steps_per_tick) return {"search_run_start_steps"};
    if (!positive(c.odometer_jump_m) || c.odometer_jump_m > 1e6) return {"odometer_jump_m"};
    if (!not_negative(c.odometer_correction_share) || c.odometer_correction_share > 10.0)
        return {"odometer_correction_share"};
    if (!not_negative(c.odometer_correction_mps) || c.odometer_correction_mps > 100.0)
        return {"odometer_correction_mps"};
    if (!positive(c.max_speed_kmh) || c.max_speed_kmh > 1000.0) return {"max_speed_kmh"};
    if (!positive(c.max_accel_mps2)) return {"max_accel_mps2"};
    if (!positive(c.max_decel_mps2)) return {"max_decel_mps2"};
    if (!not_negative(c.speed_jump_slack_kmh)) return {"speed_jump_slack_kmh"};
    if (!positive(c.stale_timeout_s)) return {"stale_timeout_s"};
    if (!positive(c.max_abs_acc_mps2)) return {"max_abs_acc_mps2"};
    if (!not_negative(c.recovery_s)) return {"recovery_s"};
    return {};
}

}  // namespace halftruck
