// The candump -l reader and writer (host-sim/src/replay/candump_log.hpp): frames with
// their times, standard and extended identifiers, the traffic it reads but does
// not replay, and one message naming file, line and problem for every bad line.
#include "replay/candump_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "input_error_message.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;

const char* const kSpeed = "(1700000000.123456) can0 18FEF100#FF001EFFFFFFFFFF\n";

TEST(CandumpLog, ReadsFramesTimesRelativeToTheFirst) {
    const Drive d = parse_candump(std::string(kSpeed) +
                                      "(1700000000.223456) can0 123#DEADBEEF\n"
                                      "\n# a comment\n"
                                      "(1700000001.123457) vcan1 18FEEA0B#106018FFFFFFFFFF T\n",
                                  "a.log");
    ASSERT_TRUE(d.from_can_log());
    ASSERT_EQ(d.bus.size(), 3u);
    EXPECT_EQ(d.bus_start_us, 1700000000123456u);
    EXPECT_EQ(d.bus[0].time_us, 0u);
    EXPECT_TRUE(d.bus[0].frame.extended);
    EXPECT_EQ(d.bus[0].frame.id, 0x18fef100u);
    EXPECT_EQ(d.bus[0].frame.dlc, 8);
    EXPECT_EQ(d.bus[0].frame.data[2], 0x1e);
    EXPECT_EQ(d.bus[1].time_us, 100000u);
    EXPECT_FALSE(d.bus[1].frame.extended);
    EXPECT_EQ(d.bus[1].frame.id, 0x123u);
    EXPECT_EQ(d.bus[1].frame.dlc, 4);
    EXPECT_EQ(d.bus[1].frame.data[3], 0xef);
    EXPECT_EQ(d.bus[2].time_us, 1000001u);
    EXPECT_EQ(d.bus_end_us, 1000001u);
    EXPECT_EQ(d.speed_frames, 1u);
    EXPECT_EQ(d.load_frames, 1u);
    EXPECT_TRUE(d.has_loads);
    EXPECT_EQ(d.bus_interface, "can0");
    EXPECT_DOUBLE_EQ(d.last_s(), 1.000001);
}

TEST(CandumpLog, ReadsButDoesNotReplayRemoteFdAndErrorFrames) {
    const Drive d = parse_candump(std::string(kSpeed) +
                                      "(1700000000.200000) can0 123#R\n"
                                      "(1700000000.300000) can0 18FEF100#R8\n"
                                      "(1700000000.400000) can0 18FEF100##1" +
                                      std::string(24, 'A') +
                                      "\n"
                                      "(1700000000.500000) can0 20000004#0004000000000000\n"
                                      "(1700000000.600000) can0 7FF#\n",
                                  "a.log");
    ASSERT_EQ(d.bus.size(), 2u);  // the speed and the empty data frame
    EXPECT_EQ(d.speed_frames, 1u);
    EXPECT_EQ(d.bus[1].frame.id, 0x7ffu);
    EXPECT_EQ(d.bus[1].frame.dlc, 0);
    EXPECT_EQ(d.bus_end_us, 476544u);  // its last line
    EXPECT_EQ(d.can_lines, 6u);
}

TEST(CandumpLog, EqualTimesAreFineBackwardsIsNot) {
    EXPECT_EQ(parse_candump(std::string(kSpeed) + kSpeed, "a.log").bus.size(), 2u);
    const std::string m = input_error_message([] {
        parse_candump(std::string(kSpeed) + "(1700000000.123455) can0 18FEF100#FF001EFFFFFFFFFF\n", "a.log");
    });
    EXPECT_THAT(
        m, HasSubstr("a.log:2: the time '(1700000000.123455)' goes back from the previous line's (line 1)"));
}

TEST(CandumpLog, RefusesMalformedLinesNamingFileAndLine) {
    const auto refused = [](const std::string& line) {
        return input_error_message([&] { parse_candump(std::string(kSpeed) + line + "\n", "drive.log"); });
    };
    EXPECT_THAT(refused("1700000000.2 can0 123#00"),
                HasSubstr("drive.log:2: the time is not in parentheses"));
    EXPECT_THAT(refused("(1700000000) can0 123#00"), HasSubstr("drive.log:2: the time has no decimal point"));
    EXPECT_THAT(refused("(1700000000.2) can0 123#00"), HasSubstr("6 digits of microseconds"));
    EXPECT_THAT(refused("(17000x0000.200000) can0 123#00"), HasSubstr("the time is not a number"));
    EXPECT_THAT(refused("(1700000000.200000) can0"),
                HasSubstr("expected '(SECONDS.USECS) INTERFACE ID#DATA'"));
    EXPECT_THAT(refused("(1700000000.200000) can0 12345#00"),
                HasSubstr("the identifier is not 3 hex digits (standard) or 8 (extended)"));
    EXPECT_THAT(refused("(1700000000.200000) can0 800#00"),
                HasSubstr("the standard identifier is above 7FF"));
    EXPECT_THAT(refused("(1700000000.200000) can0 4FFFFFFF#00"),
                HasSubstr("the extended identifier is above 1FFFFFFF"));
    EXPECT_THAT(refused("(1700000000.200000) can0 12G#00"), HasSubstr("the identifier is not hex"));
    EXPECT_THAT(refused("(1700000000.200000) can0 123#0"), HasSubstr("an odd number of hex digits"));
    EXPECT_THAT(refused("(1700000000.200000) can0 123#000102030405060708"), HasSubstr("more than 8 bytes"));
    EXPECT_THAT(refused("(1700000000.200000) can0 123#0X"), HasSubstr("the data is not hex"));
    EXPECT_THAT(refused("(1700000000.200000) can0 123"), HasSubstr("no '#' between identifier and data"));
    EXPECT_THAT(refused("(1700000000.200000) can0 123#00 X"), HasSubstr("is not a direction, R or T"));
    EXPECT_THAT(refused("(1700000000.200000) can0 123#00 T extra"), HasSubstr("more than a time"));
    EXPECT_THAT(refused("(1700000000.200000) a_very_long_interface 123#00"), HasSubstr("longer than 15"));
    EXPECT_THAT(refused("(1700100000.200000) can0 123#00"),
                HasSubstr("more than 24 h after the first line's"));
    // The message quotes the line.
    EXPECT_THAT(refused("(1700000000.200000) can0 800#00"),
                HasSubstr("in '(1700000000.200000) can0 800#00'"));
}

TEST(CandumpLog, RefusesALogWithoutFramesOrSpeed) {
    EXPECT_THAT(input_error_message([] { parse_candump("# nothing\n\n", "e.log"); }),
                HasSubstr("e.log: no frames (the log is empty)"));
    EXPECT_THAT(input_error_message([] { parse_candump("(1700000000.200000) can0 123#00\n", "e.log"); }),
                HasSubstr("e.log: no CCVS1 frame (PGN 65265, 0x18FEF1xx)"));
}

TEST(CandumpLog, WritesWhatItReads) {
    CanFrame f;
    f.extended = true;
    f.id = 0x18ff4890u;
    f.dlc = 8;
    for (int i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(0x11 * i);
    EXPECT_EQ(candump_line(1700000000123456u, "can0", f),
              "(1700000000.123456) can0 18FF4890#0011223344556677\n");
    CanFrame s;
    s.id = 0x12;
    s.dlc = 1;
    s.data[0] = 0xab;
    EXPECT_EQ(candump_line(5, "vcan0", s), "(0000000000.000005) vcan0 012#AB\n");
    const Drive back = parse_candump(candump_line(1700000000123456u, "can0", ([] {
                                                      CanFrame c;
                                                      c.extended = true;
                                                      c.id = 0x18fef100u;
                                                      c.dlc = 3;
                                                      c.data[2] = 0x1e;
                                                      return c;
                                                  })()) +
                                         candump_line(1700000000223456u, "can0", f),
                                     "w.log");
    ASSERT_EQ(back.bus.size(), 2u);
    EXPECT_EQ(back.bus[1].frame.id, f.id);
    EXPECT_EQ(back.bus[1].frame.data[7], 0x77);
}

}  // namespace
}  // namespace halftruck::host
