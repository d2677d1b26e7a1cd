// The same shape as a --road spec and as a `road compose` route gives the same
// road under the wheels: simulate's road_front_m and road_rear_m, row by row.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

struct Wheels {
    std::vector<double> x, front, rear;
};

Wheels wheels_of(const std::string& csv) {
    std::istringstream in(csv);
    std::string line, cell;
    std::getline(in, line);
    std::istringstream header(line);
    int ix = -1, ifront = -1, irear = -1;
    for (int i = 0; std::getline(header, cell, ','); ++i) {
        if (cell == "x_m") ix = i;
        if (cell == "road_front_m") ifront = i;
        if (cell == "road_rear_m") irear = i;
    }
    Wheels w;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        for (int i = 0; std::getline(row, cell, ','); ++i) {
            if (i == ix) w.x.push_back(std::stod(cell));
            if (i == ifront) w.front.push_back(std::stod(cell));
            if (i == irear) w.rear.push_back(std::stod(cell));
        }
    }
    return w;
}

struct Shape {
    std::string spec;     // as --road
    std::string segment;  // as a road compose line, after flat 10
    double tolerance_m;   // how far linear interpolation between samples may be off
};

TEST(ComposeSpecEquivalence, SameShapeSameRoadUnderTheWheels) {
    const std::string dir = scratch_dir() + "/compose_equivalence";
    std::system(("mkdir -p " + dir).c_str());
    // A trapezoid whose corners fall on samples is drawn exactly; a half-sine
    // of n spacings is off by at most h (pi / n)^2 / 8 between samples
    // (0.08 m over 70 spacings: 2.0e-5 m).
    const double pi = std::acos(-1.0);
    const std::vector<Shape> shapes = {
        {"trapezoid:height=0.1,length=4,ramp=0.5,start=10", "trapezoid 0.1 4 0.5", 1e-9},
        {"trapezoid:height=-0.05,length=1.2,ramp=0.3,start=10", "pothole 0.05 1.2 0.3", 1e-9},
        {"half-sine:height=0.08,length=3.5,start=10", "bump 0.08 3.5",
         0.08 * std::pow(pi / 70.0, 2) / 8.0 + 1e-12},
    };
    int k = 0;
    for (const Shape& s : shapes) {
        const std::string base = dir + "/shape" + std::to_string(k++);
        write_text(base + ".spec", "spacing 0.05\nflat 10\n" + s.segment + "\nflat 30\n");
        ASSERT_EQ(run_halftruck("road compose " + base + ".spec --out " + base + ".csv").exit_code, 0);
        const std::string run = " --speed-kmh 30 --duration 3 --out ";
        const CliResult a =
            run_halftruck("simulate --road-file " + base + ".csv" + run + base + "_route.csv");
        const CliResult b = run_halftruck("simulate --road " + s.spec + run + base + "_spec.csv");
        ASSERT_EQ(a.exit_code, 0) << a.err;
        ASSERT_EQ(b.exit_code, 0) << b.err;
        const Wheels route = wheels_of(read_text(base + "_route.csv"));
        const Wheels spec = wheels_of(read_text(base + "_spec.csv"));
        ASSERT_EQ(route.x.size(), spec.x.size()) << s.segment;
        ASSERT_GT(route.x.size(), 2000u);
        double worst = 0.0, tallest = 0.0;
        for (std::size_t i = 0; i < route.x.size(); ++i) {
            ASSERT_DOUBLE_EQ(route.x[i], spec.x[i]) << s.segment << " row " << i;
            worst = std::max(
                {worst, std::fabs(route.front[i] - spec.front[i]), std::fabs(route.rear[i] - spec.rear[i])});
            tallest = std::max(tallest, std::fabs(spec.rear[i]));
        }
        EXPECT_LE(worst, s.tolerance_m) << s.segment;
        EXPECT_GT(tallest, 0.04) << s.segment << ": the rear wheel must have crossed the shape";
    }
}

}  // namespace
}  // namespace halftruck::test
