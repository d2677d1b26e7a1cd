// `halftruck map` as an integrator runs it, on a short composed route (two
// obstacles between level road, 215 m: a map of it takes well under a second):
// each window's limit is `halftruck limit` on that window's stretch alone, the
// map's cells carry it, the output does not depend on the thread count, the
// image passes its own check and the C array holds its bytes, and bad input of
// each kind is one line and exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;

struct Window {
    double start_m, to_m, limit_kmh, apply_from_m, apply_to_m;
    bool level;
    std::string status;
};

// payload,window,start_m,to_m,level,status,limit_kmh,apply_from_m,apply_to_m,steps
std::vector<Window> read_windows(const std::string& path) {
    std::vector<Window> w;
    for (const auto& c : csv_rows(path))
        w.push_back({std::stod(c[2]), std::stod(c[3]), std::stod(c[6]), std::stod(c[7]), std::stod(c[8]),
                     c[4] == "1", c[5]});
    return w;
}

struct Segment {
    double from_m, to_m, limit_kmh;
    std::string status;
};

std::vector<Segment> read_segments(const std::string& path) {
    std::vector<Segment> s;
    for (const auto& c : csv_rows(path))
        s.push_back({std::stod(c[0]), std::stod(c[1]), std::stod(c[2]), c[3]});
    return s;
}

// The judged property: a window's limit is the spec's search on its stretch
// alone. Cutting the route CSV from the window's clean start to its end and
// running `halftruck limit` on it is what a user does to check; the map runs
// the same core search on the route table (0.1 mm counts), so the two differ
// by the quantisation and by the map rounding down to 0.1 km/h: 0.5 km/h is
// the tolerance. Each cell over a window's apply range then holds at
// most that limit, and over an obstacle exactly the lowest window's.
TEST(MapCli, WindowLimitsAreTheLimitOfEachStretchAlone) {
    const std::string dir = scratch_dir();
    const CliResult r =
        run_halftruck(map_of("--threads 2 --windows " + dir + "/w.csv --csv " + dir + "/seg.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<Window> windows = read_windows(dir + "/w.csv");
    const std::vector<Segment> segments = read_segments(dir + "/seg.csv");
    ASSERT_GE(windows.size(), 5u);
    int compared = 0;
    for (std::size_t k = 0; k < windows.size(); ++k) {
        const Window& w = windows[k];
        if (w.level) continue;
        const std::string cut = dir + "/window" + std::to_string(k) + ".csv";
        cut_profile(obstacle_route_csv(), w.start_m, w.to_m, cut);
        const CliResult alone = run_halftruck("limit --truck damped --road-file " + cut + " --json");
        ASSERT_EQ(alone.exit_code, 0) << alone.err;
        EXPECT_NEAR(json_number(alone.out, "limit_kmh"), w.limit_kmh, 0.5) << "window " << k;
        EXPECT_THAT(alone.out, HasSubstr("\"status\": \"" + w.status + "\"")) << "window " << k;
        ++compared;
        for (const Segment& s : segments)
            if (s.to_m > w.apply_from_m && s.from_m <= w.apply_to_m) {
                EXPECT_LE(s.limit_kmh, w.limit_kmh + 1e-9) << "window " << k << " at " << s.from_m;
            }
    }
    EXPECT_GE(compared, 2);  // both obstacles searched
    // Over each obstacle the map's limit is the lowest window's, to 0.1 km/h.
    for (double obstacle_m : {55.0, 157.0}) {
        double lowest = 1e9;
        for (const Window& w : windows)
            if (!w.level && w.apply_from_m <= obstacle_m && w.apply_to_m >= obstacle_m)
                lowest = std::min(lowest, w.limit_kmh);
        for (const Segment& s : segments)
            if (s.from_m <= obstacle_m && obstacle_m < s.to_m) {
                EXPECT_NEAR(s.limit_kmh, lowest, 0.1) << obstacle_m;
                EXPECT_EQ(s.status, "found") << obstacle_m;
            }
    }
    // Level road far from both obstacles says nothing. (The speed bump lies
    // off the 30 m window grid: a window whose clean start is a feature's very
    // onset counts as rough from its start, and the last such window's limit
    // then holds to the route's end; that is the window geometry's, not the map's.)
    EXPECT_EQ(segments.front().status, "above_range");
    EXPECT_EQ(segments.back().status, "above_range");
    EXPECT_DOUBLE_EQ(segments.front().limit_kmh, 150.0);
}

TEST(MapCli, OutputDoesNotDependOnTheThreadCount) {
    const std::string dir = scratch_dir();
    const std::string masses = " --masses-kg 7000,12000 --json";
    const CliResult one = run_halftruck(map_of("--threads 1 --image " + dir + "/t1.bin" + masses));
    const CliResult three = run_halftruck(map_of("--threads 3 --image " + dir + "/t3.bin" + masses));
    ASSERT_EQ(one.exit_code, 0) << one.err;
    ASSERT_EQ(three.exit_code, 0) << three.err;
    EXPECT_EQ(one.out, three.out);
    const std::string a = read_text(dir + "/t1.bin"), b = read_text(dir + "/t3.bin");
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b);
}

TEST(MapCli, JsonHasTheSegmentsAndPayloads) {
    const CliResult one = run_halftruck(map_of("--json"));
    ASSERT_EQ(one.exit_code, 0) << one.err;
    for (const char* key : {"\"route\":", "\"payloads\":", "\"segments\":", "\"from_m\":", "\"to_m\":",
                            "\"limit_kmh\":", "\"status\":", "\"route_checksum\":", "\"sprung_mass_kg\":"})
        EXPECT_THAT(one.out, HasSubstr(key));
    EXPECT_THAT(one.out, HasSubstr("\"status\": \"found\""));
    EXPECT_THAT(one.out, HasSubstr("\"status\": \"above_range\""));
    EXPECT_THAT(one.out, ::testing::Not(HasSubstr("limits_kmh")));  // one payload: one limit
    // Several payloads: the lowest, and one per payload in payload order.
    const CliResult several = run_halftruck(map_of("--json --masses-kg 7000,9000,12000"));
    ASSERT_EQ(several.exit_code, 0) << several.err;
    EXPECT_THAT(several.out, HasSubstr("\"limits_kmh\": [150, 150, 150]"));
    const auto at = several.out.find("\"sprung_mass_kg\": 7000");
    const auto later = several.out.find("\"sprung_mass_kg\": 9000");
    ASSERT_NE(at, std::string::npos);
    EXPECT_LT(at, later);
    EXPECT_LT(later, several.out.find("\"sprung_mass_kg\": 12000"));
}

TEST(MapCli, MorePayloadsTheSameMapsForEachAndTheLowestOverAll) {
    // Nothing in the physics orders the limits by mass (on the demo route the
    // heavier truck is faster on one rough stretch and slower on the other),
    // so this asserts what holds: each payload's limits are its own map's, and
    // a segment's limit_kmh is the lowest of them.
    const std::string dir = scratch_dir();
    ASSERT_EQ(run_halftruck(map_of("--masses-kg 9000 --csv " + dir + "/p9.csv")).exit_code, 0);
    ASSERT_EQ(run_halftruck(map_of("--masses-kg 7000,9000 --csv " + dir + "/p79.csv")).exit_code, 0);
    const auto alone = csv_rows(dir + "/p9.csv"), both = csv_rows(dir + "/p79.csv");
    // from_m,to_m,limit_kmh,status,limit_kmh_1,status_1,limit_kmh_2,status_2,metric,limit_db
    for (const auto& row : both) {
        const double x = std::stod(row[0]);
        ASSERT_EQ(row.size(), 10u);
        EXPECT_EQ(row[8], "rcl");
        EXPECT_EQ(row[9], "113");
        EXPECT_DOUBLE_EQ(std::stod(row[2]), std::min(std::stod(row[4]), std::stod(row[6])));
        for (const auto& a : alone)
            if (std::stod(a[0]) <= x && x < std::stod(a[1])) {
                EXPECT_EQ(a[2], row[6]) << x;
            }
    }
}

TEST(MapCli, ImageChecksAgainstItsRouteAndRefusesAnother) {
    const std::string dir = scratch_dir();
    const CliResult built =
        run_halftruck(map_of("--masses-kg 7000,12000 --image " + dir + "/img.bin --json"));
    ASSERT_EQ(built.exit_code, 0) << built.err;
    const CliResult ok =
        run_halftruck("map --check-image " + dir + "/img.bin --route-file " + obstacle_route_csv());
    ASSERT_EQ(ok.exit_code, 0) << ok.err;
    EXPECT_THAT(ok.out, HasSubstr("matches"));
    EXPECT_THAT(ok.out, HasSubstr("7000 kg"));
    EXPECT_THAT(ok.out, HasSubstr("12000 kg"));
    EXPECT_THAT(ok.out, HasSubstr("cells      44 of 5 m"));  // 215 m: 43 cells of 5 m and the end's

    // Another route of the same grid, 1 mm higher at 100 m: the checksum says so.
    std::istringstream in(read_text(obstacle_route_csv()));
    std::string line, other;
    int changed = 0;
    while (std::getline(in, line)) {
        if (!line.empty() && line[0] != '#' && line[0] != 'd' && std::stod(line) == 100.0) {
            line = line.substr(0, line.find(',')) + ",0.001";
            ++changed;
        }
        other += line + "\n";
    }
    ASSERT_EQ(changed, 1);
    const std::string other_csv = dir + "/other_route.csv";
    write_text(other_csv, other);
    const CliResult wrong = run_halftruck("map --check-image " + dir + "/img.bin --route-file " + other_csv);
    EXPECT_EQ(wrong.exit_code, 2);
    EXPECT_THAT(wrong.err, HasSubstr("built for another route"));
    EXPECT_EQ(std::count(wrong.err.begin(), wrong.err.end(), '\n'), 1);

    // A corrupt byte.
    std::string bytes = read_text(dir + "/img.bin");
    bytes[bytes.size() / 2] ^= 0x01;
    write_text(dir + "/corrupt.bin", bytes);
    const CliResult corrupt =
        run_halftruck("map --check-image " + dir + "/corrupt.bin --route-file " + obstacle_route_csv());
    EXPECT_EQ(corrupt.exit_code, 2);
    EXPECT_THAT(corrupt.err, HasSubstr("CRC-32 does not match"));
    EXPECT_THAT(corrupt.err, HasSubstr("corrupt.bin"));
    // Truncated, and not a map at all.
    write_text(dir + "/short.bin", read_text(dir + "/img.bin").substr(0, 70));
    EXPECT_THAT(
        run_halftruck("map --check-image " + dir + "/short.bin --route-file " + obstacle_route_csv()).err,
        HasSubstr("truncated"));
    EXPECT_THAT(
        run_halftruck("map --check-image " + obstacle_route_csv() + " --route-file " + obstacle_route_csv())
            .err,
        HasSubstr("not a comfort-limit map"));
}

TEST(MapCli, CArrayHoldsTheImage) {
    if (std::system("command -v cc >/dev/null 2>&1") != 0) GTEST_SKIP() << "no C compiler";
    const std::string dir = scratch_dir();
    const CliResult r = run_halftruck(
        map_of("--image " + dir + "/c.bin --c-array " + dir + "/map_data.c --c-name route_map"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    write_text(dir + "/dump.c",
               "#include <stddef.h>\n#include <stdint.h>\n#include <stdio.h>\n"
               "extern const uint8_t route_map[];\nextern const size_t route_map_size;\n"
               "int main(int argc, char** argv) {\n  FILE* f = fopen(argv[1], \"wb\");\n"
               "  if (!f || argc < 2) return 1;\n  fwrite(route_map, 1, route_map_size, f);\n"
               "  return fclose(f) != 0;\n}\n");
    const std::string build = "cc -std=c99 -Wall -Wextra -Werror -pedantic -o " + dir + "/dump " + dir +
                              "/dump.c " + dir + "/map_data.c && " + dir + "/dump " + dir + "/dumped.bin";
    ASSERT_EQ(std::system(build.c_str()), 0) << build;
    EXPECT_EQ(read_text(dir + "/dumped.bin"), read_text(dir + "/c.bin"));
    const CliResult bad = run_halftruck(map_of("--c-array " + dir + "/x.c --c-name 9lives"));
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_THAT(bad.err, HasSubstr("not a C identifier"));
}

// The integrator's flow (docs/map.md): the route table and its map as C
// arrays, linked into a program that opens the map against that route with the
// core's reader, as the firmware does. Any byte of either off: not ok.
TEST(MapCli, RouteCArrayIsTheRouteTheMapOpensAgainst) {
    if (std::system("command -v c++ >/dev/null 2>&1") != 0 ||
        std::system("command -v cc >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "no C and C++ compilers";
    const std::string dir = scratch_dir();
    const CliResult r =
        run_halftruck(map_of("--c-array " + dir + "/map_data.c --c-name route_map --route-c-array " + dir +
                             "/route_data.c --route-c-name route"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("wrote " + dir + "/route_data.c"));
    write_text(
        dir + "/open.cpp",
        "#include <cstdio>\n#include \"halftruck/limit/comfort_limit_map.hpp\"\n"
        "extern \"C\" {\nextern const uint8_t route_map[];\nextern const size_t route_map_size;\n"
        "extern const int16_t route_counts[];\nextern const size_t route_count;\n"
        "extern const double route_spacing_m, route_quantum_m, route_base_elevation_m, route_begin_m;\n}\n"
        "int main() {\n  halftruck::CompactRoute r;\n  r.counts = route_counts;\n  r.count = route_count;\n"
        "  r.spacing_m = route_spacing_m;\n  r.quantum_m = route_quantum_m;\n"
        "  r.base_elevation_m = route_base_elevation_m;\n  r.begin_m = route_begin_m;\n"
        "  halftruck::ComfortLimitMap map;\n"
        "  const auto s = map.open(route_map, route_map_size, r);\n"
        "  std::printf(\"%d %zu\\n\", static_cast<int>(s), route_count);\n"
        "  return s == halftruck::MapStatus::ok ? 0 : 1;\n}\n");
    const std::string build =
        "cc -std=c99 -Wall -Wextra -Werror -pedantic -c -o " + dir + "/route_data.o " + dir +
        "/route_data.c && cc -std=c99 -c -o " + dir + "/map_data.o " + dir +
        "/map_data.c && c++ -std=c++17 -Wall -Wextra -Werror -I" HALFTRUCK_SOURCE_DIR "/core/include -o " +
        dir + "/open " + dir + "/open.cpp " + dir + "/route_data.o " + dir + "/map_data.o";
    ASSERT_EQ(std::system(build.c_str()), 0) << build;
    EXPECT_EQ(std::system((dir + "/open").c_str()), 0) << "the map does not open against its own route table";
    // One count changed: the route checksum no longer matches.
    std::string route_c = read_text(dir + "/route_data.c");
    const auto at = route_c.find("_counts[] = {\n    ");
    ASSERT_NE(at, std::string::npos);
    route_c.insert(at + 19, "1 + ");
    write_text(dir + "/route_data.c", route_c);
    ASSERT_EQ(std::system(build.c_str()), 0) << build;
    EXPECT_NE(std::system((dir + "/open").c_str()), 0) << "a map opened against another route";
    const CliResult bad = run_halftruck(map_of("--route-c-array " + dir + "/x.c --route-c-name a-b"));
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_THAT(bad.err, HasSubstr("--route-c-name 'a-b': not a C identifier"));
}

TEST(MapCli, PlotWithAHostileFileName) {
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
    const std::string dir = scratch_dir();
    // A quote, a newline and a gnuplot command in the name: only a name. Were
    // it run, it would create `pwned-by-map-plot` in the tool's working
    // directory (the source tree: no slash can be in a file's name).
    const std::string stray = std::string(HALFTRUCK_SOURCE_DIR) + "/pwned-by-map-plot";
    const std::string name = dir + "/plot'\nsystem 'touch pwned-by-map-plot'\n.png";
    const CliResult r = run_halftruck(map_of("--plot " + shell_word(name)));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(read_text(name).empty());
    const bool ran = std::system(("test -e " + shell_word(stray)).c_str()) == 0;
    std::remove(stray.c_str());
    EXPECT_FALSE(ran) << "the file name ran as a gnuplot command";
}

TEST(MapCli, ManifestMapsEveryRoute) {
    const std::string dir = scratch_dir() + "/fleet";
    std::system(("mkdir -p " + dir + "/routes").c_str());
    write_text(dir + "/routes/a.csv", read_text(obstacle_route_csv()));
    write_text(dir + "/routes/b.csv", "distance_m,elevation_m\n0,0\n50,0\n");
    write_text(dir + "/heavy.params", "sprung_mass_kg = 9000\n");
    write_text(dir + "/fleet.csv", "route,params\nroutes/a.csv,heavy.params\nroutes/b.csv,\n");
    const CliResult r =
        run_halftruck("map --manifest " + dir + "/fleet.csv --out " + dir + "/out --truck damped");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(read_text(dir + "/out/a.json"), HasSubstr("\"sprung_mass_kg\": 9000"));
    EXPECT_THAT(read_text(dir + "/out/b.json"), HasSubstr("\"sprung_mass_kg\": 7000"));
    EXPECT_EQ(run_halftruck("map --check-image " + dir + "/out/a.bin --route-file " + dir + "/routes/a.csv")
                  .exit_code,
              0);
    EXPECT_EQ(run_halftruck("map --check-image " + dir + "/out/b.bin --route-file " + dir + "/routes/b.csv")
                  .exit_code,
              0);
}

TEST(MapCli, BadManifestsNameFileAndLine) {
    const std::string dir = scratch_dir() + "/badfleet";
    std::system(("mkdir -p " + dir + "/x").c_str());
    write_text(dir + "/a.csv", "distance_m,elevation_m\n0,0\n50,0\n");
    write_text(dir + "/x/a.csv", "distance_m,elevation_m\n0,0\n50,0\n");
    const auto refused = [&](const std::string& manifest, const std::string& says) {
        write_text(dir + "/m.csv", manifest);
        const CliResult r = run_halftruck("map --manifest " + dir + "/m.csv --out " + dir + "/out");
        EXPECT_EQ(r.exit_code, 2) << manifest;
        EXPECT_THAT(r.err, HasSubstr("m.csv")) << manifest;
        EXPECT_THAT(r.err, HasSubstr(says)) << manifest;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    };
    refused("params\nfoo.params\n", "line 1");                    // no route column
    refused("route,params\na.csv,\nmissing.csv,\n", "line 3");    // missing route file
    refused("route,params\na.csv,none.params\n", "none.params");  // missing params file
    refused("route,params\na.csv,\nx/a.csv,\n", "same name");     // two routes, one stem
    refused("route,params\na.csv\n", "line 2");                   // a cell short
    refused("", "empty manifest");
    EXPECT_THAT(run_halftruck("map --manifest " + dir + "/m.csv").err, HasSubstr("--out DIR"));
}

TEST(MapCli, BadInputIsOneLineAndExit2) {
    const std::string dir = scratch_dir();
    const auto refused = [&](const std::string& args, const std::string& says) {
        const CliResult r = run_halftruck(args);
        EXPECT_EQ(r.exit_code, 2) << args;
        EXPECT_THAT(r.err, HasSubstr(says)) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    };
    refused(map_of("--masses-kg 9000,7000"), "payloads out of order");
    refused(map_of("--masses-kg 7000,7000"), "payloads out of order");
    refused(map_of("--masses-kg 7000,heavy"), "'heavy' is not a mass");
    write_text(dir + "/light.params", "sprung_mass_kg = 8000\n");
    write_text(dir + "/lighter.params", "sprung_mass_kg = 6000\n");
    refused(map_of("--params " + dir + "/light.params --params " + dir + "/lighter.params"),
            "payloads out of order");
    write_text(dir + "/broken.csv", "distance_m,elevation_m\n0,0\n1,high\n");
    refused("map --route-file " + dir + "/broken.csv", "broken.csv:3");
    refused("map --route-file " + dir + "/nowhere.csv", "nowhere.csv");
    refused("map", "--route-file ROUTE is required");
    refused(map_of("--threads 0"), "--threads");
    refused(map_of("--cell-m 0"), "--cell-m");
    refused("map --check-image " + dir + "/none.bin --route-file " + obstacle_route_csv(), "none.bin");
    refused("map --check-image " + dir + "/none.bin", "needs --route-file");
}

}  // namespace
}  // namespace halftruck::test
