// OpenCRG's own crg-txt sample set (tests/data/opencrg/crg-txt, Apache-2.0):
// every valid file is read, and its wheel tracks equal those of an independent
// decode written here (fields cut from the text by their columns, missing
// values filled, the slope summed, the banking added) rather than the
// reader's. Also file references ($ROAD_CRG_FILE) and the modifiers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "input_error_message.hpp"
#include "road/opencrg/opencrg_reader.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;

const std::string kSet = HALFTRUCK_TEST_DATA_DIR "/opencrg/crg-txt/";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The decode of the test: the channel names of the D: lines, the number after
// REFERENCE_LINE_INCREMENT, and the data rows cut into fixed-width fields.
struct Decoded {
    std::vector<std::string> channels;
    std::vector<std::vector<double>> rows;
    double increment = 0.0;
    int index_of(const std::string& prefix) const {
        for (std::size_t i = 0; i < channels.size(); ++i)
            if (channels[i].rfind(prefix, 0) == 0) return static_cast<int>(i);
        return -1;
    }
};

Decoded decode(const std::string& path) {
    std::istringstream in(slurp(path));
    Decoded d;
    std::string line;
    int width = 10, per_record = 8;
    while (std::getline(in, line) && line.rfind("$$$$", 0) != 0) {
        if (line.rfind("D:", 0) == 0) d.channels.push_back(line.substr(2, line.find(',') - 2));
        if (line.rfind("#:LDFI", 0) == 0) width = 20, per_record = 4;
        if (line.rfind("REFERENCE_LINE_INCREMENT", 0) == 0)
            d.increment = std::stod(line.substr(line.find('=') + 1));
    }
    const std::size_t n = d.channels.size();
    std::vector<double> row;
    while (std::getline(in, line)) {
        for (int i = 0; i < per_record && row.size() < n; ++i) {
            const std::string field =
                line.substr(static_cast<std::size_t>(i * width), static_cast<std::size_t>(width));
            const auto first = field.find_first_not_of(' ');
            row.push_back(field[first] == '*' ? kNaN : std::stod(field));
        }
        if (row.size() == n) {
            d.rows.push_back(row);
            row.clear();
        }
    }
    return d;
}

std::vector<double> section_v(const Decoded& d) {
    std::vector<double> v;
    for (const std::string& c : d.channels) {
        if (c.rfind("long section at v =", 0) == 0) v.push_back(std::stod(c.substr(19)));
        if (c.rfind("long section ", 0) == 0 && c.find('=') == std::string::npos)
            v.push_back(-1.5 + 0.5 * (std::stod(c.substr(13)) - 1.0));  // these files: 0.5 m apart, centred
    }
    return v;
}

// z at v of each row: missing values filled from the nearest valid one
// towards lower v, else higher v (GRID_NAN_MODE 2), linear between sections,
// plus the slope summed per segment, plus banking x v.
std::vector<double> expected_track(const Decoded& d, double v) {
    const std::vector<double> sv = section_v(d);
    const int slope = d.index_of("reference line slope"), bank = d.index_of("reference line banking");
    std::vector<double> z;
    double zref = 0.0;
    for (std::size_t r = 0; r < d.rows.size(); ++r) {
        std::vector<double> s;
        for (std::size_t c = 0; c < d.channels.size(); ++c)
            if (d.channels[c].rfind("long section", 0) == 0) s.push_back(d.rows[r][c]);
        for (std::size_t c = 0; c < s.size(); ++c) {
            if (!std::isnan(s[c])) continue;
            for (std::size_t k = c; k-- > 0;)
                if (!std::isnan(s[k])) {
                    s[c] = s[k];
                    break;
                }
            if (std::isnan(s[c]))
                for (std::size_t k = c + 1; k < s.size(); ++k)
                    if (!std::isnan(s[k])) {
                        s[c] = s[k];
                        break;
                    }
        }
        std::size_t j = 0;
        while (j + 2 < sv.size() && sv[j + 1] <= v) ++j;
        const double f = (v - sv[j]) / (sv[j + 1] - sv[j]);
        const double grid = f == 0.0 ? s[j] : f == 1.0 ? s[j + 1] : (1.0 - f) * s[j] + f * s[j + 1];
        if (slope >= 0 && r > 0) zref += d.rows[r][static_cast<std::size_t>(slope)] * d.increment;
        z.push_back(grid + zref + (bank >= 0 ? d.rows[r][static_cast<std::size_t>(bank)] * v : 0.0));
    }
    return z;
}

struct Sample {
    const char* file;
    const char* data_file;  // the file that holds the data (itself, or the one it references)
    bool curved;
    double increment_m;
};

const Sample kSamples[] = {
    {"handmade_arc.crg", "handmade_arc.crg", true, 4.0},
    {"handmade_banked.crg", "handmade_banked.crg", false, 1.0},
    {"handmade_circle.crg", "handmade_circle.crg", true, 10.0},
    {"handmade_curved.crg", "handmade_curved.crg", true, 1.0},
    {"handmade_curved_banked_sloped.crg", "handmade_curved_banked_sloped.crg", true, 1.0},
    {"handmade_curved_minimalist.crg", "handmade_curved_minimalist.crg", true, 1.0},
    {"handmade_platform.crg", "handmade_platform.crg", false, 1.0},
    {"handmade_sloped.crg", "handmade_sloped.crg", false, 1.0},
    {"handmade_sloped_opts.crg", "handmade_sloped_opts.crg", false, 1.0},
    {"handmade_straight.crg", "handmade_straight.crg", false, 1.0},
    {"handmade_straight_NaN.crg", "handmade_straight_NaN.crg", false, 1.0},
    {"handmade_straight_double.crg", "handmade_straight_double.crg", false, 1.0},
    {"handmade_straight_minimalist.crg", "handmade_straight_minimalist.crg", false, 1.0},
    {"handmade_vtest.crg", "handmade_vtest.crg", false, 1.0},
    {"fileref.crg", "handmade_curved_banked_sloped.crg", true, 1.0},
    {"fileref_mods.crg", "handmade_curved_banked_sloped.crg", true, 1.0},
    {"fileref_opts.crg", "handmade_curved_banked_sloped.crg", true, 1.0},
};

TEST(OpenCrgSampleSet, EveryValidFileReadsAndItsTracksMatchAnIndependentDecode) {
    for (const Sample& sample : kSamples) {
        SCOPED_TRACE(sample.file);
        const CrgSurface s = read_crg(kSet + sample.file);
        const Decoded d = decode(kSet + sample.data_file);
        EXPECT_EQ(s.curved, sample.curved);
        EXPECT_EQ(s.u_increment_m, sample.increment_m);  // $ROAD_CRG's, whatever U:reference line x says
        EXPECT_EQ(s.v_m, section_v(d));
        ASSERT_EQ(s.rows, d.rows.size());
        // On the reference line, on a long section off it, and between two.
        for (double v : {0.0, -1.25, 1.0, 0.6}) {
            const std::vector<double> expected = expected_track(d, v);
            const RoadProfile p = crg_track(s, v);
            for (std::size_t r = 0; r < s.rows; ++r) {
                // The decodes parse the same decimal text; they differ only by
                // the order of rounding in the sums (1e-12 m is far below it).
                EXPECT_NEAR(p.elevation_m[r], expected[r], 1e-12) << "v " << v << " row " << r;
                EXPECT_DOUBLE_EQ(p.distance_m[r], static_cast<double>(r) * sample.increment_m);
            }
        }
        const bool referenced = std::string(sample.file) != sample.data_file;
        EXPECT_EQ(s.referenced_by.size(), referenced ? 1u : 0u);
        if (referenced) {
            EXPECT_EQ(s.referenced_by[0], kSet + sample.file);
        }
    }
}

TEST(OpenCrgSampleSet, TheOneInvalidFileNamesTheFileItReferencesThatIsMissing) {
    // testOptionBorderMode.crg references ../../../crg-txt/handmade_sloped_opt.crg,
    // which the set does not have (its file is handmade_sloped_opts.crg).
    const std::string path = kSet + "testOptionBorderMode.crg";
    const std::string message = input_error_message([&] { read_crg(path); });
    EXPECT_THAT(message, HasSubstr(path + ":36: $ROAD_CRG_FILE: cannot read '" + kSet +
                                   "../../../crg-txt/handmade_sloped_opt.crg': No such file or directory"));
}

TEST(OpenCrgSampleSet, TheSetHasEveryFileOfTheDistribution) {
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kSet))
        files += entry.path().extension() == ".crg" ? 1 : 0;
    EXPECT_EQ(files, 18u);  // the 17 above and testOptionBorderMode.crg
}

// ---- File references -------------------------------------------------------

struct Scratch {
    std::string dir;
    Scratch() {
        char name[] = "/tmp/halftruck-crgref-XXXXXX";
        dir = ::mkdtemp(name);
    }
    ~Scratch() { std::filesystem::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) const {
        const std::string path = dir + "/" + name;
        std::filesystem::create_directories(std::filesystem::path(path).parent_path());
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
};

std::string reference(const std::string& lines, const std::string& extra = "") {
    return "$CT\na reference\n$\n$ROAD_CRG_FILE\n" + lines + "$\n" + extra;
}

TEST(OpenCrgFileReference, RelativeToTheReferencingFileSplitOverLinesAndThroughTheEnvironment) {
    const Scratch t;
    t.write("data/straight.crg", slurp(kSet + "handmade_straight.crg"));
    const std::vector<double> expected = crg_track(read_crg(kSet + "handmade_straight.crg"), 0.5).elevation_m;
    const auto track = [](const std::string& path) { return crg_track(read_crg(path), 0.5).elevation_m; };
    EXPECT_EQ(track(t.write("a.crg", reference("data/straight.crg\n"))), expected);
    EXPECT_EQ(track(t.write("b.crg",
                            reference("data/strai\n* a comment between\nght.crg  ! and a trailing one\n"))),
              expected);
    ::setenv("HALFTRUCK_CRG_TEST_DIR", (t.dir + "/data").c_str(), 1);
    EXPECT_EQ(track(t.write("sub/c.crg", reference("  $HALFTRUCK_CRG_TEST_DIR/straight.crg\n"))), expected);
    // A chain: d -> a -> straight.
    const CrgSurface chained = read_crg(t.write("d.crg", reference("a.crg\n")));
    EXPECT_EQ(crg_track(chained, 0.5).elevation_m, expected);
    EXPECT_EQ(chained.referenced_by, (std::vector<std::string>{t.dir + "/d.crg", t.dir + "/a.crg"}));
    ::unsetenv("HALFTRUCK_CRG_TEST_DIR");
    EXPECT_THAT(
        input_error_message([&] { read_crg(t.dir + "/sub/c.crg"); }),
        HasSubstr("sub/c.crg:5: $ROAD_CRG_FILE '$HALFTRUCK_CRG_TEST_DIR/straight.crg': the environment "
                  "variable 'HALFTRUCK_CRG_TEST_DIR' is not set"));
}

TEST(OpenCrgFileReference, ALoopIsRefusedNamingEveryFileInIt) {
    const Scratch t;
    t.write("a.crg", reference("b.crg\n"));
    t.write("b.crg", reference("./c.crg\n"));
    t.write("c.crg", reference("a.crg\n"));
    EXPECT_THAT(
        input_error_message([&] { read_crg(t.dir + "/a.crg"); }),
        HasSubstr(t.dir + "/./c.crg:5: $ROAD_CRG_FILE: the file references form a loop: '" + t.dir +
                  "/a.crg' -> '" + t.dir + "/b.crg' -> '" + t.dir + "/./c.crg' -> '" + t.dir + "/./a.crg'"));
    t.write("self.crg", reference("self.crg\n"));
    EXPECT_THAT(input_error_message([&] { read_crg(t.dir + "/self.crg"); }), HasSubstr("form a loop"));
}

TEST(OpenCrgFileReference, ItsOwnOptionsAndModifiersReplaceTheReferencedFilesEvenEmpty) {
    const Scratch t;
    const std::string data = slurp(kSet + "handmade_straight.crg");
    const std::size_t at = data.find("$KD_Definition");
    t.write("scaled.crg", data.substr(0, at) + "$ROAD_CRG_MODS\nSCALE_Z_GRID = 3\n$\n" + data.substr(at));
    const double base = crg_track(read_crg(kSet + "handmade_straight.crg"), 0.0).elevation_m[1];
    const auto z1 = [](const std::string& path) { return crg_track(read_crg(path), 0.0).elevation_m[1]; };
    EXPECT_DOUBLE_EQ(z1(t.dir + "/scaled.crg"), 3.0 * base);
    EXPECT_DOUBLE_EQ(z1(t.write("keeps.crg", reference("scaled.crg\n"))), 3.0 * base);
    EXPECT_DOUBLE_EQ(z1(t.write("empty.crg", reference("scaled.crg\n", "$ROAD_CRG_MODS\n$\n"))), base);
    EXPECT_DOUBLE_EQ(
        z1(t.write("twice.crg", reference("scaled.crg\n", "$ROAD_CRG_MODS\nSCALE_Z_GRID = 2\n$\n"))),
        2.0 * base);
}

TEST(OpenCrgFileReference, BadReferencesAreRefusedByName) {
    const Scratch t;
    EXPECT_THAT(input_error_message([&] { read_crg(t.write("none.crg", reference("* only a comment\n"))); }),
                HasSubstr("none.crg:4: $ROAD_CRG_FILE names no file"));
    EXPECT_THAT(
        input_error_message([&] { read_crg(t.write("missing.crg", reference("nowhere.crg\n"))); }),
        HasSubstr("missing.crg:5: $ROAD_CRG_FILE: cannot read '" + t.dir + "/nowhere.crg': No such file"));
    EXPECT_THAT(input_error_message([&] { parse_crg(reference("x.crg\n"), "mem.crg"); }),
                HasSubstr("mem.crg:5: $ROAD_CRG_FILE 'x.crg': references are read from files only"));
}

// ---- Modifiers ---------------------------------------------------------------

std::string with_mods(const std::string& mods, const std::string& file = "handmade_straight_NaN.crg") {
    const std::string data = slurp(kSet + file);
    const std::size_t at = data.find("$KD_Definition");
    return data.substr(0, at) + "$ROAD_CRG_MODS\n" + mods + "$\n" + data.substr(at);
}

TEST(OpenCrgModifiers, ScalingOffsetsReferencePointAndMissingValues) {
    const CrgSurface plain = read_crg(kSet + "handmade_straight_NaN.crg");
    const auto track = [](const std::string& mods, double v) {
        return crg_track(parse_crg(with_mods(mods), "m.crg"), v).elevation_m;
    };
    const std::vector<double> base = crg_track(plain, -1.0).elevation_m;
    std::vector<double> z = track("SCALE_Z_GRID = -2\n", -1.0);
    for (std::size_t r = 0; r < z.size(); ++r) EXPECT_DOUBLE_EQ(z[r], -2.0 * base[r]);
    z = track("REFLINE_OFFSET_Z = 0.5\n", -1.0);
    for (std::size_t r = 0; r < z.size(); ++r) EXPECT_DOUBLE_EQ(z[r], base[r] + 0.5);
    // By reference point: z at (u = 3 m, v = -1 m) becomes 2 m; REFLINE_OFFSET_Z then does not apply.
    z = track("REFPOINT_U = 3\nREFPOINT_V = -1\nREFPOINT_Z = 2\nREFLINE_OFFSET_Z = 7\n", -1.0);
    EXPECT_DOUBLE_EQ(z[3], 2.0);
    for (std::size_t r = 0; r < z.size(); ++r) EXPECT_NEAR(z[r] - base[r], 2.0 - base[3], 1e-15);
    // U_FRACTION 1 is the end of u; V_FRACTION 0 the right edge.
    EXPECT_DOUBLE_EQ(
        track("REFPOINT_U_FRACTION = 1\nREFPOINT_V_FRACTION = 0\nREFPOINT_Z = -1\n", -1.5).back(), -1.0);
    // Length and width: u and v scaled.
    const CrgSurface wide = parse_crg(with_mods("SCALE_LENGTH = 2\nSCALE_WIDTH = 0.5\n"), "m.crg");
    EXPECT_EQ(wide.u_increment_m, 2.0);
    EXPECT_EQ(wide.v_m.front(), -0.75);
    EXPECT_EQ(crg_track(wide, -0.5).elevation_m, base);
    // Row 3 (u = 3 m) has values at v = -1.5 to -0.5 only: left of them, missing values.
    EXPECT_DOUBLE_EQ(crg_track(plain, 1.0).elevation_m[3], 0.0111111);  // keep last (the default)
    EXPECT_DOUBLE_EQ(track("GRID_NAN_MODE = 1\n", 1.0)[3], 0.0);        // set zero
    EXPECT_DOUBLE_EQ(track("GRID_NAN_MODE = 1\nGRID_NAN_OFFSET = 0.25\n", 1.0)[3], 0.25);
    EXPECT_DOUBLE_EQ(track("GRID_NAN_OFFSET = -0.5\n", 1.0)[3], 0.0111111 - 0.5);
    EXPECT_THAT(input_error_message([&] { track("GRID_NAN_MODE = 0\n", 1.0); }),
                HasSubstr("m.crg: no elevation at u = 2 m, v = 1 m: a missing value, which $ROAD_CRG_MODS "
                          "GRID_NAN_MODE = 0 keeps missing"));
    // A scale that takes a slope beyond +-1 m/m is refused.
    EXPECT_THAT(input_error_message(
                    [] { parse_crg(with_mods("SCALE_SLOPE = 100\n", "handmade_sloped.crg"), "s.crg"); }),
                HasSubstr("s.crg: $ROAD_CRG_MODS: SCALE_SLOPE makes the SLOPE of data row"));
}

TEST(OpenCrgModifiers, TheSampleSetsMisplacedExponentSignIsReadAsTheCApiReadsIt) {
    const CrgSurface s = read_crg(kSet + "handmade_platform.crg");  // grid_nan_mode = 2.000000000+e00
    EXPECT_EQ(s.grid_nan_mode, 2);
    EXPECT_THAT(input_error_message([] { parse_crg(with_mods("GRID_NAN_MODE = 2.0+x00\n"), "m.crg"); }),
                HasSubstr("GRID_NAN_MODE: '2.0+x00' is not a number"));
}

// ---- A reference line given by its points ----------------------------------

std::string xy_file(const std::string& rows) {
    return "$CT\nxy\n$\n$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1.0\nLONG_SECTION_V_INCREMENT = 1\n$\n"
           "$KD_DEFINITION\n#:LRFI\nD:reference line x,m\nD:reference line y,m\nD:long section 1,m\n"
           "D:long section 2,m\n$\n$$$$\n" +
           rows;
}

TEST(OpenCrgReferencePoints, XAndYGiveTheHeadingAndMustBeTheIncrementApart) {
    const double h = std::sqrt(0.5);
    char rows[512];
    std::snprintf(rows, sizeof rows,
                  "%10.7f%10.7f 0.0100000 0.0200000\n%10.7f%10.7f 0.0300000 0.0400000\n%10.7f%10.7f "
                  "0.0500000 0.0600000\n",
                  0.0, 0.0, h, h, 2 * h, 2 * h);
    const CrgSurface straight = parse_crg(xy_file(rows), "xy.crg");
    EXPECT_FALSE(straight.curved);
    EXPECT_NEAR(straight.phi_rad[1], M_PI / 4, 1e-6);
    EXPECT_DOUBLE_EQ(crg_track(straight, 0.5).elevation_m[2], 0.06);
    std::snprintf(rows, sizeof rows,
                  "%10.7f%10.7f 0.0100000 0.0200000\n%10.7f%10.7f 0.0300000 0.0400000\n%10.7f%10.7f "
                  "0.0500000 0.0600000\n",
                  0.0, 0.0, 1.0, 0.0, 1.0 + h, h);
    EXPECT_TRUE(parse_crg(xy_file(rows), "xy.crg").curved);
    EXPECT_THAT(
        input_error_message([] {
            parse_crg(
                xy_file(
                    " 0.0000000 0.0000000 0.0100000 0.0200000\n 2.0000000 0.0000000 0.0300000 0.0400000\n"),
                "xy.crg");
        }),
        HasSubstr("data row 2: the reference line points (0, 0) and (2, 0) are 2 m apart, but "
                  "REFERENCE_LINE_INCREMENT is 1 m"));
}

}  // namespace
}  // namespace halftruck::host
