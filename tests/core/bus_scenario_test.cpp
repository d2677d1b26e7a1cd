// The firmware's run over the vehicle bus (tests/target/bus_scenario.hpp) on
// the host, in both of the ECUs' scalars: the same application, node and
// checks the emulated M4F and M3 run (target_monitor_firmware), here under the
// sanitizers. Each check must hold; and the checks can fail: a node that sends
// nothing, or a bus whose faults are not seen, fails them.
#include "../target/bus_scenario.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "../target/golden_vectors.hpp"
#include "halftruck/platform/can/j1939_node.hpp"

namespace halftruck::selftest {
namespace {

class BusPlatform final : public ControllerPlatform {
public:
    std::uint64_t now_us() override { return now_us_; }
    void wait_until_us(std::uint64_t deadline_us) override {
        if (deadline_us > now_us_) now_us_ = deadline_us;
    }
    bool read_inputs(MonitorInputs& in) override {
        in.acc_valid = false;
        return now_us_ / 1000 < kDriveTicks;
    }
    bool receive_frame(CanFrame& f) override { return bus.next(now_us_, f); }
    bool send_frame(const CanFrame& f) override {
        if (drop_sends) return false;
        check.record(f, now_us_, last, lamp);
        return true;
    }
    void set_warning(bool on, WarningReason) override { lamp = on; }
    void publish(const MonitorOutputs& out) override { last = out; }
    void log_line(const char*) override {}

    ScenarioBus bus;
    SentFrameCheck check;
    MonitorOutputs last{};
    bool lamp = false;
    bool drop_sends = false;

private:
    std::uint64_t now_us_ = 0;
};

template <typename S>
void run(BusPlatform& platform, j1939::Node& node) {
    auto app = std::make_unique<MonitorApp<S, j1939::Node>>(platform, kMonitorRouteCounts);
    node.reset(j1939::node_config_for(damped_example_truck()));
    app->attach_bus(node);
    ASSERT_TRUE(app->initialize(kMonitorMap, kMonitorMapBytes, kBusCalibration));
    while (app->step()) {
    }
    EXPECT_EQ(app->loop().overruns(), 0u);
}

template <typename S>
class BusScenario : public ::testing::Test {};
using Scalars = ::testing::Types<float, FixedScalar<SaturateOnOverflow>>;
TYPED_TEST_SUITE(BusScenario, Scalars);

TYPED_TEST(BusScenario, EveryCheckHolds) {
    BusPlatform platform;
    j1939::Node node;
    run<TypeParam>(platform, node);
    for (int c = 0; c < SentFrameCheck::kChecks; ++c) {
        const auto check = static_cast<SentFrameCheck::Check>(c);
        EXPECT_TRUE(platform.check.passed(check, kDriveTicks)) << SentFrameCheck::name(check);
    }
    EXPECT_EQ(platform.check.sent(), 200u);
    EXPECT_EQ(node.sent(), 200u);
    EXPECT_EQ(node.axle_locations(), 2);
    EXPECT_LT(platform.check.warned_at_m(), kHumpStartM);
}

TEST(BusScenarioControl, ANodeThatSendsNothingFails) {
    BusPlatform platform;
    platform.drop_sends = true;
    j1939::Node node;
    run<float>(platform, node);
    EXPECT_FALSE(platform.check.passed(SentFrameCheck::kEvery100ms, kDriveTicks));
    EXPECT_FALSE(platform.check.passed(SentFrameCheck::kTimeout, kDriveTicks));
    EXPECT_EQ(node.send_failures(), 200u);
}

}  // namespace
}  // namespace halftruck::selftest
