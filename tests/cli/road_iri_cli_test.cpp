// `halftruck road iri` and the IRI and profilometer files of `road info`, as a
// user runs them: the figures, the CSV, the JSON, the plot, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;

const std::string kData = HALFTRUCK_TEST_DATA_DIR;
const std::string kErd = kData + "/erd/two_tracks.erd";
const std::string kErdBin = kData + "/erd/two_tracks_bin.erd";

TEST(RoadIriCli, InfoGivesTheIriOfEachKindOfRoadFile) {
    const std::string road = scratch_dir() + "/iri_c.csv";
    ASSERT_EQ(run_halftruck("road iso8608 --class C --length-m 1000 --seed 2 --out " + road).exit_code, 0);
    CliResult r = run_halftruck("road info " + road + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // An ISO 8608 class C road (a poor road) rides as 6 to 12 m/km on the IRI scale.
    const double iri = json_number(r.out, "iri_m_per_km");
    EXPECT_GT(iri, 6.0);
    EXPECT_LT(iri, 12.0);
    r = run_halftruck("road info " + road);
    EXPECT_THAT(r.out, HasSubstr("IRI           "));
    EXPECT_THAT(r.out, HasSubstr(" m/km (the profile; ASTM E1926, 80 km/h, 250 mm moving average)"));
    // An OpenCRG surface: its reference line's, unless another track is asked.
    r = run_halftruck("road info " + kData + "/opencrg/belgian_block.crg --json --track-v 0.5");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("\"iri_note\": \"track v = 0.5 m\""));
    EXPECT_GT(json_number(r.out, "iri_m_per_km"), 0.0);
    // A profile too coarse for the IRI says why, and the JSON carries null.
    r = run_halftruck("road info " + kData + "/opencrg/crg-txt/handmade_arc.crg --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("\"iri_m_per_km\": null"));
    EXPECT_THAT(r.out, HasSubstr("spacing 4 m is coarser than the 0.3 m the IRI needs"));
}

TEST(RoadIriCli, AProfilometerFileShowsEveryChannelTextAndBinaryAlike) {
    const CliResult text = run_halftruck("road info " + kErd + " --channel Right --json");
    const CliResult binary = run_halftruck("road info " + kErdBin + " --channel Right --json");
    ASSERT_EQ(text.exit_code, 0) << text.err;
    ASSERT_EQ(binary.exit_code, 0) << binary.err;
    EXPECT_THAT(text.out, HasSubstr("\"iri_channel\": \"Right\""));
    EXPECT_THAT(binary.out, HasSubstr("\"data_file\": \"" + kData + "/erd/two_tracks_bin.bin\""));
    // The same road: printed with 5 decimals in mm as text, float32 as binary.
    EXPECT_NEAR(json_number(text.out, "iri_m_per_km") / json_number(binary.out, "iri_m_per_km"), 1.0, 1e-4);
    const CliResult plain = run_halftruck("road info " + kErd);
    EXPECT_THAT(plain.out, HasSubstr("  1 Left       (mm) "));
    EXPECT_THAT(plain.out, HasSubstr("  2 Right      (mm) "));
}

TEST(RoadIriCli, APlainTextExportIsARoadFileWithChannels) {
    const std::string txt = kData + "/profile_text/two_tracks_ft_in.txt";
    CliResult r = run_halftruck("road info " + txt + " --channel Right --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("\"format\": \"text export\""));
    EXPECT_THAT(r.out, HasSubstr("\"iri_channel\": \"Right\""));
    const std::string out = scratch_dir() + "/from_txt.csv";
    r = run_halftruck("road export " + txt + " --channel 2 --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(read_text(out), HasSubstr("\n0.1524,0.002794\n"));  // 0.5 ft, 0.11 in
}

TEST(RoadIriCli, SegmentsAsTableCsvJsonAndPlot) {
    const std::string dir = scratch_dir();
    const CliResult r = run_halftruck("road iri " + kErd + " --channel Left --segment-m 100 --out " + dir +
                                      "/iri.csv --plot " + dir + "/iri.svg");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("    from_m      to_m  iri_m_per_km\n"));
    const std::string csv = read_text(dir + "/iri.csv");
    EXPECT_THAT(csv, HasSubstr("from_m,to_m,iri_m_per_km\n0,100,"));
    EXPECT_THAT(csv, HasSubstr("\n300,400,"));
    EXPECT_THAT(read_text(dir + "/iri.svg"), HasSubstr("<svg"));
    const CliResult json = run_halftruck("road iri " + kErd + " --channel 1 --segment-m 100 --json");
    ASSERT_EQ(json.exit_code, 0) << json.err;
    EXPECT_THAT(json.out, HasSubstr("\"segments\": ["));
    // The bump at 200 m lies in the third segment: it is the roughest.
    std::istringstream rows(csv);
    std::string line;
    std::vector<double> iri;
    while (std::getline(rows, line))
        if (!line.empty() && line[0] != '#' && line[0] != 'f')
            iri.push_back(std::stod(line.substr(line.rfind(',') + 1)));
    ASSERT_EQ(iri.size(), 4u);
    EXPECT_GT(iri[2], iri[1]);
    EXPECT_GT(iri[2], iri[3]);
}

TEST(RoadIriCli, TheMapsLimitsSitBesideTheIriOfEachSegment) {
    const std::string dir = scratch_dir();
    // A map's segments as 'halftruck map --csv' writes them (from_m,to_m,limit_kmh,status).
    write_text(dir + "/map.csv",
               "from_m,to_m,limit_kmh,status\n0.000000,150.000000,150.0,above_range\n150.000000,230.000000,"
               "32.4,found\n230.000000,400.000000,61.0,found\n");
    const CliResult r = run_halftruck("road iri " + kErd + " --channel Left --segment-m 100 --limits " + dir +
                                      "/map.csv --out " + dir + "/both.csv --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string csv = read_text(dir + "/both.csv");
    EXPECT_THAT(csv, HasSubstr("from_m,to_m,iri_m_per_km,limit_kmh\n"));
    EXPECT_THAT(csv, HasSubstr(",150\n"));   // 0 to 100 m: the first segment only
    EXPECT_THAT(csv, HasSubstr(",32.4\n"));  // 100 to 200 m: the lowest of 150 and 32.4
    EXPECT_THAT(r.out, HasSubstr("\"limit_kmh\": 61"));
    write_text(dir + "/bad_map.csv", "from_m,to_m,limit_kmh\n0,10,fast\n");
    const CliResult bad =
        run_halftruck("road iri " + kErd + " --channel 1 --segment-m 100 --limits " + dir + "/bad_map.csv");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_THAT(bad.err, HasSubstr("bad_map.csv:2: limit_kmh 'fast' is not a number"));
}

TEST(RoadIriCli, BadInputStopsWithExitTwoAndOneLine) {
    const std::string road = scratch_dir() + "/iri_bad.csv";
    ASSERT_EQ(run_halftruck("road iso8608 --class A --length-m 50 --seed 2 --out " + road).exit_code, 0);
    const std::pair<std::string, std::string> cases[] = {
        {"road iri " + road, "road iri: --segment-m L is required"},
        {"road iri " + road + " --segment-m -5", "--segment-m -5: must be greater than zero"},
        {"road iri " + road + " --segment-m 10 --channel 1",
         "--channel applies to profilometer files (.erd, and .txt exports) only"},
        {"road iri " + kErd + " --segment-m 10", "pick one with --channel NAME|N"},
        {"road iri " + kErd + " --segment-m 10 --channel Middle",
         "--channel 'Middle' is none of its channels"},
        {"road iri " + road + " --segment-m 10 --plot " + scratch_dir() + "/x.gif", "x.gif"},
        {"road info " + road + " --channel 1",
         "--channel applies to profilometer files (.erd, and .txt exports) only"},
        {"simulate --road flat --channel 1 --speed-kmh 10", "need --road-file"},
    };
    for (const auto& [args, message] : cases) {
        const CliResult r = run_halftruck(args);
        EXPECT_EQ(r.exit_code, 2) << args;
        EXPECT_THAT(r.err, HasSubstr(message)) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
}

}  // namespace
}  // namespace halftruck::test
