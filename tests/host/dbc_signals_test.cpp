// can/halftruck.dbc against the codec: the file is parsed here (its BO_, SG_,
// BA_ GenMsgCycleTime and VAL_ lines), and every signal of the monitor's
// message, read out of frames the encoder made by the DBC's own start bit,
// length, byte order, factor and offset, must be what the monitor decided;
// frames packed by the DBC's CCVS1 and VW signals must decode to the same
// values in the codec. A tool reading the bus with the DBC sees what the ECU means.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "halftruck/platform/can/j1939_messages.hpp"
#include "halftruck/platform/can/j1939_node.hpp"

namespace halftruck {
namespace {

struct DbcSignal {
    std::string name;
    int start = 0, length = 0;
    bool little_endian = true, is_signed = false;
    double factor = 1.0, offset = 0.0, min = 0.0, max = 0.0;
};
struct DbcMessage {
    std::uint32_t id = 0;  // with bit 31: extended
    int dlc = 0;
    int cycle_ms = 0;
    std::vector<DbcSignal> signals;
    std::map<std::string, std::map<long, std::string>> values;
    const DbcSignal& signal(const std::string& n) const {
        for (const auto& s : signals)
            if (s.name == n) return s;
        ADD_FAILURE() << "no signal " << n;
        static const DbcSignal none;
        return none;
    }
};

std::map<std::string, DbcMessage> read_dbc(const std::string& path) {
    std::ifstream in(path);
    EXPECT_TRUE(in) << path;
    std::map<std::string, DbcMessage> messages;
    std::map<std::uint32_t, std::string> by_id;
    std::string line, current;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string word;
        s >> word;
        if (word == "BO_") {
            DbcMessage m;
            std::string name, node;
            s >> m.id >> name >> m.dlc >> node;
            if (!name.empty() && name.back() == ':') name.pop_back();
            current = name;
            by_id[m.id] = name;
            messages[name] = m;
        } else if (word == "SG_") {
            // SG_ Name : start|length@order sign (factor,offset) [min|max] "unit" receivers
            DbcSignal g;
            std::string colon, layout, scale, range;
            s >> g.name >> colon >> layout >> scale >> range;
            EXPECT_EQ(colon, ":") << line;
            char bar = 0, at = 0, order = 0, sign = 0;
            std::istringstream l(layout);
            l >> g.start >> bar >> g.length >> at >> order >> sign;
            g.little_endian = order == '1';
            g.is_signed = sign == '-';
            std::sscanf(scale.c_str(), "(%lf,%lf)", &g.factor, &g.offset);
            std::sscanf(range.c_str(), "[%lf|%lf]", &g.min, &g.max);
            messages[current].signals.push_back(g);
        } else if (word == "BA_") {
            std::string attr, bo;
            std::uint32_t id = 0;
            int value = 0;
            s >> attr >> bo >> id >> value;
            if (attr == "\"GenMsgCycleTime\"" && bo == "BO_") messages[by_id[id]].cycle_ms = value;
        } else if (word == "VAL_") {
            std::uint32_t id = 0;
            std::string sig;
            s >> id >> sig;
            long v = 0;
            while (s >> v) {
                std::string name;
                s >> std::ws;
                std::getline(s, name, '"');
                std::getline(s, name, '"');
                messages[by_id[id]].values[sig][v] = name;
            }
        }
    }
    return messages;
}

const std::map<std::string, DbcMessage>& dbc() {
    static const auto m = read_dbc(HALFTRUCK_TEST_DATA_DIR "/../../can/halftruck.dbc");
    return m;
}

// The raw bits of a little-endian (Intel, @1) signal.
std::uint64_t raw_of(const CanFrame& f, const DbcSignal& g) {
    std::uint64_t v = 0;
    for (int i = 0; i < g.length; ++i) {
        const int bit = g.start + i;
        if ((f.data[bit / 8] >> (bit % 8)) & 1u) v |= std::uint64_t{1} << i;
    }
    return v;
}
void put(CanFrame& f, const DbcSignal& g, std::uint64_t raw) {
    for (int i = 0; i < g.length; ++i) {
        const int bit = g.start + i;
        const auto mask = static_cast<std::uint8_t>(1u << (bit % 8));
        if ((raw >> i) & 1u)
            f.data[bit / 8] = static_cast<std::uint8_t>(f.data[bit / 8] | mask);
        else
            f.data[bit / 8] = static_cast<std::uint8_t>(f.data[bit / 8] & ~mask);
    }
}
double physical(const CanFrame& f, const DbcSignal& g) {
    return static_cast<double>(raw_of(f, g)) * g.factor + g.offset;
}

TEST(DbcSignals, TheFileHoldsTheThreeMessagesAsTheCodecSendsAndReads) {
    ASSERT_EQ(dbc().count("CCVS1"), 1u);
    ASSERT_EQ(dbc().count("VW"), 1u);
    ASSERT_EQ(dbc().count("HTMON"), 1u);
    for (const auto& [name, m] : dbc()) {
        EXPECT_TRUE(m.id & 0x80000000u) << name << ": J1939 is extended";
        EXPECT_EQ(m.dlc, 8) << name;
        for (const DbcSignal& g : m.signals) {
            EXPECT_TRUE(g.little_endian) << name << "." << g.name << ": J1939 is little endian";
            EXPECT_FALSE(g.is_signed) << name << "." << g.name;
        }
    }
    EXPECT_EQ(j1939::decode_id(dbc().at("CCVS1").id & kCanExtendedIdMask).pgn, j1939::kPgnCcvs1);
    EXPECT_EQ(j1939::decode_id(dbc().at("VW").id & kCanExtendedIdMask).pgn, j1939::kPgnVw);
    const j1939::NodeConfig node{};
    EXPECT_EQ(dbc().at("HTMON").cycle_ms * 1000u, node.monitor_period_us);
    EXPECT_EQ(dbc().at("CCVS1").cycle_ms * 1000u, node.speed_period_us);
    EXPECT_EQ(dbc().at("VW").cycle_ms * 1000u, node.load_period_us);
    // The encoder's identifier is the DBC's.
    const CanFrame f = j1939::encode_monitor({}, node.source_address);
    EXPECT_EQ(f.id, dbc().at("HTMON").id & kCanExtendedIdMask);
}

TEST(DbcSignals, HtmonSignalsCoverTheFrameOnceReservedBitsAreOnes) {
    const DbcMessage& m = dbc().at("HTMON");
    int owner[64];
    for (int& o : owner) o = -1;
    for (std::size_t i = 0; i < m.signals.size(); ++i)
        for (int b = m.signals[i].start; b < m.signals[i].start + m.signals[i].length; ++b) {
            ASSERT_LT(b, 64);
            EXPECT_EQ(owner[b], -1) << "bit " << b << " in two signals";
            owner[b] = static_cast<int>(i);
        }
    const CanFrame f = j1939::encode_monitor({}, 0x90);
    for (int b = 0; b < 64; ++b) {
        if (owner[b] < 0) {
            EXPECT_TRUE((f.data[b / 8] >> (b % 8)) & 1u) << "reserved bit " << b;
        }
    }
}

TEST(DbcSignals, EncoderAgainstTheDbcsSignalDefinitions) {
    const DbcMessage& m = dbc().at("HTMON");
    struct Case {
        bool warning;
        WarningReason reason;
        LimitState state;
        bool known;
        double limit_kmh;
        std::uint32_t bits;
        bool below;
    };
    const Case cases[] = {
        {false, WarningReason::none, LimitState::not_ready, false, 0.0, 0, false},
        {true, WarningReason::limit_ahead, LimitState::ready, true, 25.3125, 0, false},
        {true, WarningReason::measured_rcl, LimitState::ready, true, 7.1234,
         fault_bit(FaultReason::speed_timeout), true},
        {false, WarningReason::none, LimitState::none_ahead, true, 250.996,
         fault_bit(FaultReason::load_timeout) | fault_bit(FaultReason::speed_invalid), false},
        {true, WarningReason::limit_ahead, LimitState::ready, true, 0.0, fault_bit(FaultReason::clock_jump),
         false},
    };
    std::uint8_t counter = 0;
    for (const Case& c : cases) {
        MonitorOutputs out;
        out.warning = c.warning;
        out.warning_reason = c.reason;
        out.limit_state = c.state;
        out.limit_known = c.known;
        out.limit_ahead_kmh = c.limit_kmh;
        out.limit_below = c.below;
        out.fault_bits = c.bits;
        out.fault = c.bits != 0;
        out.fault_reason = first_fault(c.bits);
        const CanFrame f = j1939::encode_monitor(j1939::Node::message_of(out, counter), 0x90);
        EXPECT_EQ(physical(f, m.signal("ComfortWarning")), c.warning ? 1.0 : 0.0);
        EXPECT_EQ(m.values.at("WarningReason").at(static_cast<long>(physical(f, m.signal("WarningReason")))),
                  warning_reason_name(c.reason));
        EXPECT_EQ(physical(f, m.signal("InputFault")), c.bits != 0 ? 1.0 : 0.0);
        EXPECT_EQ(m.values.at("LimitState").at(static_cast<long>(physical(f, m.signal("LimitState")))),
                  limit_state_name(c.state));
        const DbcSignal& limit = m.signal("ComfortLimitAhead");
        if (c.known) {
            const double v = physical(f, limit);
            EXPECT_LE(v, c.limit_kmh) << "never above the limit";
            EXPECT_GT(v, c.limit_kmh - limit.factor);
            EXPECT_LE(v, limit.max);
        } else {
            EXPECT_EQ(raw_of(f, limit), 0xffffu) << "not available";
        }
        EXPECT_EQ(m.values.at("FirstFault").at(static_cast<long>(physical(f, m.signal("FirstFault")))),
                  fault_reason_name(first_fault(c.bits)));
        EXPECT_EQ(physical(f, m.signal("FaultBits")), static_cast<double>(c.bits));
        EXPECT_EQ(physical(f, m.signal("MessageCounter")), counter);
        EXPECT_EQ(physical(f, m.signal("LimitBelow")), c.below ? 1.0 : 0.0);
        ++counter;
    }
}

TEST(DbcSignals, EveryFaultReasonHasItsNameInTheDbc) {
    const auto& names = dbc().at("HTMON").values.at("FirstFault");
    ASSERT_EQ(names.size(), static_cast<std::size_t>(kFaultReasonCount));
    for (int i = 0; i < kFaultReasonCount; ++i)
        EXPECT_EQ(names.at(i), fault_reason_name(static_cast<FaultReason>(i)));
}

TEST(DbcSignals, DecodersAgainstTheDbcsSignalDefinitions) {
    const DbcMessage& c = dbc().at("CCVS1");
    const DbcSignal& speed = c.signal("WheelBasedVehicleSpeed");
    EXPECT_DOUBLE_EQ(speed.factor, 1.0 / j1939::kSpeedRawPerKmh);
    for (std::uint64_t raw : {0u, 1u, 7680u, 25600u, 0xfaffu}) {
        CanFrame f;
        f.extended = true;
        f.id = c.id & kCanExtendedIdMask;
        f.dlc = 8;
        for (auto& b : f.data) b = 0xff;
        put(f, speed, raw);
        const j1939::Raw16 v = j1939::ccvs1_wheel_speed(f);
        EXPECT_EQ(v.state, j1939::ValueState::valid);
        EXPECT_DOUBLE_EQ(static_cast<double>(v.raw) / j1939::kSpeedRawPerKmh, physical(f, speed));
        EXPECT_LE(physical(f, speed), speed.max + 1e-9);
    }
    const DbcMessage& w = dbc().at("VW");
    EXPECT_DOUBLE_EQ(w.signal("AxleWeight").factor, 1.0 / j1939::kWeightRawPerKg);
    CanFrame f;
    f.extended = true;
    f.id = w.id & kCanExtendedIdMask;
    f.dlc = 8;
    for (auto& b : f.data) b = 0xff;
    put(f, w.signal("AxleLocation"), 0x21);
    put(f, w.signal("AxleWeight"), 10760);
    const j1939::AxleWeight a = j1939::vw_axle_weight(f);
    EXPECT_EQ(a.location.raw, physical(f, w.signal("AxleLocation")));
    EXPECT_DOUBLE_EQ(static_cast<double>(a.weight.raw) / j1939::kWeightRawPerKg,
                     physical(f, w.signal("AxleWeight")));
    EXPECT_DOUBLE_EQ(physical(f, w.signal("AxleWeight")), 5380.0);
}

}  // namespace
}  // namespace halftruck
