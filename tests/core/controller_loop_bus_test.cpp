// The controller loop with its J1939 node attached: the monitor's speed comes
// from CCVS1 frames, a speed message that stops is the monitor's speed_timeout
// fault (and clears once frames are back for the recovery time), and the
// monitor's own message goes out every 100 ms carrying what the monitor decided.
#include <gtest/gtest.h>

#include <deque>
#include <memory>
#include <vector>

#include "halftruck/platform/can/j1939_node.hpp"
#include "halftruck/platform/controller_loop.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

class Bus final : public ControllerPlatform {
public:
    std::uint64_t now_us() override { return clock_us; }
    void wait_until_us(std::uint64_t deadline_us) override {
        if (deadline_us > clock_us) clock_us = deadline_us;
    }
    bool read_inputs(MonitorInputs&) override { return clock_us < end_us; }
    bool receive_frame(CanFrame& f) override {
        if (queue.empty() || queue.front().first > clock_us) return false;
        f = queue.front().second;
        queue.pop_front();
        return true;
    }
    bool send_frame(const CanFrame& f) override {
        sent.push_back({clock_us, f});
        return true;
    }
    void set_warning(bool, WarningReason) override {}
    void publish(const MonitorOutputs& out) override { outputs.push_back(out); }
    void log_line(const char*) override {}

    std::uint64_t clock_us = 0, end_us = 0;
    std::deque<std::pair<std::uint64_t, CanFrame>> queue;
    std::vector<std::pair<std::uint64_t, CanFrame>> sent;
    std::vector<MonitorOutputs> outputs;
};

CanFrame ccvs1_kmh(double kmh) {
    CanFrame f;
    f.extended = true;
    f.id = 0x18fef100u;
    f.dlc = 8;
    const auto raw = static_cast<std::uint16_t>(kmh * 256.0 + 0.5);
    const std::uint8_t bytes[8] = {0xff,
                                   static_cast<std::uint8_t>(raw & 0xff),
                                   static_cast<std::uint8_t>(raw >> 8),
                                   0xff,
                                   0xff,
                                   0xff,
                                   0xff,
                                   0xff};
    for (int i = 0; i < 8; ++i) f.data[i] = bytes[i];
    return f;
}

TEST(ControllerLoopBus, SpeedFromFramesTimeoutAsFaultMessageEvery100ms) {
    static const test_support::TestRoute r(200.0, [](double) { return 0.0; });
    MonitorCalibration cal;
    cal.sweep = {10.0, 30.0, 10.0, 0.5};
    Bus bus;
    bus.end_us = 4000000;
    // 20 km/h every 100 ms, none from 1.0 s to 1.5 s.
    for (std::uint64_t t = 0; t < bus.end_us; t += 100000)
        if (t < 1000000 || t >= 1500000) bus.queue.push_back({t, ccvs1_kmh(20.0)});
    auto monitor = std::make_unique<ComfortMonitor<double>>();
    ControllerLoop<ComfortMonitor<double>, j1939::Node> loop(bus, *monitor);
    ASSERT_TRUE(loop.initialize(damped_example_truck(), ModelFeatures::nonlinear(), r.route, cal).ok());
    j1939::Node node;
    node.reset(j1939::NodeConfig{});
    loop.attach_bus(node);
    while (loop.step()) {
    }
    ASSERT_EQ(bus.outputs.size(), 4000u);
    EXPECT_DOUBLE_EQ(bus.outputs[500].speed_kmh, 20.0);
    EXPECT_FALSE(bus.outputs[500].fault);
    // The last frame at 0.9 s: late after 1.2 s.
    EXPECT_FALSE(bus.outputs[1200].fault_bits & fault_bit(FaultReason::speed_timeout));
    EXPECT_TRUE(bus.outputs[1201].fault_bits & fault_bit(FaultReason::speed_timeout));
    EXPECT_EQ(bus.outputs[1201].fault_reason, FaultReason::speed_timeout);
    // Frames again from 1.5 s: clear one recovery time (1 s) later.
    EXPECT_TRUE(bus.outputs[2498].fault);
    EXPECT_FALSE(bus.outputs[2499].fault);
    // 40 messages, each the monitor's outputs of its tick.
    ASSERT_EQ(bus.sent.size(), 40u);
    for (std::size_t i = 0; i < bus.sent.size(); ++i) {
        ASSERT_EQ(bus.sent[i].first, 100000u * i);
        j1939::MonitorMessage m;
        ASSERT_TRUE(j1939::decode_monitor(bus.sent[i].second, m));
        const MonitorOutputs& o = bus.outputs[100 * i];
        EXPECT_EQ(m.fault, o.fault) << i;
        EXPECT_EQ(m.fault_bits, o.fault_bits) << i;
        EXPECT_EQ(m.warning, o.warning) << i;
        EXPECT_EQ(m.limit_state, o.limit_state) << i;
    }
    j1939::MonitorMessage m;
    ASSERT_TRUE(j1939::decode_monitor(bus.sent[13].second, m));
    EXPECT_EQ(m.first_fault, static_cast<int>(FaultReason::speed_timeout));
}

}  // namespace
}  // namespace halftruck
