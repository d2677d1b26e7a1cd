// Recorded road profiles in CSV (spec section 8): the good files and every error.
#include "road/road_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "input_error_message.hpp"

namespace halftruck::host {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::input_error_message;
using ::testing::Not;

const std::string kHeader = "distance_m,elevation_m\n";

std::string csv_error(const std::string& text) {
    return input_error_message([&] { parse_road_csv(text, "road.csv"); });
}

TEST(RoadCsv, ReadsSamples) {
    const RoadProfile r = parse_road_csv(kHeader + "0,0\n0.5,0.01\n1.5,-0.02\n", "road.csv");
    EXPECT_THAT(r.distance_m, ElementsAre(0.0, 0.5, 1.5));
    EXPECT_THAT(r.elevation_m, ElementsAre(0.0, 0.01, -0.02));
}

TEST(RoadCsv, AcceptsCommentsBomCrlfBlankLinesAndSpacing) {
    const RoadProfile r = parse_road_csv(
        "\xEF\xBB\xBF# recorded on the test track\r\n"
        "   # indented comment\r\n"
        "\r\n"
        " distance_m , elevation_m \r\n"
        "\t0 ,\t1e-3\r\n"
        "# a comment between rows\r\n"
        "\r\n"
        "+2.5, -4E-3\r\n"
        "10,0",  // no final newline
        "road.csv");
    EXPECT_THAT(r.distance_m, ElementsAre(0.0, 2.5, 10.0));
    EXPECT_THAT(r.elevation_m, ElementsAre(0.001, -0.004, 0.0));
}

TEST(RoadCsv, ReadsAFile) {
    const RoadProfile r = read_road_csv(HALFTRUCK_TEST_DATA_DIR "/roads/small_bump.csv");
    EXPECT_THAT(r.distance_m, ElementsAre(0.0, 1.0, 1.25, 1.5, 2.0));
    EXPECT_THAT(r.elevation_m, ElementsAre(0.0, 0.0, 0.05, 0.0, 0.0));
}

TEST(RoadCsv, WrongHeader) {
    EXPECT_EQ(csv_error("x,y\n0,0\n1,0\n"),
              "road.csv:1: expected header 'distance_m,elevation_m', got 'x,y'");
    EXPECT_EQ(csv_error("# comment\n\n0,0\n1,0\n"),
              "road.csv:3: expected header 'distance_m,elevation_m', got '0,0'");
    EXPECT_EQ(csv_error("distance_m,elevation_m,extra\n"),
              "road.csv:1: expected header 'distance_m,elevation_m', got 'distance_m,elevation_m,extra'");
    EXPECT_EQ(csv_error("elevation_m,distance_m\n"),
              "road.csv:1: expected header 'distance_m,elevation_m', got 'elevation_m,distance_m'");
}

TEST(RoadCsv, EmptyFile) {
    for (const char* text : {"", "\n\n", "# only\n# comments\n", "\xEF\xBB\xBF"})
        EXPECT_THAT(csv_error(text), HasSubstr("road.csv: no header 'distance_m,elevation_m'"));
}

TEST(RoadCsv, RowWithoutTwoFields) {
    EXPECT_THAT(csv_error(kHeader + "0,0\n1,0,7\n"), HasSubstr("road.csv:3: expected 2 fields"));
    EXPECT_THAT(csv_error(kHeader + "0,0\n1,0,7\n"), HasSubstr("got 3 in '1,0,7'"));
    EXPECT_THAT(csv_error(kHeader + "0,0\n1\n"), HasSubstr("road.csv:3: expected 2 fields"));
    EXPECT_THAT(csv_error(kHeader + "0,0\n1\n"), HasSubstr("got 1 in '1'"));
    EXPECT_THAT(csv_error(kHeader + "0;0\n"), HasSubstr("road.csv:2: expected 2 fields"));
}

TEST(RoadCsv, ValueThatIsNotANumberNamesLineColumnAndValue) {
    EXPECT_EQ(csv_error(kHeader + "0,0\nabc,1\n"),
              "road.csv:3, column 1 (distance_m): 'abc' is not a number");
    EXPECT_EQ(csv_error(kHeader + "0,1.0abc\n"),
              "road.csv:2, column 2 (elevation_m): '1.0abc' is not a number");
    EXPECT_EQ(csv_error(kHeader + "0,\n"), "road.csv:2, column 2 (elevation_m): '' is not a number");
    EXPECT_EQ(csv_error(kHeader + ",0\n"), "road.csv:2, column 1 (distance_m): '' is not a number");
    EXPECT_EQ(csv_error(kHeader + "0,0 # note\n"),
              "road.csv:2, column 2 (elevation_m): '0 # note' is not a number");
}

TEST(RoadCsv, NonFiniteValuesAreErrors) {
    EXPECT_EQ(csv_error(kHeader + "nan,0\n"),
              "road.csv:2, column 1 (distance_m): 'nan' is not a finite number");
    EXPECT_EQ(csv_error(kHeader + "0,inf\n"),
              "road.csv:2, column 2 (elevation_m): 'inf' is not a finite number");
    EXPECT_EQ(csv_error(kHeader + "0,-1e999\n"),
              "road.csv:2, column 2 (elevation_m): '-1e999' is out of range");
}

TEST(RoadCsv, DistancesMustStrictlyIncrease) {
    std::string rows;
    for (int i = 0; i < 5; ++i) rows += std::to_string(i) + ",0\n";  // lines 2 to 6
    rows += "# 7\n# 8\n\n# 10\n";
    EXPECT_EQ(
        csv_error(kHeader + rows + "5.0,0\n5.0,0.1\n"),
        "road.csv:12, column 1 (distance_m): '5.0' is not greater than the previous distance 5.0 on line 11");
    EXPECT_EQ(
        csv_error(kHeader + "1,0\n# c\n0.5,0\n"),
        "road.csv:4, column 1 (distance_m): '0.5' is not greater than the previous distance 1 on line 2");
}

TEST(RoadCsv, FewerThanTwoSamples) {
    EXPECT_EQ(csv_error(kHeader), "road.csv: a profile needs at least two samples, got 0");
    EXPECT_EQ(csv_error(kHeader + "0,0\n"), "road.csv: a profile needs at least two samples, got 1");
}

TEST(RoadCsv, BinaryInputGivesAOneLinePrintableMessage) {
    const std::string junk("\x89PNG\r\n\x1a\n\x00\x00", 10);
    const std::string message = csv_error(junk);
    EXPECT_THAT(message, HasSubstr("road.csv:1: expected header 'distance_m,elevation_m', got '\\x89PNG'"));
    EXPECT_THAT(message, Not(HasSubstr("\n")));
    EXPECT_THAT(csv_error(kHeader + std::string("0,\x00", 3)),
                HasSubstr("road.csv:2, column 2 (elevation_m): '\\x00' is not a number"));
}

TEST(RoadCsv, HugeInputStaysShortAndFast) {
    const std::string message = csv_error(kHeader + "0," + std::string(1 << 20, '1') + "\n");
    EXPECT_THAT(message, HasSubstr("road.csv:2, column 2 (elevation_m): '111"));
    EXPECT_LT(message.size(), 200u);
    std::string rows = kHeader;
    for (int i = 0; i < 100000; ++i) rows += std::to_string(i) + ",0.5\n";
    EXPECT_EQ(parse_road_csv(rows, "road.csv").distance_m.size(), 100000u);
    // A long previous distance is shown as a number, not as its whole text.
    const std::string long_zero = "1." + std::string(1000, '0');
    const std::string repeated = csv_error(kHeader + long_zero + ",0\n1,0\n");
    EXPECT_THAT(repeated, HasSubstr("is not greater than the previous distance 1 on line 2"));
    EXPECT_LT(repeated.size(), 200u);
}

TEST(RoadCsv, MissingFileNamesThePathAndTheReason) {
    const std::string path = HALFTRUCK_TEST_DATA_DIR "/roads/foo.csv";
    EXPECT_EQ(input_error_message([&] { read_road_csv(path); }),
              "cannot open '" + path + "': No such file or directory");
}

TEST(RoadCsv, FileErrorsNameTheFile) {
    const std::string path = HALFTRUCK_TEST_DATA_DIR "/roads/not_increasing.csv";
    EXPECT_EQ(
        input_error_message([&] { read_road_csv(path); }),
        path + ":4, column 1 (distance_m): '1.0' is not greater than the previous distance 1.0 on line 3");
}

}  // namespace
}  // namespace halftruck::host
