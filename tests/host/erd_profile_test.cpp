// Profilometer files in the ERD format: text and binary data parts, several
// channels picked by name or number, units converted to metres, and each
// malformed file refused naming the file, the line or byte, and the value.
#include "road/erd_profile.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "input_error_message.hpp"
#include "road/road_file.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;

// An LTPP-style header: 2 channels (left in mm, right in inches), 0.025 m apart.
std::string header(const std::string& layout, const std::string& units = "UNITSNAMmm      in      \n") {
    return "ERDFILEV2.00\n" + layout + "\nTITLE   Test section 1: run 3\nSHORTNAMLeft    Right   \n" + units +
           "XUNITS  m\nDATE    11/Apr/1997\n\nEND\n";
}

const std::string kText = header("      2,      4,     -1,      1,      5,       0.0250,     -1,") +
                          "  1.0  0.1\n  2.0  0.2\n  3.0 -0.1\n  4.5  0.0\n";

TEST(ErdProfile, TextDataAreReadPerChannelInMetres) {
    const ErdFile e = parse_erd(kText, "run.erd", nullptr);
    EXPECT_FALSE(e.binary);
    EXPECT_EQ(e.samples, 4u);
    EXPECT_EQ(e.spacing_m, 0.025);
    EXPECT_EQ(e.title, "Test section 1: run 3");
    EXPECT_EQ(e.names, (std::vector<std::string>{"Left", "Right"}));
    const RoadProfile left = erd_profile(e, std::string("left"));  // names in any letter case
    const double mm[] = {1.0, 2.0, 3.0, 4.5};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_DOUBLE_EQ(left.elevation_m[i], mm[i] * 1e-3);  // read in mm, times 1e-3
        EXPECT_DOUBLE_EQ(left.distance_m[i], 0.025 * static_cast<double>(i));
    }
    const RoadProfile right = erd_profile(e, std::string("2"));
    EXPECT_DOUBLE_EQ(right.elevation_m[1], 0.2 * 0.0254);
    EXPECT_THAT(
        input_error_message([&] { erd_profile(e, std::nullopt); }),
        HasSubstr("run.erd has 2 profile channels (1 Left, 2 Right): pick one with --channel NAME|N"));
    EXPECT_THAT(input_error_message([&] { erd_profile(e, std::string("3")); }),
                HasSubstr("run.erd: --channel '3' is none of its channels (1 Left, 2 Right)"));
}

std::string little_endian(const std::vector<double>& values, bool doubles) {
    std::string out;
    for (double v : values) {
        std::uint64_t bits = 0;
        std::size_t n = 8;
        if (doubles) {
            std::memcpy(&bits, &v, 8);
        } else {
            const float f = static_cast<float>(v);
            std::uint32_t b = 0;
            std::memcpy(&b, &f, 4);
            bits = b;
            n = 4;
        }
        for (std::size_t i = 0; i < n; ++i) out += static_cast<char>((bits >> (8 * i)) & 0xff);
    }
    return out;
}

TEST(ErdProfile, BinaryDataComeFromTheBinBesideTheHeader) {
    const std::vector<double> values = {1.0, 0.1, 2.0, 0.2, 3.0, -0.1, 4.5, 0.0};
    for (bool doubles : {false, true}) {
        const std::string head = header(std::string("      2,      4,      1,      1,      ") +
                                        (doubles ? "8" : "4") + ",  0.2500000E-01,     1,");
        std::string asked;
        const ErdFile e = parse_erd(head, "dir/run.erd", [&](const std::string& path) {
            asked = path;
            return little_endian(values, doubles);
        });
        EXPECT_EQ(asked, "dir/run.bin");
        EXPECT_TRUE(e.binary);
        const ErdFile t = parse_erd(kText, "run.erd", nullptr);
        for (std::size_t c = 0; c < 2; ++c)
            for (std::size_t i = 0; i < 4; ++i)
                // float32 holds 0.1 in to 3e-9 relative
                EXPECT_NEAR(e.elevation_m[c][i], t.elevation_m[c][i], doubles ? 0.0 : 1e-10) << c << " " << i;
    }
    EXPECT_EQ(erd_binary_path("a/b.c/run"), "a/b.c/run.bin");
    EXPECT_EQ(erd_binary_path("run.ERD"), "run.bin");
}

TEST(ErdProfile, AnErdFileIsARoadFileOfEveryCommand) {
    const std::string dir = std::filesystem::temp_directory_path().string() + "/halftruck-erd-test";
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/run.erd") << kText;
    RoadFileOptions o;
    o.channel = "Right";
    const RoadFile f = read_road_file(dir + "/run.erd", o);
    EXPECT_THAT(f.description, HasSubstr("channel 2 'Right'"));
    EXPECT_DOUBLE_EQ(f.profile.elevation_m[2], -0.1 * 0.0254);
    RoadFileOptions crg_option;
    crg_option.track_v_m = 0.5;
    EXPECT_THAT(input_error_message([&] { read_road_file(dir + "/run.erd", crg_option); }),
                HasSubstr("--track-v and --band apply to OpenCRG (.crg) files only"));
    std::filesystem::remove_all(dir);
}

struct Bad {
    std::string text;
    std::string message;
};

TEST(ErdProfile, EachMalformedFileIsRefusedByName) {
    const std::string ok = "      2,      4,     -1,      1,      5,       0.0250,     -1,";
    const std::string rows = "1 2\n3 4\n5 6\n7 8\n";
    const Bad bad[] = {
        {"", "e.erd:1: an ERD file starts with 'ERDFILEV2.00', got ''"},
        {"ERDFILEV2.00\n", "e.erd:2: the ERD header ends before its data layout line"},
        {"ERDFILEV2.00\n 2, 4, -1\n",
         "e.erd:2: expected 'NCHAN, NPTS, STORAGE, 1, BYTES, INTERVAL', got '2, 4, -1'"},
        {header("      0,      4,     -1,      1,      5,       0.0250,     -1,") + rows,
         "e.erd:2: field 1 (channels) '0' must be from 1 to 1000"},
        {header("      2,      x,     -1,      1,      5,       0.0250,     -1,") + rows,
         "e.erd:2: field 2 (samples per channel) 'x' is not a number"},
        {header("   1000, 100000,     -1,      1,      5,       0.0250,     -1,"),
         "e.erd:2: '1000' channels of '100000' samples are more than the 5e7 values"},
        {header("      2,      4,     -1,      0,      5,       0.0250,     -1,") + rows,
         "e.erd:2: field 4 (independent variable) '0': only 1 (distance implied by the interval) is "
         "supported"},
        {header("      2,      4,     -1,      1,      5,      -0.0250,     -1,") + rows,
         "e.erd:2: field 6 (interval) '-0.0250' must be greater than zero"},
        {header("      2,      4,      1,      1,      2,       0.0250,     -1,"),
         "e.erd:2: field 5 (bytes per value) '2': binary data must be 4 (float32) or 8 (float64) bytes a "
         "value"},
        {"ERDFILEV2.00\n" + ok + "\nUNITSNAMmm      mm\n1 2\n", "e.erd: the ERD header has no 'END' line"},
        {header(ok, "UNITSNAMmm      furlong \n") + rows,
         "e.erd:5: UNITSNAM: channel 2 (Right): unknown unit 'furlong' (m, mm, in, ...)"},
        {header(ok, "") + rows, "e.erd: channel 1 (Left) has no unit (UNITSNAM)"},
        {header(ok) + "1.0 2.0\n3.0 x\n5.0 6.0\n", "e.erd:11: sample 2, channel 2: 'x' is not a number"},
        {header(ok) + "1.0 2.0\n3.0 4.0\n5.0 6.0\n",
         "e.erd:10: the data hold 6 values, the header declares 4 samples of 2 channels (8)"},
        {header(ok) + rows + "9\n", "e.erd:14: more values than the header's 4 samples of 2 channels"},
        {header("      2, 100000,     -1,      1,      5,       0.0250,     -1,") + rows,
         "e.erd:10: the header declares 100000 samples of 2 channels (200000 values), more than the 17 "
         "bytes after END can hold"},
        {header(ok) + "1 2\n3 1e300\n5 6\n7 8\n",
         "e.erd:11: sample 2, channel 2 (Right): 1e+300 in is beyond +-100 km"},
    };
    for (const Bad& b : bad)
        EXPECT_THAT(input_error_message([&] { parse_erd(b.text, "e.erd", nullptr); }), HasSubstr(b.message))
            << b.text;
    const std::string binary = header("      2,      4,      1,      1,      4,       0.0250,     -1,");
    EXPECT_THAT(
        input_error_message(
            [&] { parse_erd(binary, "e.erd", [](const std::string&) { return std::string(31, '\0'); }); }),
        HasSubstr("e.bin: 31 bytes, but the header e.erd declares 4 samples of 2 channels of 4 bytes (32)"));
    EXPECT_THAT(input_error_message([&] {
                    parse_erd(binary, "e.erd", [](const std::string&) {
                        std::string nan = little_endian({1, 2, 3, 4, 5, 6, 7, 8}, false);
                        nan[12] = nan[13] = '\xff', nan[14] = '\xc0',
                        nan[15] = '\x7f';  // sample 2, channel 2: NaN
                        return nan;
                    });
                }),
                HasSubstr("e.bin: byte 12: sample 2, channel 2 (Right): nan in is not a finite number"));
}

}  // namespace
}  // namespace halftruck::host
