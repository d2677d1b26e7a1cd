// One replay of a recorded drive over a route: the controller loop, exactly as
// the ECU runs it (fixed rate, one monitor step per tick), through the host's
// ReplayPlatform, as fast as the host can. Collects the events and the summary;
// every tick's outputs go to a callback (the log writer, the plot).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "halftruck/model/model_features.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "halftruck/monitor/monitor_calibration.hpp"
#include "halftruck/monitor/monitor_signals.hpp"
#include "replay/drive_file.hpp"
#include "ride/ride_run.hpp"
#include "road/route_table.hpp"

namespace halftruck::host {

struct ReplayConfig {
    VehicleParams params{};
    ModelFeatures features = ModelFeatures::nonlinear();
    MonitorCalibration calibration{};
    Scalar scalar = Scalar::double_precision;
    std::vector<std::pair<double, double>> late_ticks;  // (at_s, delay_s)
    // The monitor's own J1939 message (docs/can.md) into ReplaySummary::sent_frames,
    // also for a drive file's rows (a CAN log's replay always sends it).
    bool send_frames = false;
};

// The monitor's tick rate: the calibration for `rate_hz` ticks a second, with
// the same model steps a second for the look-ahead as the 1 kHz default, and
// running-RMS blocks that make the measured window exactly 1 s of ticks (and
// the twin's 1 s of model steps). InputError unless the rate is a whole number
// of ticks a second from 1 to 1000 (the model steps at 1 ms).
MonitorCalibration calibration_for_rate(double rate_hz);

// The replay's monitor holds up to this many running-RMS block entries: 1 s of
// 1 ms model steps in blocks of 1 (the ECU's 100 suffice at multiples of 10 Hz).
inline constexpr std::size_t kReplayRmsCapacity = 1000;

struct ReplayEvent {
    double t_s = 0.0;
    double x_m = 0.0;
    double speed_kmh = 0.0;
    double limit_kmh = 0.0;  // NaN when not known
    double limit_from_m = 0.0;
    std::string kind;  // warning_on, warning_off, fault_on, fault_off
    std::string reason;
};

// One searched look-ahead window.
struct ReplayWindow {
    double from_m = 0.0, to_m = 0.0;              // the stretch searched alone
    double apply_from_m = 0.0, apply_to_m = 0.0;  // where its limit applies
    double limit_kmh = 0.0;
    std::string status;  // found, below_range, above_range, invalid
    std::uint64_t steps = 0;
    double done_t_s = 0.0;  // drive time its search finished
};

// One tick as the log shows it, in drive time.
struct ReplayTick {
    double t_s = 0.0;
    MonitorOutputs out;
};

struct ReplaySummary {
    std::uint64_t warnings = 0;       // warning_on events
    std::uint64_t faults = 0;         // fault_on events
    double seconds_over_limit = 0.0;  // speed above the limit ahead (known)
    double seconds_warning = 0.0;
    double seconds_limit_not_ready = 0.0;
    double seconds_limit_not_ready_moving = 0.0;  // of those, with the truck moving
    double seconds_predicted_over_limit = 0.0;    // the twin's RCL above 113 dB (or Wk RMS above the limit)
    double worst_predicted_rcl_db = 0.0;          // the RCL metric's (-inf with iso2631)
    double worst_measured_rcl_db = 0.0;           // NaN without a sound accelerometer; -inf for one reading 0
    // The iso2631 metric's: the largest 1 s running RMS of the Wk-weighted
    // acceleration over the drive, the twin's and the accelerometer's (their
    // MTVV; NaN without a sound accelerometer). 0 with the RCL.
    double predicted_mtvv_mps2 = 0.0;
    double measured_mtvv_mps2 = 0.0;
    // The same as an RMS: 0 for an accelerometer of zeros, NaN with no valid window.
    double worst_measured_rms_mps2 = 0.0;
    double duration_s = 0.0;
    double wall_s = 0.0;
    double realtime_factor = 0.0;
    double distance_m = 0.0;
    std::uint64_t ticks = 0;
    std::uint64_t total_steps = 0;
    std::uint32_t max_steps_per_tick = 0;
    std::uint64_t windows_searched = 0;
    std::uint64_t speed_resets = 0;  // windows searched again: the speed left their band
    std::uint64_t refinements = 0;   // band answers made the spec's in the budget left over
    std::uint64_t overruns = 0;
    std::uint64_t worst_window_steps = 0;
    double sustained_speed_kmh = 0.0;
    std::uint64_t saturations = 0;  // fixed point only
    std::vector<ReplayEvent> events;
    std::vector<ReplayWindow> windows;
    std::vector<std::string> log_lines;
    // The frames the monitor's J1939 node sent, at drive time (µs from the first row or line).
    std::vector<BusFrame> sent_frames;
};

using TickSink = std::function<void(const ReplayTick&)>;

// InputError when the monitor refuses its set-up (naming the calibration field,
// parameter or route problem).
ReplaySummary run_replay(const RouteTable& route, const Drive& drive, const ReplayConfig& config,
                         const TickSink& on_tick);

}  // namespace halftruck::host
