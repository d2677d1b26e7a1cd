// The J1939 codec (platform/include/halftruck/platform/j1939_*.hpp): identifiers
// with PDU1 and PDU2, the parameters' ranges (value, error indicator, not
// available), CCVS1's speed and VW's axle loads, the monitor's own message, and
// the node that turns frames into the monitor's inputs with their timeouts.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>

#include "halftruck/platform/can/j1939_messages.hpp"
#include "halftruck/platform/can/j1939_node.hpp"

namespace halftruck::j1939 {
namespace {

CanFrame frame(std::uint32_t id29, std::initializer_list<std::uint8_t> bytes) {
    CanFrame f;
    f.id = id29;
    f.extended = true;
    for (std::uint8_t b : bytes) f.data[f.dlc++] = b;
    return f;
}

CanFrame ccvs1(std::uint16_t raw, std::uint8_t source = 0x00) {
    return frame(0x18fef100u | source, {0xff, static_cast<std::uint8_t>(raw & 0xff),
                                        static_cast<std::uint8_t>(raw >> 8), 0xff, 0xff, 0xff, 0xff, 0xff});
}

CanFrame vw(std::uint8_t location, std::uint16_t raw) {
    return frame(0x18feea0bu, {location, static_cast<std::uint8_t>(raw & 0xff),
                               static_cast<std::uint8_t>(raw >> 8), 0xff, 0xff, 0xff, 0xff, 0xff});
}

TEST(J1939Id, Pdu2CarriesTheGroupExtensionInThePgn) {
    const Id id = decode_id(0x18fef100u);  // CCVS1 from the engine
    EXPECT_EQ(id.priority, 6);
    EXPECT_EQ(id.pgn, 65265u);
    EXPECT_EQ(id.source, 0x00);
    EXPECT_EQ(id.destination, kGlobalAddress);
    EXPECT_EQ(decode_id(0x0cf00400u).pgn, 61444u);  // EEC1, priority 3
    EXPECT_EQ(decode_id(0x0cf00400u).priority, 3);
}

TEST(J1939Id, Pdu1CarriesTheDestinationOutsideThePgn) {
    // TSC1 (PGN 0) to the engine (0x00) from the transmission (0x03); a
    // request (PGN 59904, 0xEA00) from 0xF9 to 0x17.
    const Id tsc1 = decode_id(0x0c000003u);
    EXPECT_EQ(tsc1.pgn, 0u);
    EXPECT_EQ(tsc1.destination, 0x00);
    EXPECT_EQ(tsc1.source, 0x03);
    const Id request = decode_id(0x18ea17f9u);
    EXPECT_EQ(request.pgn, 0xea00u);
    EXPECT_EQ(request.destination, 0x17);
    EXPECT_EQ(request.source, 0xf9);
    // The data page is part of the PGN.
    EXPECT_EQ(decode_id(0x19fef100u).pgn, 0x1fef1u);
}

TEST(J1939Id, EncodeIsDecodeBackwards) {
    for (std::uint32_t id29 :
         {0x18fef100u, 0x0c000003u, 0x18ea17f9u, 0x1cff4890u, 0x03fe0000u, 0x1fffffffu}) {
        const Id id = decode_id(id29);
        const IdResult back = encode_id(id);
        ASSERT_TRUE(back.ok());
        EXPECT_EQ(back.id29, id29) << std::hex << id29;
    }
    EXPECT_EQ(encode_id({8, 0xfef1, 0, 0xff}).status, IdStatus::priority_out_of_range);
    EXPECT_EQ(encode_id({6, 0x40000, 0, 0xff}).status, IdStatus::pgn_out_of_range);
    EXPECT_EQ(encode_id({6, 0xea17, 0, 0xff}).status, IdStatus::pdu1_pgn_has_low_byte);
    EXPECT_EQ(encode_id({6, kPgnMonitor, 0x90, 0x00}).id29, 0x18ff4890u);  // PDU2: destination ignored
}

TEST(J1939Values, RangesOfTwoBytes) {
    EXPECT_EQ(state_of_16(0x0000), ValueState::valid);
    EXPECT_EQ(state_of_16(0xfaff), ValueState::valid);
    EXPECT_EQ(state_of_16(0xfb00), ValueState::out_of_range);
    EXPECT_EQ(state_of_16(0xfdff), ValueState::out_of_range);
    EXPECT_EQ(state_of_16(0xfe00), ValueState::error);
    EXPECT_EQ(state_of_16(0xfeff), ValueState::error);
    EXPECT_EQ(state_of_16(0xff00), ValueState::not_available);
    EXPECT_EQ(state_of_16(0xffff), ValueState::not_available);
    EXPECT_EQ(state_of_8(0xfa), ValueState::valid);
    EXPECT_EQ(state_of_8(0xfe), ValueState::error);
    EXPECT_EQ(state_of_8(0xff), ValueState::not_available);
}

TEST(J1939Values, Ccvs1SpeedIsBytesTwoAndThreeLittleEndian) {
    // 0x1E00 = 7680 = 30 km/h (the example line of docs/can.md).
    const Raw16 v = ccvs1_wheel_speed(frame(0x18fef100u, {0xff, 0x00, 0x1e, 0xff, 0xff, 0xff, 0xff, 0xff}));
    EXPECT_EQ(v.state, ValueState::valid);
    EXPECT_EQ(v.raw, 7680);
    EXPECT_EQ(ccvs1_wheel_speed(ccvs1(0xfaff)).raw, 64255);  // 250.996 km/h
    // A frame that ends before the speed.
    EXPECT_EQ(ccvs1_wheel_speed(frame(0x18fef100u, {0xff, 0x00})).state, ValueState::short_frame);
}

TEST(J1939Values, VwAxleLocationAndWeight) {
    const AxleWeight w = vw_axle_weight(vw(0x21, 10760));  // axle 2, tire 1: 5380 kg
    EXPECT_EQ(w.location.raw, 0x21);
    EXPECT_EQ(w.location.state, ValueState::valid);
    EXPECT_EQ(w.weight.raw, 10760);
    EXPECT_EQ(w.weight.state, ValueState::valid);
}

TEST(J1939Monitor, MessageRoundTripsAndLeavesReservedBitsSet) {
    MonitorMessage m;
    m.warning = true;
    m.reason = WarningReason::measured_rcl;
    m.fault = true;
    m.limit_state = LimitState::none_ahead;
    m.limit_raw = 0x1234;
    m.first_fault = static_cast<std::uint8_t>(FaultReason::load_timeout);
    m.fault_bits = 0xabcdefu;
    m.counter = 13;
    m.limit_below = true;
    const CanFrame f = encode_monitor(m, 0x90);
    EXPECT_TRUE(f.extended);
    EXPECT_EQ(f.id, 0x18ff4890u);
    EXPECT_EQ(f.dlc, 8);
    EXPECT_EQ(f.data[0], 0x01 | 0x02 << 2 | 0x01 << 4 | 0x02 << 6);
    EXPECT_EQ(f.data[1], 0x34);
    EXPECT_EQ(f.data[2], 0x12);
    EXPECT_EQ(f.data[3], 18);
    EXPECT_EQ(f.data[4], 0xef);
    EXPECT_EQ(f.data[6], 0xab);
    EXPECT_EQ(f.data[7], 0xc0 | 0x10 | 13);
    MonitorMessage back;
    ASSERT_TRUE(decode_monitor(f, back));
    EXPECT_TRUE(back.warning);
    EXPECT_EQ(back.reason, WarningReason::measured_rcl);
    EXPECT_TRUE(back.fault);
    EXPECT_EQ(back.limit_state, LimitState::none_ahead);
    EXPECT_EQ(back.limit_raw, 0x1234);
    EXPECT_EQ(back.first_fault, 18);
    EXPECT_EQ(back.fault_bits, 0xabcdefu);
    EXPECT_EQ(back.counter, 13);
    EXPECT_TRUE(back.limit_below);
    EXPECT_FALSE(decode_monitor(ccvs1(0), back));
}

TEST(J1939Monitor, LimitIsRoundedDownAndNoneWhenUnknown) {
    MonitorOutputs out;
    out.limit_known = true;
    out.limit_ahead_kmh = 25.3125 + 1e-9;
    EXPECT_EQ(Node::message_of(out, 0).limit_raw, 6480);  // exactly 25.3125
    out.limit_ahead_kmh = 25.3125 - 1e-9;
    EXPECT_EQ(Node::message_of(out, 0).limit_raw, 6479);  // never above the limit
    out.limit_ahead_kmh = 400.0;
    EXPECT_EQ(Node::message_of(out, 0).limit_raw, 0xfaff);
    out.limit_ahead_kmh = -1.0;
    EXPECT_EQ(Node::message_of(out, 0).limit_raw, 0);
    out.limit_ahead_kmh = std::nan("");
    EXPECT_EQ(Node::message_of(out, 0).limit_raw, kLimitNotKnown);
    out.limit_known = false;
    out.limit_ahead_kmh = 30.0;
    EXPECT_EQ(Node::message_of(out, 0).limit_raw, kLimitNotKnown);
}

// A bus: frames queued at a time are received once the clock reaches it.
class BusPlatform final : public ControllerPlatform {
public:
    std::uint64_t now_us() override { return clock_us; }
    void wait_until_us(std::uint64_t deadline_us) override {
        if (deadline_us > clock_us) clock_us = deadline_us;
    }
    bool read_inputs(MonitorInputs& in) override {
        in.acc_valid = false;
        return ticks_left-- > 0;
    }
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

    std::uint64_t clock_us = 0;
    int ticks_left = 0;
    std::deque<std::pair<std::uint64_t, CanFrame>> queue;
    std::vector<std::pair<std::uint64_t, CanFrame>> sent;
    std::vector<MonitorOutputs> outputs;
};

MonitorInputs inputs_at(Node& node, BusPlatform& bus, std::uint64_t t_us) {
    bus.clock_us = t_us;
    MonitorInputs in;
    node.receive(bus, t_us, in);
    return in;
}

TEST(J1939Node, SpeedValueErrorNotAvailableAndTimeout) {
    Node node;
    node.reset(NodeConfig{});
    BusPlatform bus;
    // Nothing yet: not valid, no timeout within 300 ms of the first tick, then a timeout.
    MonitorInputs in = inputs_at(node, bus, 0);
    EXPECT_FALSE(in.speed_valid);
    EXPECT_FALSE(in.speed_timeout);
    EXPECT_FALSE(in.speed_error);
    EXPECT_TRUE(inputs_at(node, bus, 300001).speed_timeout);
    bus.queue.push_back({400000, ccvs1(7680)});
    in = inputs_at(node, bus, 400000);
    EXPECT_TRUE(in.speed_valid);
    EXPECT_FALSE(in.speed_timeout);
    EXPECT_DOUBLE_EQ(in.speed_kmh, 30.0);
    EXPECT_EQ(in.speed_frame, 1u);
    // Held until 3 periods have passed (the last microsecond still in time).
    EXPECT_TRUE(inputs_at(node, bus, 700000).speed_valid);
    in = inputs_at(node, bus, 700001);
    EXPECT_FALSE(in.speed_valid);
    EXPECT_TRUE(in.speed_timeout);
    EXPECT_FALSE(in.speed_error);
    bus.queue.push_back({800000, ccvs1(0xfe00)});
    in = inputs_at(node, bus, 800000);
    EXPECT_FALSE(in.speed_valid);
    EXPECT_TRUE(in.speed_error);
    EXPECT_FALSE(in.speed_timeout);
    EXPECT_EQ(in.speed_frame, 2u);
    bus.queue.push_back({900000, ccvs1(0xfc00)});  // reserved: no value either
    EXPECT_TRUE(inputs_at(node, bus, 900000).speed_error);
    bus.queue.push_back({1000000, ccvs1(0xffff)});
    in = inputs_at(node, bus, 1000000);
    EXPECT_FALSE(in.speed_valid);
    EXPECT_FALSE(in.speed_error);
    EXPECT_FALSE(in.speed_timeout);  // not available: the monitor's speed_invalid
    bus.queue.push_back({1100000, frame(0x18fef100u, {0xff, 0x00})});  // short
    EXPECT_TRUE(inputs_at(node, bus, 1100000).speed_error);
}

TEST(J1939Node, TakesOnlyCcvs1FromItsSourceAndIgnoresOtherTraffic) {
    NodeConfig c;
    c.speed_source = 0x00;
    Node node;
    node.reset(c);
    BusPlatform bus;
    bus.queue.push_back({0, ccvs1(2560, 0x17)});                                   // another sender
    bus.queue.push_back({0, frame(0x0cf00400u, {0xff, 0xff, 0xff, 0x80, 0x25})});  // EEC1
    CanFrame standard = ccvs1(9999);
    standard.extended = false;
    standard.id = 0x7f1;
    bus.queue.push_back({0, standard});
    bus.queue.push_back({0, ccvs1(5120, 0x00)});
    const MonitorInputs in = inputs_at(node, bus, 0);
    EXPECT_DOUBLE_EQ(in.speed_kmh, 20.0);
    EXPECT_EQ(in.speed_frame, 1u);
}

TEST(J1939Node, BoundedFramesATick) {
    Node node;
    node.reset(NodeConfig{});
    BusPlatform bus;
    for (int i = 0; i < kMaxFramesPerTick + 5; ++i)
        bus.queue.push_back({0, ccvs1(static_cast<std::uint16_t>(i))});
    EXPECT_EQ(inputs_at(node, bus, 0).speed_frame, static_cast<std::uint32_t>(kMaxFramesPerTick));
    EXPECT_EQ(bus.queue.size(), 5u);  // the rest wait for the next tick
    EXPECT_EQ(inputs_at(node, bus, 1000).speed_frame, static_cast<std::uint32_t>(kMaxFramesPerTick + 5));
}

TEST(J1939Node, SprungMassIsTheAxleLoadsLessTheUnsprungMasses) {
    Node node;
    node.reset(node_config_for(damped_example_truck()));  // 600 + 900 kg unsprung
    BusPlatform bus;
    bus.queue.push_back({0, vw(0x10, 6240)});   // 3120 kg
    bus.queue.push_back({0, vw(0x20, 10760)});  // 5380 kg
    MonitorInputs in = inputs_at(node, bus, 0);
    EXPECT_TRUE(in.load_valid);
    EXPECT_DOUBLE_EQ(in.sprung_mass_kg, 7000.0);
    EXPECT_EQ(node.axle_locations(), 2);
    // A new weight replaces its location's.
    bus.queue.push_back({500000, vw(0x20, 12760)});
    EXPECT_DOUBLE_EQ(inputs_at(node, bus, 500000).sprung_mass_kg, 8000.0);
    // Axle 1 not heard for 3 s: a timeout, whatever axle 2 says.
    bus.queue.push_back({2900000, vw(0x20, 12760)});
    in = inputs_at(node, bus, 3000001);
    EXPECT_FALSE(in.load_valid);
    EXPECT_TRUE(in.load_timeout);
    bus.queue.push_back({3100000, vw(0x10, 0xffff)});
    in = inputs_at(node, bus, 3100000);
    EXPECT_FALSE(in.load_valid);
    EXPECT_FALSE(in.load_timeout);
    EXPECT_FALSE(in.load_error);  // not available: load_missing
    bus.queue.push_back({3200000, vw(0x10, 0xfe10)});
    EXPECT_TRUE(inputs_at(node, bus, 3200000).load_error);
    // Lighter than the axles themselves: an error, not a negative mass.
    bus.queue.push_back({3300000, vw(0x10, 100)});
    bus.queue.push_back({3300000, vw(0x20, 100)});
    in = inputs_at(node, bus, 3300000);
    EXPECT_FALSE(in.load_valid);
    EXPECT_TRUE(in.load_error);
    // A location that is not one.
    bus.queue.push_back({3400000, vw(0x10, 6240)});
    bus.queue.push_back({3400000, vw(0x20, 10760)});
    EXPECT_TRUE(inputs_at(node, bus, 3400000).load_valid);
    bus.queue.push_back({3500000, vw(0xff, 6240)});
    EXPECT_TRUE(inputs_at(node, bus, 3500000).load_error);
}

TEST(J1939Node, KeepsAtMostItsLocations) {
    Node node;
    node.reset(node_config_for(damped_example_truck()));
    BusPlatform bus;
    for (int i = 0; i < kMaxAxleLocations + 2; ++i)
        bus.queue.push_back({0, vw(static_cast<std::uint8_t>(0x10 * (i + 1)), 2000)});
    const MonitorInputs in = inputs_at(node, bus, 0);
    EXPECT_EQ(node.axle_locations(), kMaxAxleLocations);
    EXPECT_EQ(node.ignored_locations(), 2u);
    EXPECT_DOUBLE_EQ(in.sprung_mass_kg, kMaxAxleLocations * 1000.0 - 1500.0);
}

TEST(J1939Node, SendsEveryPeriodFromTheFirstTick) {
    Node node;
    node.reset(NodeConfig{});
    BusPlatform bus;
    MonitorOutputs out;
    for (std::uint64_t t = 0; t < 1000000; t += 1000) {
        bus.clock_us = t;
        out.warning = t >= 500000;
        node.transmit(bus, out, t);
    }
    ASSERT_EQ(bus.sent.size(), 10u);
    for (std::size_t i = 0; i < bus.sent.size(); ++i) {
        EXPECT_EQ(bus.sent[i].first, 100000u * i);
        MonitorMessage m;
        ASSERT_TRUE(decode_monitor(bus.sent[i].second, m));
        EXPECT_EQ(m.counter, i % 16);
        EXPECT_EQ(m.warning, i >= 5);
    }
    // After a gap (no tick for 0.35 s) the next goes at once, then a period on.
    for (std::uint64_t t : {1350000u, 1400000u, 1450000u}) {
        bus.clock_us = t;
        node.transmit(bus, out, t);
    }
    ASSERT_EQ(bus.sent.size(), 12u);
    EXPECT_EQ(bus.sent[10].first, 1350000u);
    EXPECT_EQ(bus.sent[11].first, 1450000u);
}

}  // namespace
}  // namespace halftruck::j1939
