// The controller loop against a fake platform: one monitor step per tick at
// the calibration's rate, the warning and every tick's outputs handed to the
// platform, an overrun flagged when a step ends after the next tick was due,
// and the end of the inputs ends the loop.
#include "halftruck/platform/controller_loop.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

class FakePlatform final : public ControllerPlatform {
public:
    std::uint64_t now_us() override { return clock_us; }
    void wait_until_us(std::uint64_t deadline_us) override {
        waits.push_back(deadline_us);
        if (deadline_us > clock_us) clock_us = deadline_us;
    }
    bool read_inputs(MonitorInputs& in) override {
        if (ticks_left == 0) return false;
        --ticks_left;
        in.speed_kmh = 40.0;
        in.speed_valid = true;
        in.speed_frame = frame++;
        clock_us += step_cost_us;  // the step's own time, as the ECU's clock sees it
        return true;
    }
    void set_warning(bool on, WarningReason) override { warnings += on ? 1 : 0; }
    void publish(const MonitorOutputs& out) override { published.push_back(out.time_us); }
    void log_line(const char* text) override { lines.push_back(text); }

    std::uint64_t clock_us = 5000;
    std::uint64_t step_cost_us = 100;
    int ticks_left = 50;
    std::uint32_t frame = 0;
    int warnings = 0;
    std::vector<std::uint64_t> waits, published;
    std::vector<std::string> lines;
};

TEST(ControllerLoop, FixedRateStepsUntilTheInputsEnd) {
    static const test_support::TestRoute r(100.0, [](double) { return 0.0; });
    FakePlatform platform;
    auto monitor = std::make_unique<ComfortMonitor<float>>();
    ControllerLoop<ComfortMonitor<float>> loop(platform, *monitor);
    ASSERT_TRUE(loop.initialize(damped_example_truck(), ModelFeatures::nonlinear(), r.route,
                                kDefaultMonitorCalibration)
                    .ok());
    EXPECT_EQ(platform.lines.front(), "comfort monitor ready");
    int steps = 0;
    while (loop.step()) ++steps;
    EXPECT_EQ(steps, 50);
    ASSERT_EQ(platform.waits.size(), 51u);
    for (std::size_t i = 0; i < platform.waits.size(); ++i) EXPECT_EQ(platform.waits[i], 5000u + 1000u * i);
    EXPECT_EQ(platform.published.size(), 50u);
    EXPECT_EQ(monitor->outputs().ticks, 50u);
    EXPECT_FALSE(loop.overrun());
    EXPECT_EQ(loop.overruns(), 0u);
}

TEST(ControllerLoop, FlagsAnOverrun) {
    static const test_support::TestRoute r(100.0, [](double) { return 0.0; });
    FakePlatform platform;
    platform.step_cost_us = 1500;  // longer than the 1 ms period
    platform.ticks_left = 3;
    auto monitor = std::make_unique<ComfortMonitor<float>>();
    ControllerLoop<ComfortMonitor<float>> loop(platform, *monitor);
    loop.initialize(damped_example_truck(), ModelFeatures::nonlinear(), r.route, kDefaultMonitorCalibration);
    ASSERT_TRUE(loop.step());
    EXPECT_TRUE(loop.overrun());
    EXPECT_EQ(platform.lines.back(), "overrun: a step ended after the next tick was due");
    while (loop.step()) {
    }
    EXPECT_EQ(loop.overruns(), 3u);
}

TEST(ControllerLoop, RefusesToRunWhenTheMonitorRefused) {
    FakePlatform platform;
    auto monitor = std::make_unique<ComfortMonitor<float>>();
    ControllerLoop<ComfortMonitor<float>> loop(platform, *monitor);
    const CompactRoute none{};
    EXPECT_FALSE(
        loop.initialize(damped_example_truck(), ModelFeatures::nonlinear(), none, kDefaultMonitorCalibration)
            .ok());
    EXPECT_EQ(platform.lines.front(), "invalid route");
    EXPECT_FALSE(loop.step());
}

}  // namespace
}  // namespace halftruck
