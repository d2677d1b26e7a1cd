// The fixed-rate loop on the 1 kHz SysTick tick, in virtual time (QEMU with
// -icount shift=0: one instruction is 1 ns, so a tick is 1 000 000
// instructions). Steps that finish within their tick give no overrun; a step
// made deliberately slow is flagged, and the ticks it spanned are skipped;
// and the core's own model step, as the app, keeps its deadline.
#include "fixed_rate_loop.hpp"

#include <cstdint>

#include "busy_loop.hpp"
#include "halftruck/model/ride_simulation.hpp"
#include "semihosting.hpp"
#include "stack_report.hpp"
#include "systick.hpp"
#include "target_config.hpp"
#include "target_text.hpp"

namespace {

using halftruck::platform::FixedRateLoop;
using halftruck::platform::semihost_write;
using halftruck::platform::SysTickClock;
using halftruck::selftest::Line;

int check(bool ok, const Line& what) {
    semihost_write(Line().text(ok ? "ok   " : "FAIL ").text(what.c_str()).text("\n").c_str());
    return ok ? 0 : 1;
}

// Each step busy for `normal` instructions, except step number `slow_step`
// (counted from 0), busy for `slow`.
struct BusyApp {
    std::uint32_t normal, slow, slow_step;
    int initialized = 0;
    std::uint32_t stepped = 0;
    void initialize() { ++initialized; }
    void step() {
        halftruck::selftest::busy_instructions((stepped == slow_step ? slow : normal) / 2);
        ++stepped;
    }
};

// The core as the controller's task: one model step per tick.
struct ModelApp {
    halftruck::RideSimulation<halftruck::selftest::TargetScalar> sim;
    bool ok = false;
    void initialize() {
        using T = halftruck::selftest::TargetScalar;
        ok = sim.initialize(
                    halftruck::damped_example_truck(), halftruck::ModelFeatures::nonlinear(),
                    halftruck::RoadSource<T>::half_sine(halftruck::selftest::target_length(0.06), 10.0, 1.0),
                    30.0 / 3.6, 0.001, 0.0)
                 .ok();
    }
    void step() { sim.step(); }
};

BusyApp g_on_time{200000u, 200000u, 0u};     // 0.2 ms of every 1 ms tick
BusyApp g_one_slow{200000u, 1500000u, 10u};  // step 10 takes 1.5 ms: spans one tick
BusyApp g_very_slow{200000u, 3200000u, 5u};  // step 5 takes 3.2 ms: spans three ticks
ModelApp g_model;

template <typename App>
int check_run(const char* name, App& app, std::uint32_t steps, std::uint32_t want_overruns,
              std::uint32_t want_skipped) {
    FixedRateLoop<App, SysTickClock> loop(app);
    const std::uint64_t t0 = halftruck::platform::ticks();
    loop.run(steps);
    const std::uint64_t elapsed = halftruck::platform::ticks() - t0;
    const bool ok = loop.steps() == steps && loop.overruns() == want_overruns &&
                    loop.overrun() == (want_overruns > 0) && loop.skipped_ticks() == want_skipped;
    return check(ok, Line()
                         .text(name)
                         .text(": ")
                         .integer(loop.steps())
                         .text(" steps in ")
                         .integer(static_cast<std::int64_t>(elapsed))
                         .text(" ticks, ")
                         .integer(loop.overruns())
                         .text(" overruns (want ")
                         .integer(want_overruns)
                         .text("), ")
                         .integer(loop.skipped_ticks())
                         .text(" ticks skipped (want ")
                         .integer(want_skipped)
                         .text("), worst step ")
                         .integer(static_cast<std::int64_t>(loop.worst_step_us()))
                         .text(" us"));
}

}  // namespace

int main() {
    using halftruck::selftest::kTargetCpuName;
    semihost_write(Line()
                       .text("fixed-rate loop on the 1 kHz tick, ")
                       .text(kTargetCpuName)
                       .text(", in virtual time\n")
                       .c_str());
    int failures = halftruck::platform::systick_start() ? 0 : 1;
    failures += check_run("steps of 0.2 ms", g_on_time, 50, 0, 0);
    failures += check(g_on_time.initialized == 1 && g_on_time.stepped == 50,
                      Line().text("  initialize() once, step() once per step"));
    failures += check_run("one step of 1.5 ms among steps of 0.2 ms", g_one_slow, 30, 1, 1);
    failures += check_run("one step of 3.2 ms among steps of 0.2 ms", g_very_slow, 30, 1, 3);
    failures += check_run("the core's model step (damped truck, hump, 30 km/h)", g_model, 200, 0, 0);
    failures += check(g_model.ok, Line().text("  the model initialized"));
    halftruck::platform::systick_stop();
    failures += halftruck::selftest::report_stack(256) ? 0 : 1;
    semihost_write(failures == 0 ? "PASS\n" : "FAILED\n");
    return failures;
}
