// The monitor across a clock that jumps: its source reset to zero (backwards),
// or moved on by an hour (forward). The tick it happens on reports clock_jump,
// the fault clears by itself after recovery_s, and the monitor goes on as if
// one tick had passed: the same warnings, limits and positions, tick for tick,
// as a drive whose clock never jumped, so no warning is stuck on or off. A 32-bit
// tick count's wrap on an ECU looked like the reset (tests/target/systick_test.cpp
// shows the platform's clock no longer does).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "halftruck/monitor/comfort_monitor.hpp"
#include "halftruck/platform/controller_loop.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::monitor_on;
using test_support::TestRoute;

// A 6 cm hump at 100 m (limit 25.3 km/h) and a second at 250 m.
const TestRoute& humps_route() {
    static const TestRoute r(400.0, [](double x) {
        return test_support::hump(0.06, 10.0, 100.0)(x) + test_support::hump(0.06, 10.0, 250.0)(x);
    });
    return r;
}

// 32 km/h, over the humps' limit, for `seconds`; the clock reads `clock(t)` at tick t.
template <typename Clock>
std::vector<MonitorOutputs> drive_at_32_kmh(ComfortMonitor<double>& m, double seconds, Clock clock) {
    std::vector<MonitorOutputs> log;
    const auto ticks = static_cast<std::uint64_t>(seconds * 1000.0 + 0.5);
    for (std::uint64_t t = 0; t < ticks; ++t) {
        MonitorInputs in;
        in.time_us = clock(t);
        in.speed_kmh = 32.0;
        in.speed_valid = true;
        in.speed_frame = static_cast<std::uint32_t>(t / 10);
        log.push_back(m.step(in));
    }
    return log;
}

struct Jump {
    const char* name;
    std::uint64_t at_tick;
    // The clock's reading from at_tick on, against the true time t (us).
    std::int64_t offset_us;
};

std::int64_t first_tick(const std::vector<MonitorOutputs>& log, bool warning, std::int64_t from) {
    for (std::size_t i = static_cast<std::size_t>(from); i < log.size(); ++i)
        if (log[i].warning == warning) return static_cast<std::int64_t>(i);
    return -1;
}

TEST(MonitorClockJump, ResetOrLeapGivesOneFaultAndTheRunWithoutIt) {
    const std::uint64_t start_us = 4294967296000ull - 20000000ull;  // 20 s before a 32-bit tick count wraps
    const auto clean_clock = [&](std::uint64_t t) { return start_us + t * 1000; };
    auto reference_monitor = monitor_on(humps_route(), kDefaultMonitorCalibration);
    const std::vector<MonitorOutputs> reference = drive_at_32_kmh(*reference_monitor, 40.0, clean_clock);
    // The reference warns before each hump and clears after it (on, off, on, off).
    const std::int64_t on1 = first_tick(reference, true, 0), off1 = first_tick(reference, false, on1);
    const std::int64_t on2 = first_tick(reference, true, off1), off2 = first_tick(reference, false, on2);
    ASSERT_GT(on1, 0);
    ASSERT_GT(off1, on1);
    ASSERT_GT(on2, off1);
    ASSERT_GT(off2, on2);
    for (const MonitorOutputs& o : reference) ASSERT_FALSE(o.fault) << fault_reason_name(o.fault_reason);

    const auto mid = [](std::int64_t a, std::int64_t b) { return static_cast<std::uint64_t>((a + b) / 2); };
    const std::int64_t back_to_zero = -static_cast<std::int64_t>(start_us);
    for (const Jump& j : {
             Jump{"reset to 0 while the warning is on", mid(on1, off1), back_to_zero},
             Jump{"reset to 0 while it is off, before the second hump", mid(off1, on2), back_to_zero},
             Jump{"reset to 0 the tick the warning comes on", static_cast<std::uint64_t>(on1), back_to_zero},
             Jump{"2 ms back (1 ms before the tick before)", mid(on1, off1), -2000},
             Jump{"an hour forward while the warning is on", mid(on2, off2), 3600000000ll},
             Jump{"2.5 s forward (beyond the 2 s stale timeout)", mid(off1, on2), 2500000},
         }) {
        SCOPED_TRACE(j.name);
        const auto jumped_clock = [&](std::uint64_t t) {
            const std::int64_t us =
                static_cast<std::int64_t>(clean_clock(t)) + (t >= j.at_tick ? j.offset_us : 0);
            return static_cast<std::uint64_t>(us);
        };
        auto m = monitor_on(humps_route(), kDefaultMonitorCalibration);
        const std::vector<MonitorOutputs> log = drive_at_32_kmh(*m, 40.0, jumped_clock);
        ASSERT_EQ(log.size(), reference.size());
        const std::size_t k = j.at_tick;
        // The defined fault, on that tick, alone, and for recovery_s (1 s) after it.
        EXPECT_EQ(log[k].fault_reason, FaultReason::clock_jump);
        EXPECT_EQ(log[k].fault_bits, fault_bit(FaultReason::clock_jump));
        EXPECT_FALSE(log[k - 1].fault);
        EXPECT_TRUE(log[k + 999].fault);
        EXPECT_FALSE(log[k + 1000].fault);  // recovered by itself
        for (std::size_t i = k + 1000; i < log.size(); ++i) ASSERT_FALSE(log[i].fault) << i;
        // Everything else as without the jump, tick for tick: the warning (never
        // stuck on or off), its reason, the limit ahead, the position, the twin.
        for (std::size_t i = 0; i < log.size(); ++i) {
            ASSERT_EQ(log[i].warning, reference[i].warning) << i;
            ASSERT_EQ(log[i].warning_reason, reference[i].warning_reason) << i;
            ASSERT_EQ(log[i].limit_state, reference[i].limit_state) << i;
            ASSERT_EQ(log[i].limit_ahead_kmh, reference[i].limit_ahead_kmh) << i;
            ASSERT_EQ(log[i].front_x_m, reference[i].front_x_m) << i;
            ASSERT_EQ(log[i].predicted_acc_mps2, reference[i].predicted_acc_mps2) << i;
            ASSERT_EQ(log[i].total_steps, reference[i].total_steps) << i;
        }
    }
}

TEST(MonitorClockJump, ALateTickIsStillTimeAndNotAJump) {
    // 1.5 s late, within the 2 s stale timeout: the truck moved on meanwhile,
    // and the position follows the clock (tick_late, not clock_jump).
    auto m = monitor_on(humps_route(), kDefaultMonitorCalibration);
    const std::vector<MonitorOutputs> log =
        drive_at_32_kmh(*m, 5.0, [](std::uint64_t t) { return t * 1000 + (t >= 3000 ? 1500000u : 0u); });
    EXPECT_EQ(log[3000].fault_reason, FaultReason::tick_late);
    EXPECT_EQ(log[3000].fault_bits & fault_bit(FaultReason::clock_jump), 0u);
    EXPECT_NEAR(log[3000].front_x_m - log[2999].front_x_m, 32.0 / 3.6 * 1.501, 1e-9);
}

// The controller loop over a platform whose clock source resets: without a
// new schedule the loop would wait for the old one's next tick, as long as
// the clock had run before the reset (hours, days) on an ECU.
class ResettingPlatform final : public ControllerPlatform {
public:
    std::uint64_t now_us() override { return clock_us; }
    void wait_until_us(std::uint64_t deadline_us) override {
        longest_wait_us = deadline_us > clock_us && deadline_us - clock_us > longest_wait_us
                              ? deadline_us - clock_us
                              : longest_wait_us;
        if (deadline_us > clock_us) clock_us = deadline_us;
    }
    bool read_inputs(MonitorInputs& in) override {
        if (tick == 3000) return false;
        if (tick == 1500) clock_us = 0;  // the clock source resets
        ++tick;
        in.speed_kmh = 20.0;
        in.speed_valid = true;
        in.speed_frame = tick / 10;
        clock_us += 100;  // the step's own time
        return true;
    }
    void set_warning(bool, WarningReason) override {}
    void publish(const MonitorOutputs& out) override { outputs.push_back(out); }
    void log_line(const char* text) override { lines.emplace_back(text); }

    std::uint64_t clock_us = 7200000000ull;  // two hours in
    std::uint64_t longest_wait_us = 0;
    std::uint32_t tick = 0;
    std::vector<MonitorOutputs> outputs;
    std::vector<std::string> lines;
};

TEST(MonitorClockJump, TheLoopStartsItsScheduleAgainAfterAReset) {
    const TestRoute& r = humps_route();
    ResettingPlatform platform;
    auto monitor = std::make_unique<ComfortMonitor<double>>();
    ControllerLoop<ComfortMonitor<double>> loop(platform, *monitor);
    ASSERT_TRUE(loop.initialize(damped_example_truck(), ModelFeatures::nonlinear(), r.route,
                                kDefaultMonitorCalibration)
                    .ok());
    while (loop.step()) {
    }
    ASSERT_EQ(platform.outputs.size(), 3000u);
    EXPECT_LE(platform.longest_wait_us, 1000u);  // never longer than a period
    EXPECT_EQ(loop.clock_resets(), 1u);
    EXPECT_EQ(loop.overruns(), 0u);
    EXPECT_EQ(platform.outputs[1500].fault_reason, FaultReason::clock_jump);
    EXPECT_FALSE(platform.outputs[2600].fault);
    // After the reset, ticks 1 ms apart again.
    for (std::size_t i = 1502; i < platform.outputs.size(); ++i)
        ASSERT_EQ(platform.outputs[i].time_us - platform.outputs[i - 1].time_us, 1000u) << i;
    // Position: 2 999 steps of the clock of 1 ms, but the reset's counted as one
    // period and the tick after it 1.1 ms (the new schedule's first tick is a
    // period after the reading at the end of the reset's step).
    EXPECT_NEAR(platform.outputs.back().front_x_m, 20.0 / 3.6 * 2.9991, 1e-9);
    EXPECT_NE(std::find(platform.lines.begin(), platform.lines.end(),
                        std::string("clock went backwards: the tick schedule starts again from now")),
              platform.lines.end());
}

}  // namespace
}  // namespace halftruck
