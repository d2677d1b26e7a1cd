// The monitor on a short route with one hump whose comfort limit is about
// 25 km/h for the damped truck: it warns before the front axle gets there when
// the truck is too fast, stays quiet when it is slow, does not chatter around
// the limit, never works past its budget, and replays the same way twice.
#include "halftruck/monitor/comfort_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::drive;
using test_support::hump;
using test_support::Monitor;
using test_support::monitor_on;
using test_support::TestRoute;

constexpr double kHumpStartM = 100.0;

const TestRoute& hump_route() {
    static const TestRoute r(160.0, hump(0.06, 10.0, kHumpStartM));
    return r;
}

// Where the warning first came on (front axle), or NaN.
double first_warning_x(const std::vector<MonitorOutputs>& log) {
    for (const MonitorOutputs& o : log)
        if (o.warning) return o.front_x_m;
    return std::nan("");
}

int warning_switches(const std::vector<MonitorOutputs>& log) {
    int n = 0;
    for (std::size_t i = 1; i < log.size(); ++i) n += log[i].warning != log[i - 1].warning ? 1 : 0;
    return n;
}

TEST(ComfortMonitor, EcuConfigurationFitsIn8KiB) {
    // The float core with a 1 s window at 100 Hz and 16 windows ahead.
    static_assert(sizeof(ComfortMonitor<float>) <= 8 * 1024, "the ECU's monitor must fit in 8 KiB of RAM");
    EXPECT_LE(sizeof(ComfortMonitor<float>), 8u * 1024u);
    std::printf("sizeof(ComfortMonitor<float>) = %zu bytes\n", sizeof(ComfortMonitor<float>));
}

// The fixed-point monitor, as the Cortex-M3 runs it: the same RAM bound.
using FixedMonitor = ComfortMonitor<FixedScalar<SaturateOnOverflow>>;

TEST(ComfortMonitor, FixedPointEcuConfigurationFitsIn8KiB) {
    static_assert(sizeof(FixedMonitor) <= 8 * 1024, "the ECU's monitor must fit in 8 KiB of RAM");
    std::printf("sizeof(ComfortMonitor<fixed>) = %zu bytes\n", sizeof(FixedMonitor));
    EXPECT_LE(sizeof(FixedMonitor), 8u * 1024u);
}

// Fixed point decides as double does: the same first warning, the same limit.
TEST(ComfortMonitor, FixedPointWarnsWhereDoubleDoes) {
    auto wide = monitor_on(hump_route(), kDefaultMonitorCalibration);
    auto fixed = monitor_on<FixedMonitor>(hump_route(), kDefaultMonitorCalibration);
    ASSERT_TRUE(fixed->ready());
    const auto shape = [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 32.0; };
    const auto a = drive(*wide, 16.0, shape), b = drive(*fixed, 16.0, shape);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_NEAR(first_warning_x(b), first_warning_x(a), 0.01);
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].warning, b[i].warning) << i;
        ASSERT_EQ(a[i].limit_state, b[i].limit_state) << i;
        if (a[i].limit_known) {
            ASSERT_NEAR(a[i].limit_ahead_kmh, b[i].limit_ahead_kmh, 0.5) << i;
        }
        ASSERT_LE(b[i].steps_this_tick, kDefaultMonitorCalibration.budget_steps_per_tick) << i;
    }
}

TEST(ComfortMonitor, WarnsBeforeAHumpTakenTooFast) {
    auto m = monitor_on(hump_route(), kDefaultMonitorCalibration);
    ASSERT_TRUE(m->ready());
    const auto log = drive(*m, 16.0, [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 32.0; });
    const double x = first_warning_x(log);
    ASSERT_FALSE(std::isnan(x)) << "no warning at 32 km/h over a hump whose limit is about 25 km/h";
    EXPECT_LT(x, kHumpStartM);
    // A lead of about 4 s at 32 km/h: 35 m; at least the minimum look-ahead.
    EXPECT_GT(kHumpStartM - x, 20.0);
    bool reason_ok = false;
    for (const auto& o : log)
        if (o.warning) reason_ok = o.warning_reason == WarningReason::limit_ahead;
    EXPECT_TRUE(reason_ok);
    // The limit the monitor found is the hump's (25.3 km/h by `halftruck limit`).
    double limit = 1e9;
    for (const auto& o : log)
        if (o.limit_known) limit = std::min(limit, o.limit_ahead_kmh);
    EXPECT_NEAR(limit, 25.3, 0.6);
    // It clears after the hump: the rear axle is past it.
    EXPECT_FALSE(log.back().warning);
}

TEST(ComfortMonitor, QuietBelowTheLimit) {
    auto m = monitor_on(hump_route(), kDefaultMonitorCalibration);
    const auto log = drive(*m, 14.0, [](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = t < 2000 ? 10.0 * static_cast<double>(t) / 2000.0 + 10.0 : 20.0;
    });
    EXPECT_TRUE(std::isnan(first_warning_x(log)));
    for (const auto& o : log) EXPECT_FALSE(o.fault) << fault_reason_name(o.fault_reason);
}

TEST(ComfortMonitor, NoChatterAroundTheLimit) {
    auto m = monitor_on(hump_route(), kDefaultMonitorCalibration);
    // Around limit - margin (about 23.3 km/h), wavering by 1.5 km/h every second.
    const auto log = drive(*m, 18.0, [](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = 23.3 + 1.5 * std::sin(2.0 * 3.14159265 * static_cast<double>(t) / 1000.0);
    });
    EXPECT_LE(warning_switches(log), 2);
    // Every on and off period lasts at least its minimum time.
    std::size_t since = 0;
    for (std::size_t i = 1; i < log.size(); ++i) {
        if (log[i].warning == log[i - 1].warning) continue;
        const double held_s = static_cast<double>(i - since) * 1e-3;
        if (since > 0) {
            EXPECT_GE(held_s + 1e-9, log[i - 1].warning ? 2.0 : 1.0);
        }
        since = i;
    }
}

TEST(ComfortMonitor, WorkNeverExceedsTheBudget) {
    // A rough random road (every window below range at once), a gentle one
    // (every window's search runs the whole sweep), a flat one (level windows:
    // no search at all), a hump.
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<double> noise;
    double z = 0.0;
    for (int i = 0; i < 4001; ++i) noise.push_back(z = 0.9 * z + n(rng));
    const auto at = [&noise](double x) { return noise[static_cast<std::size_t>(x / 0.05 + 0.5)]; };
    const TestRoute rough(200.0, [&](double x) { return 0.01 * at(x); });
    const TestRoute gentle(200.0, [&](double x) { return 0.0005 * at(x); });
    const TestRoute flat(200.0, [](double) { return 0.0; });
    for (const TestRoute* r : {&rough, &gentle, &flat, &hump_route()}) {
        MonitorCalibration cal;
        cal.budget_steps_per_tick = 37;
        auto m = monitor_on(*r, cal);
        ASSERT_TRUE(m->ready());
        const auto log = drive(*m, 4.0, [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 40.0; });
        std::uint64_t total = 0;
        for (const auto& o : log) {
            ASSERT_LE(o.steps_this_tick, 37u);
            total += o.steps_this_tick;
        }
        EXPECT_EQ(total, log.back().total_steps);
        if (r == &gentle) {
            EXPECT_EQ(total, 37u * 4000u);  // every speed comfortable: the search took all that was left
        }
        if (r == &flat) {
            // Level windows need no search: the twin's one step a tick, and the
            // level scans (counted in the budget: one step per 16 samples).
            const auto& ahead = m->lookahead();
            const std::uint64_t scans =
                ahead.window_count() * (static_cast<std::uint64_t>(ahead.length_m() / 0.05) / 16 + 1);
            EXPECT_LE(total, 4000u + scans);
        }
    }
}

TEST(ComfortMonitor, LimitNotReadyIsReportedNeverComfortable) {
    // A budget far too small for the speed: the look-ahead falls behind.
    MonitorCalibration cal;
    cal.budget_steps_per_tick = 2;
    auto m = monitor_on(hump_route(), cal);
    const auto log = drive(*m, 3.0, [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 60.0; });
    EXPECT_EQ(log.back().limit_state, LimitState::not_ready);
}

TEST(ComfortMonitor, SameDriveSameOutputs) {
    const auto shape = [](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = 20.0 + 12.0 * std::sin(static_cast<double>(t) * 1e-3);
    };
    auto a = monitor_on(hump_route(), kDefaultMonitorCalibration);
    auto b = monitor_on(hump_route(), kDefaultMonitorCalibration);
    const auto la = drive(*a, 8.0, shape), lb = drive(*b, 8.0, shape);
    ASSERT_EQ(la.size(), lb.size());
    for (std::size_t i = 0; i < la.size(); ++i) {
        ASSERT_EQ(la[i].predicted_acc_mps2, lb[i].predicted_acc_mps2) << i;
        ASSERT_EQ(la[i].warning, lb[i].warning) << i;
        ASSERT_EQ(la[i].limit_ahead_kmh, lb[i].limit_ahead_kmh) << i;
        ASSERT_EQ(la[i].steps_this_tick, lb[i].steps_this_tick) << i;
    }
}

TEST(ComfortMonitor, RefusesBadSetUps) {
    Monitor m;
    MonitorCalibration cal;
    cal.warning_margin_kmh = std::nan("");
    MonitorSetup s =
        m.initialize(damped_example_truck(), ModelFeatures::nonlinear(), hump_route().route, cal);
    EXPECT_EQ(s.status, MonitorStatus::invalid_calibration);
    EXPECT_STREQ(s.calibration_field, "warning_margin_kmh");
    cal = MonitorCalibration{};
    cal.rms_block_samples = 1;  // 1000 entries: more than the ECU's 100
    EXPECT_EQ(
        m.initialize(damped_example_truck(), ModelFeatures::nonlinear(), hump_route().route, cal).status,
        MonitorStatus::window_not_fitting);
    VehicleParams p = damped_example_truck();
    p.sprung_mass_kg = -1.0;
    EXPECT_EQ(
        m.initialize(p, ModelFeatures::nonlinear(), hump_route().route, kDefaultMonitorCalibration).status,
        MonitorStatus::invalid_params);
    CompactRoute empty{};
    EXPECT_EQ(
        m.initialize(damped_example_truck(), ModelFeatures::nonlinear(), empty, kDefaultMonitorCalibration)
            .status,
        MonitorStatus::invalid_route);
    EXPECT_FALSE(m.ready());
    MonitorInputs in;
    in.speed_valid = true;
    in.speed_kmh = 50.0;
    EXPECT_FALSE(m.step(in).warning);  // refuses to step
    EXPECT_EQ(m.outputs().ticks, 0u);
}

}  // namespace
}  // namespace halftruck

namespace halftruck {
namespace {

// An odometer, where the truck has one, gives the position instead of the
// integrated speed: with a speed reading 10 % high the position still follows
// the odometer, and the twin with it.
TEST(ComfortMonitor, OdometerReplacesTheIntegratedSpeed) {
    auto m = test_support::monitor_on(hump_route(), kDefaultMonitorCalibration);
    ASSERT_TRUE(m->ready());
    const auto log = test_support::drive(*m, 5.0, [](std::uint64_t t, MonitorInputs& in) {
        const double true_mps = 5.0;
        in.speed_kmh = 1.1 * true_mps * 3.6;  // a speed sensor reading high
        in.odometer_m = true_mps * static_cast<double>(t) * 1e-3;
        in.odometer_valid = true;
    });
    EXPECT_NEAR(log.back().front_x_m, 5.0 * 4.999, 0.01);
    // Without the odometer the same drive ends 10 % further.
    auto plain = test_support::monitor_on(hump_route(), kDefaultMonitorCalibration);
    const auto log2 =
        test_support::drive(*plain, 5.0, [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 19.8; });
    EXPECT_NEAR(log2.back().front_x_m, 5.5 * 5.0, 0.1);
}

}  // namespace
}  // namespace halftruck
