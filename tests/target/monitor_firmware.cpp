// The firmware: the comfort monitor as the ECU's 1 kHz task (ControllerLoop on
// the Cortex-M platform: SysTick clock, warning lamp, semihosting log) over a
// route compiled into flash, driven by a drive compiled in too. It compares its
// run with the host's golden run of the same application and reports the cost
// of a tick, searching on board and again with the route's comfort-limit map
// in flash. Fixed point (the M3) must match bit for bit; float (the M4F) must
// give the same events and limits, and predicted accelerations within 10 ppm of
// their peak (newlib's sinf/cosf against glibc's: docs/ecu.md). The tick count
// starts 10 s before its 32-bit wrap (49.7 days at 1 kHz), so the drive crosses
// it: the host's run, which starts at 0, is matched only by a clock that does
// not fall back there. Then once more over the vehicle bus (bus_scenario.hpp):
// the speed and the axle loads as J1939 frames through the platform's CAN port,
// faults injected, every frame the monitor sends checked. Last, judged by ISO
// 2631-1 (the look-ahead by the MTVV, the accelerometer weighted by Wk), the
// RCL's map refused. The result is the emulator's exit status.
#include "bus_scenario.hpp"
#include "cortex_m_platform.hpp"
#include "golden_vectors.hpp"
#include "halftruck/platform/can/j1939_node.hpp"
#include "monitor_app.hpp"
#include "semihosting.hpp"
#include "stack_report.hpp"
#include "systick.hpp"
#include "target_config.hpp"
#include "target_text.hpp"

namespace {

using namespace halftruck;
using namespace halftruck::selftest;
using platform::semihost_write;

// The drive, as the vehicle bus would deliver it; and the time each step began.
class CompiledDrive final : public platform::InputSource {
public:
    explicit CompiledDrive(bool accelerometer = false) : accelerometer_(accelerometer) {}
    // For another run: the drive's clock starts again at the next tick.
    void restart() { started_ = false; }
    std::uint64_t drive_us(std::uint64_t now_us) const { return now_us - start_us_; }
    bool read(std::uint64_t now_us, MonitorInputs& in) override {
        // The drive's clock starts at the loop's first tick, as the host's
        // does: however long the monitor's set-up took, no tick of it is lost.
        if (!started_) {
            start_us_ = now_us;
            started_ = true;
        }
        const std::uint64_t drive_us = now_us - start_us_;
        if (drive_us / 1000 >= kDriveTicks) return false;
        drive_inputs(drive_us, in, accelerometer_);
        step_began_us_ = platform::now_us();
        return true;
    }
    std::uint64_t step_began_us() const { return step_began_us_; }

private:
    bool accelerometer_ = false;
    std::uint64_t start_us_ = 0;
    bool started_ = false;
    std::uint64_t step_began_us_ = 0;
};

// Every tick's outputs into the digest, and what each step cost.
class Recorder final : public platform::OutputSink {
public:
    Recorder(MonitorDigest& digest, const CompiledDrive& drive) : recorder_(digest), drive_(drive) {}
    void publish(const MonitorOutputs& out) override {
        recorder_.record(out);
        last_ = out;
        if (steps_ > 0 && !(out.time_us > last_time_us_)) ++clock_not_forward_;
        last_time_us_ = out.time_us;
        const std::uint64_t us_x1000 = (platform::now_us() - drive_.step_began_us()) * 1000;
        busy_ns_ += us_x1000;
        if (us_x1000 > worst_ns_) worst_ns_ = us_x1000;
        ++steps_;
    }
    // Under -icount shift=0 a nanosecond of virtual time is one instruction.
    double mean_instructions() const {
        return steps_ ? static_cast<double>(busy_ns_) / static_cast<double>(steps_) : 0.0;
    }
    double worst_instructions() const { return static_cast<double>(worst_ns_); }
    const MonitorOutputs& last() const { return last_; }
    // Ticks whose time was not after the tick before's.
    std::uint64_t clock_not_forward() const { return clock_not_forward_; }
    std::uint64_t last_time_us() const { return last_time_us_; }

private:
    DigestRecorder recorder_;
    const CompiledDrive& drive_;
    std::uint64_t busy_ns_ = 0, worst_ns_ = 0, steps_ = 0;
    std::uint64_t last_time_us_ = 0, clock_not_forward_ = 0;
    MonitorOutputs last_{};
};

// The bus the third run hears and the frames it sends, at the drive's time:
// the CAN controller's FIFO and mailboxes, here compiled in.
class CompiledBus final : public platform::CanPort {
public:
    CompiledBus(const CompiledDrive& drive, const Recorder& recorder, const platform::CortexMPlatform& p)
        : drive_(drive), recorder_(recorder), platform_(p) {}
    bool receive(CanFrame& f) override { return bus_.next(drive_.drive_us(tick_us()), f); }
    bool send(const CanFrame& f) override {
        check_.record(f, drive_.drive_us(tick_us()), recorder_.last(), platform_.warning_lamp());
        return true;
    }
    const SentFrameCheck& check() const { return check_; }

private:
    // The platform's clock: whole ticks.
    static std::uint64_t tick_us() { return platform::ticks() * (1000000u / platform::kTickHz); }
    const CompiledDrive& drive_;
    const Recorder& recorder_;
    const platform::CortexMPlatform& platform_;
    ScenarioBus bus_;
    SentFrameCheck check_;
};

// The first tick: 10 000 ticks (10 s) before the 32-bit count wraps, so that
// the first drive's 20 000 ticks cross it.
constexpr std::uint64_t kFirstTick = (std::uint64_t{1} << 32) - 10000u;

int check_clock(const Recorder& recorder) {
    const bool ok =
        recorder.clock_not_forward() == 0 && recorder.last_time_us() / 1000 > (kFirstTick + 10000u);
    semihost_write(Line()
                       .text(ok ? "ok   " : "FAIL ")
                       .text("the clock went forward every tick across the 32-bit tick count's wrap (")
                       .integer(static_cast<std::int64_t>(recorder.clock_not_forward()))
                       .text(" did not; last tick at ")
                       .integer(static_cast<std::int64_t>(recorder.last_time_us() / 1000))
                       .text(")\n")
                       .c_str());
    return ok ? 0 : 1;
}

#if defined(HALFTRUCK_TARGET_SCALAR_FIXED)
const MonitorDigest& kGolden = kGoldenMonitorFixed;
const MonitorDigest& kGoldenMap = kGoldenMonitorMapFixed;
const MonitorDigest& kGoldenIso = kGoldenMonitorIsoFixed;
constexpr double kAccBarPpm = 0.0;  // bit for bit
#else
const MonitorDigest& kGolden = kGoldenMonitorFloat;
const MonitorDigest& kGoldenMap = kGoldenMonitorMapFloat;
const MonitorDigest& kGoldenIso = kGoldenMonitorIsoFloat;
constexpr double kAccBarPpm = 10.0;
#endif

// In static storage, as firmware keeps them: the drive searching on board,
// then again with the route's comfort-limit map in flash (kMonitorMap).
// A third time over the vehicle bus, with the map; a fourth judged by ISO
// 2631-1, with the accelerometer (the ISO drive).
MonitorDigest g_digest, g_digest_map, g_digest_iso;
CompiledDrive g_drive, g_drive_map, g_drive_iso(true);
Recorder g_recorder(g_digest, g_drive), g_recorder_map(g_digest_map, g_drive_map),
    g_recorder_iso(g_digest_iso, g_drive_iso);
extern platform::CortexMPlatform g_platform_map;
CompiledBus g_bus(g_drive_map, g_recorder_map, g_platform_map);
platform::CortexMPlatform g_platform(g_drive, g_recorder),
    g_platform_map(g_drive_map, g_recorder_map, &g_bus), g_platform_iso(g_drive_iso, g_recorder_iso);
j1939::Node g_node;
MonitorApp<TargetScalar> g_app(g_platform, kMonitorRouteCounts),
    g_app_iso(g_platform_iso, kMonitorRouteCounts);
// With the J1939 node's code: the second run (the map, no bus attached) and the third (the bus).
MonitorApp<TargetScalar, j1939::Node> g_app_map(g_platform_map, kMonitorRouteCounts);

double magnitude(double v) {
    return v < 0 ? -v : v;
}

int compare(const MonitorDigest& run, const MonitorDigest& golden,
            const MonitorCalibration& cal = kFirmwareCalibration) {
    int failures = 0;
    const auto check = [&](bool ok, const char* what) {
        semihost_write(Line().text(ok ? "ok   " : "FAIL ").text(what).text("\n").c_str());
        failures += ok ? 0 : 1;
    };
    bool events_equal = run.events == golden.events;
    for (int i = 0; events_equal && i < run.events; ++i)
        events_equal = run.event_tick[i] == golden.event_tick[i] &&
                       run.event_kind[i] == golden.event_kind[i] &&
                       (kAccBarPpm > 0.0 || run.event_x_m[i] == golden.event_x_m[i]);
    check(events_equal, "warning and fault events: the host's, at the same ticks");
    bool limits_equal = run.samples == golden.samples;
    double peak = 0.0, worst = 0.0;
    for (int i = 0; limits_equal && i < run.samples; ++i) {
        limits_equal = run.limit_kmh[i] == golden.limit_kmh[i] && run.limit_state[i] == golden.limit_state[i];
        peak = magnitude(golden.predicted_acc[i]) > peak ? magnitude(golden.predicted_acc[i]) : peak;
    }
    for (int i = 0; i < run.samples; ++i) {
        const double e = magnitude(run.predicted_acc[i] - golden.predicted_acc[i]);
        worst = e > worst ? e : worst;
    }
    check(limits_equal, "comfort limit ahead every 0.5 s: the host's");
    const double worst_ppm = peak > 0.0 ? worst / peak * 1e6 : 0.0;
    semihost_write(Line()
                       .text("     predicted acceleration every 0.5 s: worst ")
                       .decimal(worst_ppm, 3)
                       .text(" ppm of the peak\n")
                       .c_str());
    check(kAccBarPpm == 0.0 ? worst == 0.0 : worst_ppm <= kAccBarPpm,
          kAccBarPpm == 0.0 ? "predicted acceleration: bit for bit" : "predicted acceleration within 10 ppm");
    check(run.total_steps == golden.total_steps && run.windows_searched == golden.windows_searched,
          "work: the same model steps and windows as the host");
    bool warned_before = false;
    for (int i = 0; i < run.events; ++i)
        warned_before = warned_before || (run.event_kind[i] == 1 && run.event_x_m[i] < kHumpStartM);
    check(warned_before, "the warning came on before the front axle reached the hump");
    check(run.max_steps_per_tick <= cal.budget_steps_per_tick, "no tick worked past its budget");
    check(run.measured_iso_ticks == golden.measured_iso_ticks,
          "ticks warning for the measured ISO 2631-1 weighted RMS: the host's");
    return failures;
}

}  // namespace

int main() {
    platform::systick_start(platform::kMps2CoreClockHz, platform::kTickHz, kFirstTick);
    semihost_write(Line()
                       .text("halftruck comfort monitor firmware, ")
                       .text(kTargetScalarName)
                       .text(" on ")
                       .text(kTargetCpuName)
                       .text("\n")
                       .c_str());
    if (!g_app.initialize()) {
        semihost_write("FAIL the monitor did not initialise\nFAILED\n");
        return 1;
    }
    while (g_app.step()) {
    }
    int failures = compare(g_digest, kGolden);
    failures += check_clock(g_recorder);
    const bool on_time = g_app.loop().overruns() == 0;
    semihost_write(Line()
                       .text(on_time ? "ok   " : "FAIL ")
                       .text("ticks ")
                       .integer(static_cast<std::int64_t>(kDriveTicks))
                       .text(", overruns ")
                       .integer(static_cast<std::int64_t>(g_app.loop().overruns()))
                       .text("\n")
                       .c_str());
    failures += on_time ? 0 : 1;
    semihost_write(Line()
                       .text("     instructions per monitor tick: mean ")
                       .decimal(g_recorder.mean_instructions(), 0)
                       .text(", worst ")
                       .decimal(g_recorder.worst_instructions(), 0)
                       .text(" (budget ")
                       .integer(static_cast<std::int64_t>(kFirmwareCalibration.budget_steps_per_tick))
                       .text(" model steps)\n")
                       .c_str());
    semihost_write(Line()
                       .text("     monitor RAM ")
                       .integer(static_cast<std::int64_t>(sizeof(ComfortMonitor<TargetScalar>)))
                       .text(" bytes; route in flash ")
                       .integer(static_cast<std::int64_t>(sizeof(kMonitorRouteCounts)))
                       .text(" bytes\n")
                       .c_str());
    // Again with the map: the limits read from flash, the search idle.
    semihost_write("with the route's comfort-limit map in flash:\n");
    if (!g_app_map.initialize(kMonitorMap, kMonitorMapBytes)) {
        semihost_write("FAIL the monitor did not initialise or refused the map\nFAILED\n");
        return 1;
    }
    while (g_app_map.step()) {
    }
    failures += compare(g_digest_map, kGoldenMap);
    const bool all_map = g_digest_map.map_ticks == kDriveTicks && g_app_map.monitor().has_map();
    semihost_write(Line()
                       .text(all_map ? "ok   " : "FAIL ")
                       .text("every tick's limit from the map (")
                       .integer(static_cast<std::int64_t>(g_digest_map.map_ticks))
                       .text(" of ")
                       .integer(static_cast<std::int64_t>(kDriveTicks))
                       .text(")\n")
                       .c_str());
    failures += all_map ? 0 : 1;
    semihost_write(Line()
                       .text("     instructions per monitor tick with the map: mean ")
                       .decimal(g_recorder_map.mean_instructions(), 0)
                       .text(", worst ")
                       .decimal(g_recorder_map.worst_instructions(), 0)
                       .text("; map in flash ")
                       .integer(static_cast<std::int64_t>(kMonitorMapBytes))
                       .text(" bytes\n")
                       .c_str());
    // Once more over the vehicle bus, the same monitor and map: its speed and
    // load from J1939 frames, faults injected, every frame it sends checked.
    semihost_write(
        "over the vehicle bus (J1939 CCVS1 and VW in, HTMON out), with the map and the axle loads:\n");
    g_node.reset(j1939::node_config_for(damped_example_truck()));
    g_app_map.attach_bus(g_node);
    g_drive_map.restart();
    if (!g_app_map.initialize(kMonitorMap, kMonitorMapBytes, kBusCalibration)) {
        semihost_write("FAIL the monitor did not initialise for the bus\nFAILED\n");
        return 1;
    }
    while (g_app_map.step()) {
    }
    for (int c = 0; c < SentFrameCheck::kChecks; ++c) {
        const auto check = static_cast<SentFrameCheck::Check>(c);
        const bool ok = g_bus.check().passed(check, kDriveTicks);
        semihost_write(
            Line().text(ok ? "ok   " : "FAIL ").text(SentFrameCheck::name(check)).text("\n").c_str());
        failures += ok ? 0 : 1;
    }
    semihost_write(Line()
                       .text("     frames sent ")
                       .integer(static_cast<std::int64_t>(g_node.sent()))
                       .text(", speed frames taken ")
                       .integer(static_cast<std::int64_t>(g_node.speed_frames()))
                       .text("; the warning first sent at x = ")
                       .decimal(g_bus.check().warned_at_m(), 2)
                       .text(" m; J1939 node RAM ")
                       .integer(static_cast<std::int64_t>(sizeof(j1939::Node)))
                       .text(" bytes\n")
                       .c_str());
    // Judged by ISO 2631-1: the look-ahead by the MTVV, the accelerometer by
    // its Wk-weighted running RMS; the RCL's map offered and refused.
    semihost_write("judged by ISO 2631-1 (MTVV at most 0.315 m/s^2), with the accelerometer:\n");
    const bool iso_up = g_app_iso.initialize(kMonitorMap, kMonitorMapBytes, kFirmwareIsoCalibration);
    const bool refused = !iso_up && g_app_iso.map_status() == MapStatus::metric_mismatch &&
                         g_app_iso.monitor().ready() && !g_app_iso.monitor().has_map();
    semihost_write(
        Line()
            .text(refused ? "ok   " : "FAIL ")
            .text("the RCL's map refused by the ISO 2631-1 monitor (metric_mismatch), its own search on\n")
            .c_str());
    failures += refused ? 0 : 1;
    if (!g_app_iso.monitor().ready()) {
        semihost_write("FAIL the ISO 2631-1 monitor did not initialise\nFAILED\n");
        return 1;
    }
    while (g_app_iso.step()) {
    }
    failures += compare(g_digest_iso, kGoldenIso, kFirmwareIsoCalibration);
    const bool measured_warned = g_digest_iso.measured_iso_ticks > 0;
    semihost_write(Line()
                       .text(measured_warned ? "ok   " : "FAIL ")
                       .text("the accelerometer's burst warned (measured_iso2631) for ")
                       .integer(static_cast<std::int64_t>(g_digest_iso.measured_iso_ticks))
                       .text(" ticks, overruns ")
                       .integer(static_cast<std::int64_t>(g_app_iso.loop().overruns()))
                       .text("\n")
                       .c_str());
    failures += measured_warned && g_app_iso.loop().overruns() == 0 ? 0 : 1;
    semihost_write(Line()
                       .text("     instructions per monitor tick judged by ISO 2631-1: mean ")
                       .decimal(g_recorder_iso.mean_instructions(), 0)
                       .text(", worst ")
                       .decimal(g_recorder_iso.worst_instructions(), 0)
                       .text("\n")
                       .c_str());
    failures += report_stack(512) ? 0 : 1;
    semihost_write(failures == 0 ? "PASS\n" : "FAILED\n");
    return failures;
}
