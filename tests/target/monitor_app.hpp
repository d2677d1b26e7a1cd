// The firmware's application, shared by the emulated ECU and the host that
// computes its golden run: the comfort monitor at 1 kHz through ControllerLoop
// over a short route held in flash (16-bit counts), with a drive that stands
// while the look-ahead searches, then takes a hump too fast. What a run leaves
// behind is a digest (its events, samples of its outputs, its work), compared
// between the two sides.
#pragma once

#include <cstddef>
#include <cstdint>

#include "halftruck/monitor/comfort_monitor.hpp"
#include "halftruck/platform/controller_loop.hpp"
#include "halftruck/platform/controller_platform.hpp"

namespace halftruck::selftest {

// The route: 100 m at 5 cm, flat with a 0.06 m x 10 m half-sine hump at 40 m
// (comfort limit 25.3 km/h for the damped truck), 0.1 mm counts.
inline constexpr std::size_t kRouteSamples = 2001;
inline constexpr double kRouteSpacingM = 0.05;
inline constexpr double kRouteQuantumM = 1e-4;
inline constexpr double kHumpStartM = 40.0, kHumpLengthM = 10.0, kHumpHeightM = 0.06;

inline CompactRoute monitor_route(const std::int16_t* counts) {
    CompactRoute r;
    r.counts = counts;
    r.count = kRouteSamples;
    r.spacing_m = kRouteSpacingM;
    r.quantum_m = kRouteQuantumM;
    r.base_elevation_m = 0.0;
    r.begin_m = 0.0;
    return r;
}

// The ECU's calibration: the defaults with a budget of 25 model steps a tick
// (the default 200 is a host figure; see docs/ecu.md for what a tick costs).
inline constexpr MonitorCalibration firmware_calibration() {
    MonitorCalibration c = kDefaultMonitorCalibration;
    c.budget_steps_per_tick = 25;
    return c;
}
inline constexpr MonitorCalibration kFirmwareCalibration = firmware_calibration();

// The same judged by ISO 2631-1: the look-ahead searches each window for the
// MTVV at most 0.315 m/s^2 (the hump's limit 28.3 km/h), and the truck's
// accelerometer warns when its Wk-weighted 1 s running RMS passes 0.315.
inline constexpr MonitorCalibration firmware_iso_calibration() {
    MonitorCalibration c = firmware_calibration();
    c.metric = ComfortMetric::iso2631;
    c.has_accelerometer = true;
    return c;
}
inline constexpr MonitorCalibration kFirmwareIsoCalibration = firmware_iso_calibration();

// The drive: 4 s standing (the look-ahead searches the first windows), then up
// at 1.5 m/s^2 to 36 km/h (reached 33 m down the road), over the hump (limit
// 25.3 km/h) and on to the route's end. A bus frame every 10 ms.
inline constexpr std::uint64_t kDriveTicks = 20000;
inline double drive_speed_kmh(std::uint64_t tick) {
    const double t = static_cast<double>(tick) * 1e-3 - 4.0;
    if (t <= 0.0) return 0.0;
    const double v_kmh = 3.6 * 1.5 * t;
    return v_kmh < 36.0 ? v_kmh : 36.0;
}

// The accelerometer of the ISO drive: gravity, and while the truck stands
// (1 to 3 s) a 4 Hz triangle of 1 m/s^2 (RMS 0.58 m/s^2; Wk passes 4 Hz
// whole): the measured warning's burst, before the speed can warn. Exact in
// binary on both sides (no libm).
inline double drive_acc_mps2(std::uint64_t tick) {
    double a = 9.81;
    if (tick >= 1000 && tick < 3000) {
        const double phase = static_cast<double>(tick % 250) / 250.0;  // 250 ticks: 4 Hz
        a += phase < 0.25 ? 4.0 * phase : (phase < 0.75 ? 2.0 - 4.0 * phase : 4.0 * phase - 4.0);
    }
    return a;
}

// What both sides compare.
inline constexpr int kDigestEvents = 16;
inline constexpr int kDigestSamples = 40;  // every 500 ticks
struct MonitorDigest {
    int events = 0;
    std::uint32_t event_tick[kDigestEvents] = {};
    std::uint8_t event_kind[kDigestEvents] = {};  // 1 warning on, 2 off, 3 fault on, 4 fault off
    double event_x_m[kDigestEvents] = {};
    int samples = 0;
    double predicted_acc[kDigestSamples] = {};
    double limit_kmh[kDigestSamples] = {};
    std::uint8_t limit_state[kDigestSamples] = {};
    std::uint64_t total_steps = 0;
    std::uint64_t windows_searched = 0;
    std::uint32_t max_steps_per_tick = 0;
    std::uint64_t overruns = 0;
    std::uint64_t map_ticks = 0;  // ticks whose limit ahead came from a comfort-limit map
    // Ticks warning for the measured ISO 2631-1 weighted RMS (the ISO drive's burst).
    std::uint64_t measured_iso_ticks = 0;
};

// Fills the digest from every tick's outputs.
class DigestRecorder {
public:
    explicit DigestRecorder(MonitorDigest& d) : d_(d) {}
    void record(const MonitorOutputs& out) {
        if (ticks_ > 0) {
            if (out.warning != previous_.warning) add(out.warning ? 1 : 2, out);
            if (out.fault != previous_.fault) add(out.fault ? 3 : 4, out);
        }
        if (ticks_ % 500 == 0 && d_.samples < kDigestSamples) {
            d_.predicted_acc[d_.samples] = out.predicted_acc_mps2;
            d_.limit_kmh[d_.samples] = out.limit_known ? out.limit_ahead_kmh : -1.0;
            d_.limit_state[d_.samples] = static_cast<std::uint8_t>(out.limit_state);
            ++d_.samples;
        }
        if (out.steps_this_tick > d_.max_steps_per_tick) d_.max_steps_per_tick = out.steps_this_tick;
        d_.total_steps = out.total_steps;
        if (out.limit_from_map) ++d_.map_ticks;
        if (out.warning && out.warning_reason == WarningReason::measured_iso2631) ++d_.measured_iso_ticks;
        d_.windows_searched = out.windows_searched;
        previous_ = out;
        ++ticks_;
    }

private:
    void add(std::uint8_t kind, const MonitorOutputs& out) {
        if (d_.events >= kDigestEvents) return;
        d_.event_tick[d_.events] = static_cast<std::uint32_t>(ticks_);
        d_.event_kind[d_.events] = kind;
        d_.event_x_m[d_.events] = out.front_x_m;
        ++d_.events;
    }
    MonitorDigest& d_;
    MonitorOutputs previous_{};
    std::uint64_t ticks_ = 0;
};

// The drive's inputs for the tick at time_us (time in whole ticks of 1 ms).
// With an accelerometer (the ISO drive), its reading too.
inline void drive_inputs(std::uint64_t time_us, MonitorInputs& in, bool accelerometer = false) {
    const std::uint64_t tick = time_us / 1000;
    in.speed_kmh = drive_speed_kmh(tick);
    in.speed_valid = true;
    in.speed_frame = static_cast<std::uint32_t>(tick / 10);
    if (accelerometer) {
        in.acc_mps2 = drive_acc_mps2(tick);
        in.acc_valid = true;
    }
}

// The application: initialize() once, then step() once per tick, through the
// platform; the monitor in static storage on the ECU. Bus: the vehicle bus's
// node (j1939::Node) or none (NoBus, nothing of it compiled in).
template <typename S, typename Bus = NoBus>
class MonitorApp {
public:
    using Monitor = ComfortMonitor<S>;

    MonitorApp(ControllerPlatform& platform, const std::int16_t* counts)
        : route_(monitor_route(counts)), loop_(platform, monitor_) {}

    // With a comfort-limit map (flash, built on the host for this route), the
    // monitor reads its limits there; refused, initialize() fails (and the
    // monitor searches on board: map_status() says why).
    // The calibration is kept by address (static storage).
    bool initialize(const std::uint8_t* map = nullptr, std::size_t map_bytes = 0,
                    const MonitorCalibration& cal = kFirmwareCalibration) {
        const bool ok =
            loop_.initialize(damped_example_truck(), ModelFeatures::nonlinear(), route_, cal).ok();
        return ok && (map == nullptr || monitor_.attach_map(map, map_bytes) == MapStatus::ok);
    }
    MapStatus map_status() const { return monitor_.map_status(); }
    bool step() { return loop_.step(); }
    // The speed and load from the bus's frames, the monitor's message out on it.
    void attach_bus(Bus& bus) { loop_.attach_bus(bus); }
    const ControllerLoop<Monitor, Bus>& loop() const { return loop_; }
    const Monitor& monitor() const { return monitor_; }

private:
    CompactRoute route_;
    Monitor monitor_{};
    ControllerLoop<Monitor, Bus> loop_;
};

// The host's stand-in for the ECU's platform, for the golden run: a clock that
// jumps to each deadline (as the ECU's tick-quantised clock reads at its tick),
// the same drive, outputs into the digest.
class SimulatedPlatform final : public ControllerPlatform {
public:
    explicit SimulatedPlatform(DigestRecorder& recorder, bool accelerometer = false)
        : recorder_(recorder), accelerometer_(accelerometer) {}
    std::uint64_t now_us() override { return now_us_; }
    void wait_until_us(std::uint64_t deadline_us) override {
        if (deadline_us > now_us_) now_us_ = deadline_us;
    }
    bool read_inputs(MonitorInputs& in) override {
        // The drive's clock starts at the loop's first tick (as the firmware's).
        if (!started_) {
            start_us_ = now_us_;
            started_ = true;
        }
        if ((now_us_ - start_us_) / 1000 >= kDriveTicks) return false;
        drive_inputs(now_us_ - start_us_, in, accelerometer_);
        return true;
    }
    void set_warning(bool, WarningReason) override {}
    void publish(const MonitorOutputs& out) override { recorder_.record(out); }
    void log_line(const char*) override {}

private:
    DigestRecorder& recorder_;
    bool accelerometer_ = false;
    std::uint64_t now_us_ = 0;
    std::uint64_t start_us_ = 0;
    bool started_ = false;
};

}  // namespace halftruck::selftest
