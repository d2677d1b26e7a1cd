// The DRIVE.csv reader: columns by their header names, comments, the values a
// faulty bus can carry (they reach the monitor), and one clear message naming
// file, line, column and value for every bad input.
#include "replay/drive_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "input_error_message.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;

TEST(DriveFile, ColumnsByNameCommentsAndBlankLines) {
    const Drive d = parse_drive("# a drive\nspeed_kmh,acc_mps2,time_s\n\n10,0.5,0\n12,,0.1\r\n", "d.csv");
    ASSERT_EQ(d.frames.size(), 2u);
    EXPECT_TRUE(d.has_acc_column);
    EXPECT_EQ(d.frames[0].time_s, 0.0);
    EXPECT_EQ(d.frames[0].speed_kmh, 10.0);
    EXPECT_TRUE(d.frames[0].has_acc);
    EXPECT_EQ(d.frames[0].acc_mps2, 0.5);
    EXPECT_FALSE(d.frames[1].has_acc);  // an empty cell: no reading
    EXPECT_EQ(d.frames[1].time_s, 0.1);
}

TEST(DriveFile, FaultValuesReachTheMonitor) {
    const Drive d =
        parse_drive("time_s,speed_kmh,acc_mps2\n0,nan,inf\n1,-inf,NaN\n2,-5,1\n3,Infinity,-INF\n", "d.csv");
    ASSERT_EQ(d.frames.size(), 4u);
    EXPECT_TRUE(std::isnan(d.frames[0].speed_kmh));
    EXPECT_TRUE(std::isinf(d.frames[0].acc_mps2));
    EXPECT_TRUE(std::isinf(d.frames[1].speed_kmh) && d.frames[1].speed_kmh < 0);
    EXPECT_TRUE(std::isnan(d.frames[1].acc_mps2));
    EXPECT_EQ(d.frames[2].speed_kmh, -5.0);
    EXPECT_TRUE(std::isinf(d.frames[3].speed_kmh) && d.frames[3].speed_kmh > 0);
    EXPECT_FALSE(parse_drive("time_s,speed_kmh\n0,1\n", "d.csv").has_acc_column);
}

// A recorded J1939 speed has a 'not available' value: a speed_valid column
// carries it, as the frame's validity bit (issue 18: the monitor's
// speed_invalid could not be produced from a drive file).
TEST(DriveFile, ASpeedValidColumnMarksFramesNotAvailable) {
    const Drive d =
        parse_drive("time_s,speed_valid,speed_kmh\n0,1,10\n0.1,0,\n0.2,0,12\n0.3,1,11\n", "d.csv");
    ASSERT_EQ(d.frames.size(), 4u);
    EXPECT_TRUE(d.frames[0].speed_valid);
    EXPECT_EQ(d.frames[0].speed_kmh, 10.0);
    EXPECT_FALSE(d.frames[1].speed_valid);  // not available, no value
    EXPECT_FALSE(d.frames[2].speed_valid);  // not available, a value the bus still carried
    EXPECT_EQ(d.frames[2].speed_kmh, 12.0);
    EXPECT_TRUE(d.frames[3].speed_valid);
    // Without the column every frame is valid.
    EXPECT_TRUE(parse_drive("time_s,speed_kmh\n0,1\n", "d.csv").frames[0].speed_valid);
    const auto msg = [](const std::string& text) {
        return input_error_message([&] { parse_drive(text, "drive.csv"); });
    };
    EXPECT_THAT(msg("time_s,speed_kmh,speed_valid\n0,10,yes\n"),
                HasSubstr("drive.csv:2, column 3 (speed_valid): 'yes' is not 0 or 1"));
    EXPECT_THAT(msg("time_s,speed_kmh,speed_valid\n0,10,\n"),
                HasSubstr("drive.csv:2, column 3 (speed_valid): '' is not 0 or 1"));
    // A valid frame needs its speed.
    EXPECT_THAT(msg("time_s,speed_kmh,speed_valid\n0,,1\n"),
                HasSubstr("drive.csv:2, column 2 (speed_kmh): ''"));
    EXPECT_THAT(msg("time_s,speed_kmh\n0,\n"), HasSubstr("drive.csv:2, column 2 (speed_kmh): ''"));
}

TEST(DriveFile, EveryErrorNamesFileLineFieldAndValue) {
    const auto msg = [](const std::string& text) {
        return input_error_message([&] { parse_drive(text, "drive.csv"); });
    };
    EXPECT_THAT(msg(""), HasSubstr("drive.csv: no header"));
    EXPECT_THAT(msg("# only\n"), HasSubstr("no header"));
    EXPECT_THAT(msg("time_s,speed\n"), HasSubstr("drive.csv:1: unknown column 'speed'"));
    EXPECT_THAT(msg("time_s,speed_kmh,time_s\n"), HasSubstr("drive.csv:1: column 'time_s' appears twice"));
    EXPECT_THAT(msg("time_s,acc_mps2\n"),
                HasSubstr("drive.csv:1: the header 'time_s,acc_mps2' has no speed_kmh"));
    EXPECT_THAT(msg("time_s,speed_kmh\n"), HasSubstr("drive.csv: a drive needs at least one row"));
    EXPECT_THAT(msg("time_s,speed_kmh\n0,1,2\n"),
                HasSubstr("drive.csv:2: expected 2 fields, got 3 in '0,1,2'"));
    EXPECT_THAT(msg("time_s,speed_kmh\n0,fast\n"),
                HasSubstr("drive.csv:2, column 2 (speed_kmh): 'fast' is not a number"));
    EXPECT_THAT(msg("time_s,speed_kmh\nnan,1\n"),
                HasSubstr("drive.csv:2, column 1 (time_s): 'nan' is not a finite number"));
    EXPECT_THAT(
        msg("time_s,speed_kmh\n0,1\n\n0,2\n"),
        HasSubstr("drive.csv:4, column 1 (time_s): '0' is not greater than the previous time 0 on line 2"));
    EXPECT_THAT(msg("speed_kmh,time_s,acc_mps2\n1,0,up\n"),
                HasSubstr("drive.csv:2, column 3 (acc_mps2): 'up' is not a number"));
    EXPECT_THAT(msg("time_s,speed_kmh\n0,\n"), HasSubstr("column 2 (speed_kmh): '' is not a number"));
    // Times a replay cannot tick through: a stray value must not mean days of ticks, or a hang.
    EXPECT_THAT(
        msg("time_s,speed_kmh\n0,1\n1e7,1\n"),
        HasSubstr("drive.csv:3, column 1 (time_s): '1e7' is more than 86400 s (24 h) after the first row's"));
    EXPECT_THAT(msg("time_s,speed_kmh\n1e300,1\n"),
                HasSubstr("drive.csv:2, column 1 (time_s): '1e300' is beyond +-1e9 s"));
    EXPECT_THAT(input_error_message([] { read_drive_file("/nonexistent/drive.csv"); }),
                HasSubstr("cannot open '/nonexistent/drive.csv'"));
}

}  // namespace
}  // namespace halftruck::host
