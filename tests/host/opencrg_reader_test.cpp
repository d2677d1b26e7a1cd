// ASAM OpenCRG files: the sample files read to the values written in them, the
// layouts of all four formats, options and modifiers, the profiles taken from a
// surface, and a corpus of broken files each refused with its own message.
#include "road/opencrg/opencrg_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "input_error_message.hpp"
#include "io/input_text.hpp"
#include "road/road_csv.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;

const std::string kDir = HALFTRUCK_TEST_DATA_DIR "/opencrg/";

std::string crg_error(const std::string& text) {
    return input_error_message([&] { parse_crg(text, "t.crg"); });
}

// ---- The hand-made ASCII samples -------------------------------------------

// The values of the data lines after the "$$$$" line, read independently of the
// reader: 10-character fields, '*' placeholders as NaN.
std::vector<std::vector<double>> lrfi_rows(const std::string& text, std::size_t per_row) {
    std::vector<std::vector<double>> rows;
    std::size_t pos = text.find("\n$$$$");
    pos = text.find('\n', pos + 1) + 1;
    while (pos < text.size()) {
        const std::size_t end = text.find('\n', pos);
        const std::string line = text.substr(pos, end - pos);
        pos = end == std::string::npos ? text.size() : end + 1;
        std::vector<double> row;
        for (std::size_t i = 0; i < per_row; ++i) {
            const std::string f = line.substr(10 * i, 10);
            row.push_back(f.find('*') != std::string::npos ? NAN : std::strtod(f.c_str(), nullptr));
        }
        rows.push_back(row);
    }
    return rows;
}

void expect_same(double a, double b) {
    if (std::isnan(a))
        EXPECT_TRUE(std::isnan(b));
    else
        EXPECT_EQ(a, b);
}

TEST(OpenCrgAscii, HandmadeStraightReadsToItsText) {
    const CrgSurface s = read_crg(kDir + "handmade_straight.crg");
    EXPECT_EQ(s.format, "LRFI");
    EXPECT_EQ(s.rows, 23u);
    EXPECT_EQ(s.cols, 7u);
    EXPECT_EQ(s.u_start_m, 0.0);
    EXPECT_EQ(s.u_end_m, 22.0);
    EXPECT_EQ(s.u_increment_m, 1.0);
    EXPECT_THAT(s.v_m, ::testing::ElementsAre(-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5));
    EXPECT_FALSE(s.curved);
    EXPECT_TRUE(s.phi_rad.empty());
    EXPECT_TRUE(s.slope.empty());
    EXPECT_EQ(s.nan_count, 3u);
    // Spot values, as written (data line 1 is u = 0).
    EXPECT_EQ(s.at(1, 3), 0.0111111);     // " 0.0000000 0.0000000 0.0000000 0.0111111 ..."
    EXPECT_TRUE(std::isnan(s.at(7, 0)));  // " *missing* 0.0111111 ... 0.0222222 *missing*"
    EXPECT_EQ(s.at(7, 5), 0.0222222);
    EXPECT_TRUE(std::isnan(s.at(7, 6)));
    EXPECT_EQ(s.at(15, 4), -0.0111111);  // fields that touch: " 0.0000000-0.0111111-0.0222222-0.0333333"
    EXPECT_EQ(s.at(15, 6), -0.0333333);
    // Every value, against an independent reading of the text.
    const auto rows = lrfi_rows(text::read_file(kDir + "handmade_straight.crg"), 7);
    ASSERT_EQ(rows.size(), s.rows);
    for (std::size_t r = 0; r < s.rows; ++r)
        for (std::size_t c = 0; c < s.cols; ++c) expect_same(rows[r][c], s.at(r, c));
}

TEST(OpenCrgAscii, MinimalistFileIsTheStraightOne) {
    // Its $CT says it is equivalent: no END_U, V_RIGHT, V_LEFT (the sections are
    // centred on the reference line), no U: channel, no comments.
    const CrgSurface a = read_crg(kDir + "handmade_straight.crg");
    const CrgSurface b = read_crg(kDir + "handmade_straight_minimalist.crg");
    EXPECT_EQ(b.rows, a.rows);
    EXPECT_EQ(b.u_end_m, a.u_end_m);
    EXPECT_EQ(b.v_m, a.v_m);
    ASSERT_EQ(b.elevation_m.size(), a.elevation_m.size());
    for (std::size_t i = 0; i < a.elevation_m.size(); ++i) expect_same(a.elevation_m[i], b.elevation_m[i]);
}

TEST(OpenCrgAscii, HandmadeSlopedHasExplicitPositionsAndASlope) {
    const CrgSurface s = read_crg(kDir + "handmade_sloped.crg");
    EXPECT_THAT(s.v_m, ::testing::ElementsAre(-1.5, -1.25, -1.0, 0.0, 1.0, 1.25, 1.5));
    ASSERT_EQ(s.slope.size(), 23u);
    EXPECT_EQ(s.slope[0], 0.0);  // "**unused**": slopes are per segment
    EXPECT_EQ(s.slope[1], 0.0);
    EXPECT_EQ(s.slope[2], 0.011);
    EXPECT_EQ(s.slope[11], 0.11);
    EXPECT_EQ(s.at(2, 2), 0.0111111);  // " 0.0110000 0.0000000 0.0000000 0.0111111 ..."
    EXPECT_EQ(s.at(7, 6), 0.0333333);
    const auto rows = lrfi_rows(text::read_file(kDir + "handmade_sloped.crg"), 8);
    for (std::size_t r = 0; r < s.rows; ++r)
        for (std::size_t c = 0; c < s.cols; ++c) expect_same(rows[r][c + 1], s.at(r, c));
}

TEST(OpenCrgTrack, SlopeIsIntegratedAlongUIntoTheReferenceLine) {
    const CrgSurface s = read_crg(kDir + "handmade_sloped.crg");
    const RoadProfile p = crg_track(s, 0.0);
    ASSERT_EQ(p.elevation_m.size(), 23u);
    double z_ref = 0.0;  // REFERENCE_LINE_START_Z is not given: 0
    for (std::size_t r = 0; r < s.rows; ++r) {
        if (r > 0) z_ref += s.slope[r] * 1.0;  // slope of the segment into row r, times the increment
        EXPECT_NEAR(p.elevation_m[r], s.at(r, 3) + z_ref, 1e-12) << r;
        EXPECT_EQ(p.distance_m[r], static_cast<double>(r));
    }
    EXPECT_NEAR(p.elevation_m[2], 0.0111111 + 0.011, 1e-12);
    EXPECT_NEAR(p.elevation_m[22], 1.21, 1e-12);  // the sum of the slopes; the grid is 0 at the end
    // Between the sections at v = 0 and v = 1: half way.
    EXPECT_NEAR(crg_track(s, 0.5).elevation_m[7], 0.5 * (s.at(7, 3) + s.at(7, 4)) + 0.011 * 21, 1e-12);
}

TEST(OpenCrgTrack, MissingValuesTakeTheNearestValidOneAcross) {
    const CrgSurface s = read_crg(kDir + "handmade_straight.crg");
    // Row 7: " *missing* 0.0111111 0.0111111 0.0000000 0.0111111 0.0222222 *missing*"
    EXPECT_EQ(crg_track(s, -1.5).elevation_m[7], 0.0111111);
    EXPECT_EQ(crg_track(s, -1.25).elevation_m[7], 0.0111111);
    EXPECT_EQ(crg_track(s, 1.5).elevation_m[7], 0.0222222);
    EXPECT_NEAR(crg_track(s, 1.25).elevation_m[7], 0.0222222, 1e-15);
    EXPECT_EQ(crg_track(s, 0.0).elevation_m[7], 0.0);
    // Beyond the outer sections: the last value (BORDER_MODE_V 2, the default).
    EXPECT_EQ(crg_track(s, 9.0).elevation_m[5], s.at(5, 6));
    EXPECT_EQ(crg_track(s, -9.0).elevation_m[7], 0.0111111);
}

TEST(OpenCrgTrack, BandMeanAveragesTheSectionsInside) {
    const CrgSurface s = read_crg(kDir + "handmade_straight.crg");
    const RoadProfile p = crg_band_mean(s, -0.5, 0.5);
    for (std::size_t r = 0; r < s.rows; ++r)
        EXPECT_NEAR(p.elevation_m[r], (s.at(r, 2) + s.at(r, 3) + s.at(r, 4)) / 3.0, 1e-15);
    EXPECT_NEAR(crg_band_mean(s, -2.0, -1.2).elevation_m[7], 0.0111111, 1e-15);  // the filled NaN
    EXPECT_EQ(crg_band_mean(s, 0.0, 0.0).elevation_m[3], s.at(3, 3));
}

TEST(OpenCrgTrack, RefusesBadArguments) {
    const CrgSurface s = read_crg(kDir + "handmade_straight.crg");
    EXPECT_THAT(input_error_message([&] { crg_track(s, NAN); }),
                HasSubstr("track v nan is not a finite number"));
    EXPECT_THAT(input_error_message([&] { crg_band_mean(s, 0.5, -0.5); }),
                HasSubstr("v1 must not exceed v2"));
    EXPECT_THAT(
        input_error_message([&] { crg_band_mean(s, 0.1, 0.2); }),
        HasSubstr("no long section lies in the band v = 0.1 to 0.2 m (they are at v = -1.5 to 1.5 m)"));
    CrgSurface broken = s;
    broken.elevation_m.pop_back();
    EXPECT_THAT(input_error_message([&] { crg_track(broken, 0.0); }),
                HasSubstr("not a complete OpenCRG surface"));
    CrgSurface holes = s;
    for (std::size_t c = 0; c < s.cols; ++c) holes.elevation_m[4 * s.cols + c] = NAN;
    EXPECT_EQ(
        input_error_message([&] { crg_track(holes, 0.0); }),
        kDir +
            "handmade_straight.crg: data row 5 (u = 4 m) has no valid elevation: every long section is NaN");
}

// ---- The binary Belgian-block scan ----------------------------------------

constexpr std::size_t kBelgianData = 9880;  // first byte after the "$$$$" line
constexpr std::size_t kBelgianChannels = 342;

// The big-endian float32 of section `k` (1..341; 0 is phi) in row `r`, assembled by hand.
double belgian_value(const std::string& bytes, std::size_t r, std::size_t k) {
    const std::size_t at = kBelgianData + (r * kBelgianChannels + k) * 4;
    const std::uint32_t bits = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])) << 24 |
                               static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16 |
                               static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8 |
                               static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
    float f = 0.0f;
    std::memcpy(&f, &bits, 4);
    return f;
}

TEST(OpenCrgBinary, BelgianBlockHasTheShapeItsHeaderGives) {
    const CrgSurface s = read_crg(kDir + "belgian_block.crg");
    EXPECT_EQ(s.format, "KRBI");
    EXPECT_EQ(s.rows, 1001u);  // u 730 to 740 by 0.01
    EXPECT_EQ(s.cols, 341u);   // v -1.7 to 1.7 by 0.01
    EXPECT_EQ(s.u_start_m, 730.0);
    EXPECT_EQ(s.u_end_m, 740.0);
    EXPECT_EQ(s.u_increment_m, 0.01);
    EXPECT_EQ(s.v_m.front(), -1.7);
    EXPECT_NEAR(s.v_m.back(), 1.7, 1e-12);
    EXPECT_NEAR(s.v_m[170], 0.0, 1e-12);
    EXPECT_TRUE(s.curved);
    ASSERT_EQ(s.phi_rad.size(), 1001u);
    EXPECT_EQ(s.phi_rad[0], 2.6527974605560303);     // REFERENCE_LINE_START_PHI; the file's first phi is NaN
    EXPECT_EQ(s.phi_rad[1], 2.6527974605560303);     // the float32 of row 1 is the start heading exactly
    EXPECT_EQ(s.phi_rad[1000], 2.3053245544433594);  // and that of the last row the end heading
    EXPECT_EQ(s.nan_count, 22228u);                  // the unscanned right edge
    EXPECT_TRUE(s.slope.empty());
}

TEST(OpenCrgBinary, BelgianBlockTrackMatchesRecordsDecodedByHand) {
    const std::string bytes = text::read_file(kDir + "belgian_block.crg");
    ASSERT_EQ(bytes[kBelgianData - 1], '\n');
    ASSERT_EQ(bytes.substr(kBelgianData - 5, 4), "$$$$");
    ASSERT_EQ(bytes.size() - kBelgianData, 17118u * 80u);  // 1001 x 342 floats, NaN-padded to 80-byte records
    for (std::size_t k = 1001 * kBelgianChannels; k < 17118u * 20u; ++k)
        EXPECT_TRUE(std::isnan(belgian_value(bytes, 0, k)));
    EXPECT_TRUE(std::isnan(belgian_value(bytes, 0, 0)));  // phi of the first row

    const CrgSurface s = parse_crg(bytes, "belgian_block.crg");
    for (std::size_t k : {171u, 200u, 250u, 341u}) {  // v = 0, 0.29, 0.79, 1.7
        const double v = -1.7 + 0.01 * static_cast<double>(k - 1);
        const RoadProfile p = crg_track(s, v);
        for (std::size_t r : {0u, 1u, 500u, 999u, 1000u})
            EXPECT_EQ(p.elevation_m[r], belgian_value(bytes, r, k)) << k;
    }
    // Between two sections: linear.
    const RoadProfile mid = crg_track(s, 0.005);
    EXPECT_NEAR(mid.elevation_m[500], 0.5 * (belgian_value(bytes, 500, 171) + belgian_value(bytes, 500, 172)),
                1e-12);
    // At the unscanned right edge: the first valid section to its left.
    std::size_t k = 1;
    while (std::isnan(belgian_value(bytes, 500, k))) ++k;
    EXPECT_GT(k, 1u);
    EXPECT_EQ(crg_track(s, -1.7).elevation_m[500], belgian_value(bytes, 500, k));
}

TEST(OpenCrgBinary, BelgianBlockTrackMatchesTheBundledCsv) {
    const CrgSurface s = read_crg(kDir + "belgian_block.crg");
    const RoadProfile p = crg_track(s, 0.0);
    const RoadProfile csv =
        read_road_csv(HALFTRUCK_TEST_DATA_DIR "/../../data/roads/belgian_block_track.csv");
    ASSERT_EQ(csv.distance_m.size(), p.distance_m.size());
    for (std::size_t i = 0; i < p.distance_m.size(); ++i) {
        EXPECT_NEAR(p.distance_m[i], csv.distance_m[i], 1e-9);
        EXPECT_NEAR(p.elevation_m[i], csv.elevation_m[i], 5.000001e-7);  // printed with 6 decimals
    }
}

// ---- Synthetic files: the other layouts and header rules -------------------

std::string crg_text(const std::string& road, const std::string& kd, const std::string& data,
                     const std::string& extra = "") {
    return "$CT\nsynthetic\n$\n$ROAD_CRG\n" + road + "$\n$KD_DEFINITION\n" + kd + "$\n" + extra + "$$$$\n" +
           data;
}

const std::string kRoad =
    "REFERENCE_LINE_INCREMENT = 0.5\nLONG_SECTION_V_RIGHT = -1\nLONG_SECTION_V_INCREMENT = 1\n";
const std::string kThree = "#:LRFI\nD:long section 1,m\nD:long section 2,m\nD:long section 3,m\n";
const std::string kRows = " 0.0100000 0.0200000 0.0300000\n 0.0400000 0.0500000 0.0600000\n";

TEST(OpenCrgAscii, LdfiHasTwentyCharacterFieldsFourToARecord) {
    const std::string kd =
        "#:LDFI\nD:long section 1,m\nD:long section 2,m\nD:long section 3,m\n"
        "D:long section 4,m\nD:long section 5,m\n";
    const auto f = [](const char* v) { return std::string(20 - std::strlen(v), ' ') + v; };
    const std::string data = f("1.00000000000E-03") + f("-2.5") + f("0.003") + f("4") + "\n" + f("5.0") +
                             "\n" + f("10") + f("20") + f("30") + "*missing*\n" + f("50") + "\n";
    const CrgSurface s = parse_crg(crg_text(kRoad, kd, data), "t.crg");
    EXPECT_EQ(s.format, "LDFI");
    EXPECT_EQ(s.rows, 2u);
    EXPECT_EQ(s.u_end_m, 0.5);
    EXPECT_THAT(s.v_m, ::testing::ElementsAre(-1.0, 0.0, 1.0, 2.0, 3.0));
    EXPECT_EQ(s.at(0, 0), 0.001);
    EXPECT_EQ(s.at(0, 1), -2.5);
    EXPECT_EQ(s.at(0, 4), 5.0);
    EXPECT_TRUE(std::isnan(s.at(1, 3)));
    EXPECT_EQ(s.at(1, 4), 50.0);
}

TEST(OpenCrgAscii, LrfiRowsWrapAfterEightValues) {
    std::string kd = "#:LRFI\n", data;
    for (int i = 1; i <= 10; ++i) kd += "D:long section " + std::to_string(i) + ",m\n";
    for (int r = 0; r < 3; ++r) {
        for (int i = 0; i < 10; ++i) {
            char field[16];
            std::snprintf(field, sizeof field, "%10.4f", r + 0.1 * i);
            data += field;
            if (i == 7 || i == 9) data += "\n";
        }
    }
    const CrgSurface s = parse_crg(crg_text(kRoad, kd, data), "t.crg");
    EXPECT_EQ(s.rows, 3u);
    EXPECT_EQ(s.cols, 10u);
    EXPECT_EQ(s.at(2, 9), 2.9);
    EXPECT_EQ(s.at(1, 8), 1.8);
}

TEST(OpenCrgAscii, AcceptsCrlfMixedCaseColumnsBeyond72AndTrailingBlankLines) {
    std::string road = "reference_line_increment = 0.5" + std::string(42, ' ') +
                       "9999 beyond column 72\n"
                       "Long_Section_V_Right = -1\nLONG_SECTION_V_INCREMENT = 1 ! comment\n";
    std::string text = crg_text(road, "* a comment\n" + kThree, kRows + "\n\n");
    text.replace(text.find("$KD_DEFINITION"), 14, "$kd_Definition");
    std::string crlf;
    for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    for (const std::string& t : {text, crlf}) {
        const CrgSurface s = parse_crg(t, "t.crg");
        EXPECT_EQ(s.u_increment_m, 0.5);
        EXPECT_EQ(s.rows, 2u);
        EXPECT_EQ(s.at(1, 2), 0.06);
    }
}

TEST(OpenCrgAscii, PositionsMayComeInAnyOrderAndOtherChannelsAreSkipped) {
    const std::string kd =
        "#:LRFI\nD:long section at v = 0.5,m\nD:friction,-\nD:long section at v = -0.5,m\n";
    const CrgSurface s = parse_crg(crg_text("REFERENCE_LINE_INCREMENT = 1\n", kd, kRows), "t.crg");
    EXPECT_THAT(s.v_m, ::testing::ElementsAre(-0.5, 0.5));
    EXPECT_EQ(s.at(0, 0), 0.03);  // the third channel is at v = -0.5
    EXPECT_EQ(s.at(0, 1), 0.01);
}

TEST(OpenCrgAscii, LongSectionPositionsFromTheRoadParameters) {
    const auto v_of = [](const std::string& road) {
        return parse_crg(crg_text(road, kThree, kRows), "t").v_m;
    };
    using ::testing::ElementsAre;
    EXPECT_THAT(v_of("REFERENCE_LINE_INCREMENT = 1\nLONG_SECTION_V_INCREMENT = 0.5\n"),
                ElementsAre(-0.5, 0.0, 0.5));
    EXPECT_THAT(
        v_of("REFERENCE_LINE_INCREMENT = 1\nLONG_SECTION_V_LEFT = 2\nLONG_SECTION_V_INCREMENT = 0.5\n"),
        ElementsAre(1.0, 1.5, 2.0));
    EXPECT_THAT(v_of("REFERENCE_LINE_INCREMENT = 1\nLONG_SECTION_V_RIGHT = 1\nLONG_SECTION_V_LEFT = 2\n"),
                ElementsAre(1.0, 1.5, 2.0));
    EXPECT_THAT(v_of("REFERENCE_LINE_INCREMENT = 1\n"), ElementsAre(-0.01, 0.0, 0.01));  // the APIs' default
}

TEST(OpenCrgAscii, TheUChannelMayGiveStartAndIncrement) {
    const std::string kd = "#:LRFI\nU:reference line u,m,100,0.25\n" + kThree.substr(7);
    const CrgSurface s = parse_crg(crg_text("LONG_SECTION_V_INCREMENT = 1\n", kd, kRows), "t.crg");
    EXPECT_EQ(s.u_start_m, 100.0);
    EXPECT_EQ(s.u_increment_m, 0.25);
    EXPECT_EQ(s.u_end_m, 100.25);
}

TEST(OpenCrgOptions, AcceptsEntriesThatLeaveTheProfileAlone) {
    const std::string extra =
        "$ROAD_CRG_OPTS\nBORDER_MODE_U = 0\nBORDER_OFFSET_U = 1\nREFLINE_SEARCH_FAR = 2.2\nWARN_MSGS = 10\n"
        "CHECK_EPS = 1e-6\nBORDER_SMOOTH_UBEG = 0\n$\n"
        "$ROAD_CRG_MODS\nSCALE_Z_GRID = 1.0\nSCALE_SLOPE = 1\nGRID_NAN_MODE = 2\nGRID_NAN_OFFSET = 0\n"
        "SCALE_CURVATURE = 0.5\nREFLINE_OFFSET_X = 100\nREFLINE_OFFSET_PHI = 1.57\nREFLINE_OFFSET_Z = 0\n$\n"
        "$ROAD_CRG_MPRO\nPROJ_NM = 'UTM'\n$\n";
    const CrgSurface s = parse_crg(crg_text(kRoad, kThree, kRows, extra), "t.crg");
    EXPECT_EQ(s.border_mode_v, 2);
    EXPECT_EQ(s.at(0, 0), 0.01);
}

TEST(OpenCrgOptions, BorderModeVActsBeyondTheOuterSections) {
    const auto track = [](const std::string& opts, double v) {
        const std::string extra = "$ROAD_CRG_OPTS\n" + opts + "$\n";
        return crg_track(parse_crg(crg_text(kRoad, kThree, kRows, extra), "t.crg"), v).elevation_m[1];
    };
    EXPECT_EQ(track("BORDER_OFFSET_V = 0.5\n", 3.0), 0.06 + 0.5);      // keep last, plus the offset
    EXPECT_NEAR(track("BORDER_OFFSET_V = 0.5\n", 0.5), 0.055, 1e-15);  // inside: no offset
    EXPECT_EQ(track("BORDER_MODE_V = 1\nBORDER_OFFSET_V = 0.25\n", -3.0), 0.25);  // zero, plus the offset
    EXPECT_EQ(track("BORDER_MODE_V = 0\n", 1.0), 0.06);
    EXPECT_THAT(input_error_message([&] { track("BORDER_MODE_V = 0\n", 1.5); }),
                HasSubstr("t.crg: track v = 1.5 m is beyond the long sections (v = -1 to 1 m), where "
                          "$ROAD_CRG_OPTS BORDER_MODE_V = 0 gives no value"));
    // Repeat: the surface again from its right edge (1.5 is -0.5 of the next copy);
    // reflect: mirrored at its left edge (1.5 is 0.5).
    EXPECT_EQ(track("BORDER_MODE_V = 3\n", 1.5), track("", -0.5));
    EXPECT_EQ(track("BORDER_MODE_V = 4\n", 1.5), track("", 0.5));
    EXPECT_EQ(track("BORDER_MODE_V = 4\n", -2.25), track("", 0.25));
    EXPECT_THAT(input_error_message([&] { track("BORDER_MODE_V = 3\nBORDER_OFFSET_V = 1\n", 1.5); }),
                HasSubstr("BORDER_OFFSET_V = 1 with BORDER_MODE_V = 3 (repeat or reflect) is not supported"));
}

TEST(OpenCrgTrack, BankingAddsBankTimesV) {
    const std::string kd = "#:LRFI\nD:reference line banking,m/m\n" + kThree.substr(7);
    const std::string data =
        " 0.1000000 0.0100000 0.0200000 0.0300000\n-0.2000000 0.0400000 0.0500000 0.0600000\n";
    const CrgSurface s = parse_crg(crg_text(kRoad, kd, data), "t.crg");
    EXPECT_NEAR(crg_track(s, 1.0).elevation_m[0], 0.03 + 0.1, 1e-15);
    EXPECT_NEAR(crg_track(s, -0.5).elevation_m[1], 0.045 + 0.1, 1e-15);
    EXPECT_NEAR(crg_track(s, 5.0).elevation_m[1], 0.06 - 0.2,
                1e-15);  // v clipped to the border, as the C API
    EXPECT_NEAR(crg_band_mean(s, -1.0, 1.0).elevation_m[0], 0.02, 1e-15);  // mean v = 0
    const CrgSurface c = parse_crg(crg_text(kRoad + "REFERENCE_LINE_START_B = 0.02\n", kThree, kRows), "t");
    EXPECT_NEAR(crg_track(c, -1.0).elevation_m[1], 0.04 - 0.02, 1e-15);
}

TEST(OpenCrgTrack, ConstantSlopeAndEndElevationBlend) {
    std::string rows;
    for (int r = 0; r < 5; ++r) rows += " 0.0000000 0.0000000 0.0000000\n";
    const std::string road = kRoad + "REFERENCE_LINE_START_Z = 1.0\nREFERENCE_LINE_START_S = 0.1\n";
    const RoadProfile p = crg_track(parse_crg(crg_text(road, kThree, rows), "t"), 0.0);
    EXPECT_THAT(p.elevation_m,
                ::testing::Pointwise(::testing::DoubleNear(1e-15), {1.0, 1.05, 1.1, 1.15, 1.2}));
    // With an end elevation that integration does not reach, both ends still hold.
    const RoadProfile q =
        crg_track(parse_crg(crg_text(road + "REFERENCE_LINE_END_Z = 1.4\n", kThree, rows), "t"), 0.0);
    EXPECT_EQ(q.elevation_m.front(), 1.0);
    EXPECT_EQ(q.elevation_m.back(), 1.4);
    EXPECT_EQ(q.elevation_m[1], 1.05);  // the first step is pure forward integration
    // START_Z alone lifts everything.
    const RoadProfile z =
        crg_track(parse_crg(crg_text(kRoad + "REFERENCE_LINE_START_Z = 2\n", kThree, kRows), "t"), 0);
    EXPECT_EQ(z.elevation_m[0], 2.02);
}

// Big-endian bytes of each value, as float32 or float64.
std::string big_endian(const std::vector<double>& values, bool doubles) {
    std::string out;
    for (double v : values) {
        std::uint64_t bits = 0;
        if (doubles) {
            std::memcpy(&bits, &v, 8);
        } else {
            const float f = static_cast<float>(v);
            std::uint32_t b32 = 0;
            std::memcpy(&b32, &f, 4);
            bits = b32;
        }
        for (int i = doubles ? 7 : 3; i >= 0; --i) out += static_cast<char>(bits >> (8 * i) & 0xff);
    }
    return out;
}

TEST(OpenCrgBinary, KdbiRowsAreCountedFromThePaddedSize) {
    // No END_U: 3 rows x (slope + 2 sections) of 8 bytes = 72 bytes, padded to 80.
    const std::string kd = "#:KDBI\nD:reference line slope,m/m\nD:long section 1,m\nD:long section 2,m\n";
    const double nan = NAN;
    const std::string data = big_endian({nan, 0.1, 0.2, 0.01, 0.3, 0.4, -0.01, 0.5, 0.6, nan}, true);
    const CrgSurface s = parse_crg(
        crg_text("REFERENCE_LINE_INCREMENT = 2\nLONG_SECTION_V_INCREMENT = 1\n", kd, data), "t.crg");
    EXPECT_EQ(s.format, "KDBI");
    EXPECT_EQ(s.rows, 3u);
    EXPECT_EQ(s.u_end_m, 4.0);
    EXPECT_THAT(s.slope, ::testing::ElementsAre(0.0, 0.01, -0.01));
    EXPECT_EQ(s.at(2, 1), 0.6);
    const RoadProfile p = crg_track(s, -0.5);
    EXPECT_THAT(p.elevation_m, ::testing::ElementsAre(0.1, 0.3 + 0.02, 0.5));
}

TEST(OpenCrgBinary, KrbiWithManyRecordsPerRow) {
    std::vector<double> values;
    std::string kd = "#:KRBI\n";
    for (int i = 1; i <= 25; ++i) kd += "D:long section " + std::to_string(i) + ",m\n";
    for (int r = 0; r < 3; ++r)
        for (int i = 0; i < 25; ++i) values.push_back(0.25 * r + 0.5 * i);
    values.resize(80, NAN);  // 75 floats, padded to 4 records
    const std::string road =
        "REFERENCE_LINE_START_U = 10\nREFERENCE_LINE_END_U = 12\nREFERENCE_LINE_INCREMENT = 1\n";
    const CrgSurface s = parse_crg(crg_text(road, kd, big_endian(values, false)), "t.crg");
    EXPECT_EQ(s.rows, 3u);
    EXPECT_EQ(s.cols, 25u);
    EXPECT_EQ(s.at(2, 24), 12.5);
    EXPECT_FALSE(s.curved);
}

TEST(OpenCrgBinary, CurvedWhenPhiChanges) {
    const std::string kd = "#:KRBI\nD:reference line phi,rad\nD:long section 1,m\nD:long section 2,m\n";
    const auto surface = [&](double phi2) {
        const std::string data = big_endian(
            {NAN, 0, 0, 3.1, 0, 0, phi2, 0, 0, 3.1, 0, 0, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN}, false);
        return parse_crg(crg_text("REFERENCE_LINE_INCREMENT = 1\nREFERENCE_LINE_START_PHI = 3.1\n", kd, data),
                         "t");
    };
    EXPECT_FALSE(surface(3.1).curved);
    EXPECT_FALSE(surface(3.1 - 6.283185307179586).curved);  // the same heading
    EXPECT_TRUE(surface(3.0).curved);
    EXPECT_EQ(surface(3.0).phi_rad.size(), 4u);
}

// ---- Broken files ----------------------------------------------------------

// Each file of broken/ (see make_broken.py) and what its message must say.
const std::map<std::string, std::string> kBroken = {
    {"all_nan_row.crg", ":21: data row 3 (u = 2 m) has no valid elevation"},
    {"bad_number.crg", ":20: data row 2, value 2 (columns 11-20): '0.01x0000' is not a number"},
    {"binary_extra_record.crg",
     ": binary data: 160 bytes after the header at byte 348, but the header declares 4"},
    {"binary_garbage.crg", ":1: an OpenCRG file starts with a $CT block, got '\\xfc@"},
    {"binary_infinite.crg", ": binary data at byte 372 (row 2, channel 3): the value is infinite"},
    {"binary_no_end_u_not_records.crg",
     ": binary data: 76 bytes after the header at byte 321: not a whole number"},
    {"binary_nothing_after_header.crg", ": binary data: 0 bytes after the header at byte 348: no road data"},
    {"binary_padding_not_nan.crg", ": binary data at byte 412: a number after the last of the 4 rows"},
    {"binary_phi_nan.crg", ": binary data at byte 364: data row 2: reference line phi is missing (NaN)"},
    {"blank_line_in_data.crg", ":21: data after a blank line (line 20)"},
    {"block_inside_block.crg", ":13: '$ROAD_CRG_OPTS' starts a block inside the $KD_DEFINITION block"},
    {"duplicate_block.crg", ":18: a second $ROAD_CRG block (the first is at line 4)"},
    {"duplicate_key.crg", ":7: $ROAD_CRG: reference_line_end_u is given twice (also on line 6)"},
    {"duplicate_section_number.crg", ":16: $KD_DEFINITION: long section 2 is defined twice"},
    {"elevation_huge.crg", ":21: data row 3, long section at v = 0: elevation 10000000 m is beyond"},
    {"empty.crg", ": empty file"},
    {"empty_field.crg", ":20: data row 2, value 2 (columns 11-20) is empty"},
    {"end_before_start.crg",
     ":6: $ROAD_CRG: REFERENCE_LINE_END_U: '-4.0' must be greater than the start u 0"},
    {"end_slope_without_channel.crg",
     ":12: $ROAD_CRG: REFERENCE_LINE_END_S: '0.02' differs from the start value"},
    {"extra_value.crg", ":19: data row 1: ' 0.0300000' after the last value; a row has 3 values"},
    {"fewer_rows.crg", ": the data end after 4 rows (line 22), but the header declares 5 rows"},
    {"file_reference.crg",
     ":4: $ROAD_CRG beside $ROAD_CRG_FILE (line 18): a file that references another holds no"},
    {"huge_declared.crg", ":6: $ROAD_CRG: u 0 to 1e6 by 1e-12 declares 1e+18 rows of 3 channels, more than"},
    {"increment_huge.crg", ":7: $ROAD_CRG: REFERENCE_LINE_INCREMENT: '1e300' is more than 1000 m"},
    {"increment_overflow.crg", ":6: $ROAD_CRG: REFERENCE_LINE_INCREMENT: '1e308' is more than 1000 m"},
    {"v_position_huge.crg", ":11: $KD_DEFINITION: 'D:long section at v = -1e300,m': v is beyond +-100 km"},
    {"opts_border_offset_huge.crg", ":19: $ROAD_CRG_OPTS: BORDER_OFFSET_V: '1.7e308' is beyond +-100 km"},
    {"increment_nan.crg", ":7: $ROAD_CRG: REFERENCE_LINE_INCREMENT: 'NaN' is not a finite number"},
    {"increment_negative.crg", ":7: $ROAD_CRG: REFERENCE_LINE_INCREMENT: '-1.0' must be greater than zero"},
    {"increment_zero.crg", ":7: $ROAD_CRG: REFERENCE_LINE_INCREMENT: '0.0' must be greater than zero"},
    {"kd_bad_line.crg", ":17: $KD_DEFINITION: expected a '#:', 'U:' or 'D:' line"},
    {"key_without_value.crg", ":6: $ROAD_CRG: expected KEY = VALUE, got 'REFERENCE_LINE_END_U 4.0'"},
    {"ldfi_narrow_fields.crg",
     ":19: data row 1, value 1 (columns 1-20): '0.0000000 0.0000000' is not a number"},
    {"missing_format.crg", ":12: $KD_DEFINITION: no '#:' format line"},
    {"missing_increment.crg", ":4: $ROAD_CRG: REFERENCE_LINE_INCREMENT is missing"},
    {"missing_kd_definition.crg", ": no $KD_DEFINITION block"},
    {"missing_road_crg.crg", ": no $ROAD_CRG block"},
    {"missing_section_number.crg", ":12: $KD_DEFINITION: long sections are numbered 1 to 3, but number 3 is"},
    {"mixed_sections.crg",
     ":16: $KD_DEFINITION: 'D:long section at v = 0.5,m': long sections must be given all"},
    {"mods_grid_nan_mode.crg", ":19: $ROAD_CRG_MODS: GRID_NAN_MODE: '3' is not one of 0 to 2"},
    {"mods_refline_offset_z.crg", ":19: $ROAD_CRG_MODS: REFLINE_OFFSET_Z: '1e6' is beyond +-100 km"},
    {"mods_refpoint.crg",
     ":19: $ROAD_CRG_MODS: the reference point u = 100 m, v = 0 m lies outside the surface"},
    {"mods_scale_slope.crg", ":19: $ROAD_CRG_MODS: scale_slope: '1000' is beyond +-100"},
    {"mods_scale_z.crg", ":19: $ROAD_CRG_MODS: SCALE_Z_GRID: '2e9' is beyond +-100"},
    {"mods_unknown.crg", ":19: $ROAD_CRG_MODS: unknown entry 'SCALE_HEIGHT'"},
    {"more_rows.crg", ":24: more data than the header declares: this would be row 6 of 5 rows"},
    {"never_closed.crg", ": the $ROAD_CRG block opened at line 4 is never closed"},
    {"no_separator.crg", ": the header has no '$$$$' separator line"},
    {"not_ct_first.crg", ":1: an OpenCRG file starts with a $CT block, got '$ROAD_CRG'"},
    {"not_whole_increments.crg", ":6: $ROAD_CRG: u 0 to 4.5 by 1: the length 4.5 m is not a whole number"},
    {"one_row.crg", ": 1 data row(s) after the header (line 17); an OpenCRG surface needs at least two"},
    {"one_section.crg", ":12: $KD_DEFINITION: needs at least two 'D:long section' channels, found 1"},
    {"opts_bad_number.crg", ":19: $ROAD_CRG_OPTS: BORDER_OFFSET_V: 'one' is not a number"},
    {"opts_border_mode_invalid.crg", ":19: $ROAD_CRG_OPTS: BORDER_MODE_V: '7' is not one of 0 to 4"},
    {"opts_smoothing.crg", ":19: $ROAD_CRG_OPTS: BORDER_SMOOTH_UBEG = '5.0' fades the elevation in"},
    {"phi_unit.crg", ":14: $KD_DEFINITION: D:reference line phi: unit 'deg', expected 'rad'"},
    {"record_too_long.crg", ":19: data row 1: a record of 90 characters; LRFI records hold at most 80"},
    {"refline_x_channel.crg", ":14: $KD_DEFINITION: D:reference line x needs a 'D:reference line y' channel"},
    {"row_cut_short.crg", ": the file ends inside data row 5 (after line 34); a row of 10 values takes 2"},
    {"section_unit.crg",
     ":16: $KD_DEFINITION: 'D:long section 3,mm': the unit of a long section must be 'm'"},
    {"sections_too_close.crg",
     ":15: $KD_DEFINITION: the long sections at v = 0 (line 14) and v = 1e-07 are less"},
    {"separator_inside_block.crg", ":17: the '$$' data separator comes inside the $KD_DEFINITION block"},
    {"slope_beyond_one.crg", ":11: $ROAD_CRG: REFERENCE_LINE_START_S: '1.5' must be within -1 to 1 m/m"},
    {"slope_missing_value.crg", ":23: data row 4: reference line slope is missing (NaN)"},
    {"stray_block_end.crg", ":18: a '$' block end, but no block is open"},
    {"text_outside_block.crg", ":18: text outside any block: 'REFERENCE_LINE_INCREMENT = 1.0'"},
    {"truncated_binary.crg",
     ": binary data: 73 bytes after the header at byte 348, but the header declares 4"},
    {"truncated_header.crg", ": the $ROAD_CRG block opened at line 4 is never closed"},
    {"u_channel_conflict.crg", ":14: $KD_DEFINITION: U:reference line u: start 5 differs from"},
    {"unknown_block.crg", ":18: unknown block '$ROAD_CGR'"},
    {"unknown_format.crg", ":13: $KD_DEFINITION: unknown format code 'LRXX'"},
    {"unknown_key.crg", ":11: $ROAD_CRG: unknown key 'REFERENCE_LINE_INCREMNT'"},
    {"v_left_mismatch.crg", ":9: $ROAD_CRG: LONG_SECTION_V_LEFT: '0.75' does not match 3 long sections"},
};

TEST(OpenCrgBroken, EachFileGivesItsOwnMessage) {
    for (const auto& [name, expected] : kBroken) {
        const std::string path = kDir + "broken/" + name;
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        EXPECT_THAT(input_error_message([&] { read_crg(path); }), HasSubstr(path + expected));
    }
}

TEST(OpenCrgBroken, EveryFileOfTheCorpusIsRefusedByName) {
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kDir + "broken")) {
        const std::string path = entry.path().string();
        const std::string message = input_error_message([&] { read_crg(path); });
        EXPECT_EQ(message.rfind(path, 0), 0u) << path << ": " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        ++files;
    }
    EXPECT_GE(files, kBroken.size());
}

TEST(OpenCrgBroken, AHugeDeclaredSizeIsRefusedBeforeAllocating) {
    // 1e7 rows x 6 channels would be 60 million values; the file has almost no data.
    const std::string road =
        "REFERENCE_LINE_END_U = 1e5\nREFERENCE_LINE_INCREMENT = 0.01\nLONG_SECTION_V_INCREMENT = 1\n";
    std::string kd = "#:KDBI\n";
    for (int i = 1; i <= 6; ++i) kd += "D:long section " + std::to_string(i) + ",m\n";
    EXPECT_THAT(crg_error(crg_text(road, kd, std::string(80, '\0'))),
                HasSubstr("declares 10000001 rows of 6 channels, more than the 50000000 values"));
    // Within the bound, the size must still match before anything is read.
    kd = "#:KDBI\nD:long section 1,m\nD:long section 2,m\n";
    EXPECT_THAT(
        crg_error(crg_text(road, kd, std::string(80, '\0'))),
        HasSubstr("t.crg: binary data: 80 bytes after the header at byte 183, but the header declares "
                  "10000001 rows (u 0 to 1e5 by 0.01) x 2 channels of 8 bytes (160000016 bytes, 160000080 "
                  "padded to 80-byte records): the data are cut short"));
}

}  // namespace
}  // namespace halftruck::host
