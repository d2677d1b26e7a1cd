// Profilers' plain text exports: columns named with their units, converted to
// metres, a channel picked by name or number, and every malformed file refused
// naming the file, the line, the column and the value.
#include "road/profile_text.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "input_error_message.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;

TEST(ProfileText, ColumnsInTheirUnitsBecomeProfilesInMetres) {
    const ProfileText f = parse_profile_text(
        "# a ProVAL-like export\nDistance (ft),Left (in),Right [mm]\n0,0.10,2\n0.5,0.20,3\n# a "
        "note\n1,0.30,4\n",
        "x.txt");
    EXPECT_EQ(f.names, (std::vector<std::string>{"Left", "Right"}));
    EXPECT_EQ(f.distance_unit, "ft");
    std::size_t index = 9;
    const RoadProfile right = profile_text_channel(f, std::string("RIGHT"), &index);
    EXPECT_EQ(index, 1u);
    EXPECT_DOUBLE_EQ(right.distance_m[1], 0.5 * 0.3048);
    EXPECT_DOUBLE_EQ(right.elevation_m[2], 4e-3);
    EXPECT_DOUBLE_EQ(profile_text_channel(f, std::string("1")).elevation_m[0], 0.1 * 0.0254);
    EXPECT_THAT(input_error_message([&] { profile_text_channel(f, std::nullopt); }),
                HasSubstr("x.txt has 2 profile columns (1 Left, 2 Right): pick one with --channel NAME|N"));
    // Blanks or tabs between columns, units after an underscore; one channel needs no --channel.
    const ProfileText g = parse_profile_text("distance_m\televation_mm\n0\t1\n0.25\t2\n", "g.txt");
    EXPECT_DOUBLE_EQ(profile_text_channel(g, std::nullopt).elevation_m[1], 2e-3);
    const ProfileText h = parse_profile_text("distance_m  left_mm  right_mm\n0 1 2\n0.25   3 4\n", "h.txt");
    EXPECT_DOUBLE_EQ(profile_text_channel(h, std::string("right")).elevation_m[1], 4e-3);
}

TEST(ProfileText, EachMalformedFileIsRefusedByName) {
    const std::pair<std::string, std::string> bad[] = {
        {"", "t.txt: no header"},
        {"distance_m\n0\n", "t.txt:1: expected a header of a distance column and 1 to 999 profile columns"},
        {"distance,left_mm\n0,1\n1,2\n", "t.txt:1: column 1 'distance': expected a name with its unit"},
        {"distance_m,left_furlong\n0,1\n1,2\n", "t.txt:1: column 2 'left_furlong': unknown unit 'furlong'"},
        {"distance_m,left_mm\n0,1\n1\n", "t.txt:3: 1 values, the header has 2 columns"},
        {"distance_m,left_mm\n0,1\n1,x\n", "t.txt:3: column 2 (left): 'x' is not a number"},
        {"distance_m,left_mm\n0,1\n0,2\n", "t.txt:3: distance '0' does not increase from the row before"},
        {"distance_m,left_mm\n0,1\n", "t.txt: a profile needs at least two rows, got 1"},
        {"distance_m,left_m\n0,1\n1,1e6\n", "t.txt:3: column 2 (left): '1e6' is beyond +-100 km"},
    };
    for (const auto& [text, message] : bad)
        EXPECT_THAT(input_error_message([&] { parse_profile_text(text, "t.txt"); }), HasSubstr(message))
            << text;
}

}  // namespace
}  // namespace halftruck::host
