// The ECU benchmark: the comfort monitor as the 1 kHz task over the bundled
// demo route (2.6 km in flash, 16-bit counts) and its comfort-limit map (in
// flash beside it), both C arrays written by `halftruck map --c-array
// --route-c-array` and linked in, as an integrator links them (docs/map.md).
// One drive, twice: with the map attached, and searching on board. The drive
// stands 10 s, accelerates at 1.5 m/s^2 to 90 km/h and holds it to the
// route's end. Prints the tick's cost (instructions: virtual time under
// QEMU's -icount shift=0) as "figure KEY VALUE" lines for build/bench/ecu.json
// (scripts/lib/ecu_json.py). Built only by ./scripts/bench ecu, which generates
// the data (HALFTRUCK_BENCH_DATA); not a test: its figures are measurements.
#include <cstddef>
#include <cstdint>

#include "cortex_m_platform.hpp"
#include "ecu_calibration.hpp"
#include "halftruck/monitor/comfort_monitor.hpp"
#include "halftruck/platform/controller_loop.hpp"
#include "semihosting.hpp"
#include "systick.hpp"
#include "target_config.hpp"
#include "target_text.hpp"

extern "C" {
extern const std::uint8_t bench_map[];
extern const std::size_t bench_map_size;
extern const std::int16_t bench_route_counts[];
extern const std::size_t bench_route_count;
extern const double bench_route_spacing_m, bench_route_quantum_m, bench_route_base_elevation_m,
    bench_route_begin_m;
}

namespace {

using namespace halftruck;
using namespace halftruck::selftest;
using platform::semihost_write;

constexpr double kStandS = 10.0, kAccelMps2 = 1.5, kCruiseKmh = 90.0;

CompactRoute bench_route() {
    CompactRoute r;
    r.counts = bench_route_counts;
    r.count = bench_route_count;
    r.spacing_m = bench_route_spacing_m;
    r.quantum_m = bench_route_quantum_m;
    r.base_elevation_m = bench_route_base_elevation_m;
    r.begin_m = bench_route_begin_m;
    return r;
}

// The drive in closed form: speed and distance at t.
struct DrivePoint {
    double speed_mps, x_m;
};
DrivePoint drive_at(double t_s) {
    const double v_top = kCruiseKmh / 3.6, t_up = v_top / kAccelMps2;
    const double t = t_s - kStandS;
    if (t <= 0.0) return {0.0, 0.0};
    if (t < t_up) return {kAccelMps2 * t, 0.5 * kAccelMps2 * t * t};
    return {v_top, 0.5 * kAccelMps2 * t_up * t_up + v_top * (t - t_up)};
}

class BenchDrive final : public platform::InputSource {
public:
    explicit BenchDrive(double end_m) : end_m_(end_m) {}
    bool read(std::uint64_t now_us, MonitorInputs& in) override {
        if (!started_) {
            start_us_ = now_us;
            started_ = true;
        }
        const std::uint64_t tick = (now_us - start_us_) / 1000;
        const DrivePoint p = drive_at(static_cast<double>(tick) * 1e-3);
        if (p.x_m > end_m_) return false;
        in.speed_kmh = 3.6 * p.speed_mps;
        in.speed_valid = true;
        in.speed_frame = static_cast<std::uint32_t>(tick / 10);
        step_began_us_ = platform::now_us();
        return true;
    }
    std::uint64_t step_began_us() const { return step_began_us_; }

private:
    double end_m_;
    std::uint64_t start_us_ = 0;
    bool started_ = false;
    std::uint64_t step_began_us_ = 0;
};

// Each tick's cost, and what the run did.
class BenchRecorder final : public platform::OutputSink {
public:
    explicit BenchRecorder(const BenchDrive& drive) : drive_(drive) {}
    void publish(const MonitorOutputs& out) override {
        const std::uint64_t ns = (platform::now_us() - drive_.step_began_us()) * 1000;
        busy_ns_ += ns;
        if (ns > worst_ns_) {
            worst_ns_ = ns;
            worst_tick_ = ticks_;
            worst_steps_ = out.steps_this_tick;
            worst_searched_ = out.windows_searched - last_searched_;
        }
        last_searched_ = out.windows_searched;
        ++ticks_;
        if (out.speed_kmh > 0.0 && out.limit_state == LimitState::not_ready) ++not_ready_moving_;
        if (out.limit_from_map) ++from_map_;
        if (out.warning && !warning_) ++warnings_;
        warning_ = out.warning;
        if (out.fault) ++fault_ticks_;
        if (out.speed_kmh > top_kmh_) top_kmh_ = out.speed_kmh;
        most_steps_ = out.steps_this_tick > most_steps_ ? out.steps_this_tick : most_steps_;
    }
    // Under -icount shift=0 a nanosecond of virtual time is one instruction.
    std::uint64_t mean() const { return ticks_ ? busy_ns_ / ticks_ : 0; }
    std::uint64_t worst() const { return worst_ns_; }
    std::uint64_t ticks_ = 0, not_ready_moving_ = 0, from_map_ = 0, warnings_ = 0, fault_ticks_ = 0;
    std::uint32_t most_steps_ = 0;
    std::uint64_t worst_tick_ = 0, worst_searched_ = 0, last_searched_ = 0;
    std::uint32_t worst_steps_ = 0;
    double top_kmh_ = 0.0;

private:
    const BenchDrive& drive_;
    std::uint64_t busy_ns_ = 0, worst_ns_ = 0;
    bool warning_ = false;
};

void figure(const char* key, std::int64_t value) {
    semihost_write(Line().text("figure ").text(key).text(" ").integer(value).text("\n").c_str());
}

using Monitor = ComfortMonitor<TargetScalar>;

// In static storage, as firmware keeps them: one monitor per run.
const CompactRoute g_route = bench_route();
Monitor g_monitor_map, g_monitor_search;

// One drive over the route; false when the monitor refused its set-up or the map.
bool run(Monitor& monitor, bool with_map, const char* key_mean, const char* key_worst) {
    BenchDrive drive(g_route.end_m() - 10.0);
    BenchRecorder recorder(drive);
    platform::CortexMPlatform platform(drive, recorder);
    ControllerLoop<Monitor> loop(platform, monitor);
    if (!loop.initialize(damped_example_truck(), ModelFeatures::nonlinear(), g_route, kEcuCalibration).ok()) {
        semihost_write("FAIL the monitor did not initialise\n");
        return false;
    }
    if (with_map && monitor.attach_map(bench_map, bench_map_size) != MapStatus::ok) {
        semihost_write("FAIL the map was refused\n");
        return false;
    }
    while (loop.step()) {
    }
    semihost_write(Line()
                       .text(with_map ? "with the map: " : "searching:    ")
                       .integer(static_cast<std::int64_t>(recorder.ticks_))
                       .text(" ticks to ")
                       .decimal(recorder.top_kmh_, 0)
                       .text(" km/h; instructions a tick mean ")
                       .integer(static_cast<std::int64_t>(recorder.mean()))
                       .text(", worst ")
                       .integer(static_cast<std::int64_t>(recorder.worst()))
                       .text("; ")
                       .integer(static_cast<std::int64_t>(recorder.warnings_))
                       .text(" warnings; limit not ready for ")
                       .integer(static_cast<std::int64_t>(recorder.not_ready_moving_))
                       .text(" ticks moving; ")
                       .integer(static_cast<std::int64_t>(recorder.from_map_))
                       .text(" ticks from the map\n")
                       .c_str());
    semihost_write(Line()
                       .text("              the worst tick: ")
                       .integer(static_cast<std::int64_t>(recorder.worst_tick_))
                       .text(", ")
                       .integer(static_cast<std::int64_t>(recorder.worst_steps_))
                       .text(" steps, ")
                       .integer(static_cast<std::int64_t>(recorder.worst_searched_))
                       .text(" windows finished\n")
                       .c_str());
    figure(key_mean, static_cast<std::int64_t>(recorder.mean()));
    figure(key_worst, static_cast<std::int64_t>(recorder.worst()));
    return !with_map || recorder.from_map_ + 1 >= recorder.ticks_;
}

}  // namespace

int main() {
    platform::systick_start();
    semihost_write(Line()
                       .text("halftruck ECU benchmark, ")
                       .text(kTargetScalarName)
                       .text(" on ")
                       .text(kTargetCpuName)
                       .text(": the bundled route, ")
                       .integer(static_cast<std::int64_t>(bench_route_count))
                       .text(" samples, map ")
                       .integer(static_cast<std::int64_t>(bench_map_size))
                       .text(" bytes\n")
                       .c_str());
    bool ok = run(g_monitor_map, true, "tick_instructions.map.mean", "tick_instructions.map.worst");
    ok =
        run(g_monitor_search, false, "tick_instructions.search.mean", "tick_instructions.search.worst") && ok;
    figure("ram_bytes", static_cast<std::int64_t>(sizeof(Monitor)));
    figure("budget_steps_per_tick", kEcuCalibration.budget_steps_per_tick);
    figure("run_start_steps", kEcuCalibration.search_run_start_steps);
    figure("search_dt_us", static_cast<std::int64_t>(kEcuCalibration.search_dt_s * 1e6 + 0.5));
    semihost_write(ok ? "PASS\n" : "FAILED\n");
    return ok ? 0 : 1;
}
