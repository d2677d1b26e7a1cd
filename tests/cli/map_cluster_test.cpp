// scripts/map-cluster, the fleet's maps on a Dask cluster, run as a user runs
// it on a LocalCluster of 2 workers: the same bytes as `halftruck map
// --manifest`, also with a worker killed mid-run (no route lost, none written
// twice), a refused route named while the rest are written, a bad manifest
// refused in one line. Small routes: a few seconds of map work in all.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;

// A 120 m route with one hump of `height_m`: four windows, one of them searched.
std::string hump_route_csv(double height_m) {
    std::string csv = "distance_m,elevation_m\n";
    for (int k = 0; k <= 2400; ++k) {
        const double x = 0.05 * k;
        const double z = x >= 60.0 && x <= 68.0 ? height_m * std::sin(M_PI * (x - 60.0) / 8.0) : 0.0;
        char line[64];
        std::snprintf(line, sizeof line, "%.2f,%.6f\n", x, z);
        csv += line;
    }
    return csv;
}

// A manifest of `routes` routes of different humps under dir/routes, the first with a parameter file.
std::string write_fleet(const std::string& dir, int routes) {
    std::system(("rm -rf " + dir + " && mkdir -p " + dir + "/routes").c_str());
    write_text(dir + "/heavy.params", "sprung_mass_kg = 9000\n");
    std::string manifest = "route,params\n";
    for (int i = 1; i <= routes; ++i) {
        write_text(dir + "/routes/r" + std::to_string(i) + ".csv", hump_route_csv(0.03 + 0.005 * i));
        manifest += "routes/r" + std::to_string(i) + ".csv," + (i == 1 ? "heavy.params" : "") + "\n";
    }
    write_text(dir + "/fleet.csv", manifest);
    return dir + "/fleet.csv";
}

CliResult map_cluster(const std::string& args) {
    return run_in_source_dir(std::string("scripts/map-cluster --halftruck ") + HALFTRUCK_BIN + " " + args);
}

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

TEST(MapCluster, WritesTheManifestsBytesOnTwoWorkersOneKilledMidRun) {
    const std::string dir = scratch_dir() + "/cluster_fleet";
    const int routes = 8;
    const std::string manifest = write_fleet(dir, routes);
    const CliResult one =
        run_halftruck("map --manifest " + manifest + " --out " + dir + "/one --truck damped");
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const CliResult cluster =
        map_cluster("--manifest " + manifest + " --out " + dir +
                    "/cluster --truck damped --local-workers 2 --kill-a-worker-after 1");
    ASSERT_EQ(cluster.exit_code, 0) << cluster.err;
    EXPECT_THAT(cluster.err, HasSubstr("killed worker tcp://"));  // a worker did die with work in hand
    EXPECT_THAT(cluster.out, HasSubstr(std::to_string(routes) + " routes written, 0 refused"));
    for (int i = 1; i <= routes; ++i) {
        const std::string stem = "r" + std::to_string(i);
        EXPECT_EQ(count_of(cluster.out, "/" + stem + ".csv -> "), 1u) << stem << " written once";
        for (const char* ending : {".json", ".bin"}) {
            const std::string expected = read_text(dir + "/one/" + stem + ending);
            ASSERT_FALSE(expected.empty()) << stem << ending;
            EXPECT_EQ(read_text(dir + "/cluster/" + stem + ending), expected) << stem << ending;
        }
    }
    EXPECT_EQ(run_in_source_dir("ls " + dir + "/cluster | grep -c part").out, "0\n");  // no half-written file
}

// A fleet mapped by two measures in one run (the manifest's metric and
// limit_mps2 columns, over --metric and --limit-mps2): the same bytes as
// `halftruck map --manifest` writes, each route's JSON naming its own.
TEST(MapCluster, AMixedMetricManifestGivesTheManifestsBytes) {
    const std::string dir = scratch_dir() + "/cluster_mixed";
    std::system(("rm -rf " + dir + " && mkdir -p " + dir + "/routes").c_str());
    std::string manifest = "route,metric,limit_mps2\n";
    const char* rows[] = {"iso2631,0.4", "rcl,", ","};
    for (int i = 1; i <= 3; ++i) {
        write_text(dir + "/routes/m" + std::to_string(i) + ".csv", hump_route_csv(0.03 + 0.005 * i));
        manifest += "routes/m" + std::to_string(i) + ".csv," + rows[i - 1] + "\n";
    }
    write_text(dir + "/fleet.csv", manifest);
    const std::string options = " --truck damped --metric iso2631 --limit-mps2 0.3";
    const CliResult one =
        run_halftruck("map --manifest " + dir + "/fleet.csv --out " + dir + "/one" + options);
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const CliResult cluster =
        map_cluster("--manifest " + dir + "/fleet.csv --out " + dir + "/cluster --local-workers 2" + options);
    ASSERT_EQ(cluster.exit_code, 0) << cluster.err;
    for (int i = 1; i <= 3; ++i) {
        const std::string stem = "m" + std::to_string(i);
        for (const char* ending : {".json", ".bin"}) {
            const std::string expected = read_text(dir + "/one/" + stem + ending);
            ASSERT_FALSE(expected.empty()) << stem << ending;
            EXPECT_EQ(read_text(dir + "/cluster/" + stem + ending), expected) << stem << ending;
        }
    }
    EXPECT_THAT(read_text(dir + "/one/m1.json"), HasSubstr("\"limit_mps2\": 0.4"));
    EXPECT_THAT(read_text(dir + "/one/m2.json"), HasSubstr("\"metric\": \"rcl\""));
    EXPECT_THAT(read_text(dir + "/one/m3.json"), HasSubstr("\"limit_mps2\": 0.3"));
    write_text(dir + "/bad.csv", "route,metric\nroutes/m1.csv,wk\n");
    const CliResult bad =
        map_cluster("--manifest " + dir + "/bad.csv --out " + dir + "/bad --local-workers 2");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_THAT(bad.err, HasSubstr("line 2: metric 'wk'"));
}

TEST(MapCluster, ARefusedRouteIsNamedAndTheOthersAreWritten) {
    const std::string dir = scratch_dir() + "/cluster_refused";
    write_fleet(dir, 2);
    write_text(dir + "/routes/broken.csv", "distance_m,elevation_m\n0,0\n1,oops\n");
    write_text(dir + "/fleet.csv",
               "route,params\nroutes/r1.csv,\nroutes/broken.csv,\nroutes/r2.csv,none.params\n");
    const CliResult r =
        map_cluster("--manifest " + dir + "/fleet.csv --out " + dir + "/out --local-workers 2");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr("routes/broken.csv: refused: "));
    EXPECT_THAT(r.err, HasSubstr("broken.csv:3, column 2"));  // halftruck's own message: where in the file
    EXPECT_THAT(r.err, HasSubstr("routes/r2.csv: refused: "));
    EXPECT_THAT(r.err, HasSubstr("none.params"));
    EXPECT_THAT(r.out, HasSubstr("1 routes written, 2 refused"));
    EXPECT_FALSE(read_text(dir + "/out/r1.bin").empty());
}

TEST(MapCluster, ABadManifestOrOptionIsOneLineAndExit2) {
    const std::string dir = scratch_dir() + "/cluster_bad";
    std::system(("mkdir -p " + dir).c_str());
    write_text(dir + "/m.csv", "params\nfoo.params\n");
    CliResult r = map_cluster("--manifest " + dir + "/m.csv --out " + dir + "/out --local-workers 2");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("m.csv' line 1"));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    r = map_cluster("--manifest " + dir + "/m.csv --out " + dir + "/out --local-workers 0");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("--local-workers 0"));
}

}  // namespace
}  // namespace halftruck::test
