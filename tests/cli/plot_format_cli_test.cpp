// `--plot FILE`: the format follows the name. `sweep`, `replay` and `map` draw
// an SVG for a .svg name (gnuplot's svg terminal) and a PNG for .png; any other
// name is one line and exit 2 before any work (issue 18: p.svg held a PNG).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;

bool is_png(const std::string& bytes) {
    return bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

bool is_svg(const std::string& bytes) {
    return bytes.rfind("<?xml", 0) == 0 && bytes.find("<svg") != std::string::npos &&
           bytes.find("</svg>") != std::string::npos && !is_png(bytes);
}

struct Command {
    const char* name;
    std::string args;  // without --plot
};

// One of each command that plots, on small inputs.
std::vector<Command> commands(const std::string& dir) {
    std::string route = "distance_m,elevation_m\n";
    for (int i = 0; i <= 2400; ++i)
        route += std::to_string(0.05 * i) + (i >= 800 && i < 810 ? ",0.02\n" : ",0\n");
    write_text(dir + "/route.csv", route);
    std::string drive = "time_s,speed_kmh\n";
    for (int i = 0; i <= 8; ++i) drive += std::to_string(i) + ",30\n";
    write_text(dir + "/drive.csv", drive);
    return {
        {"sweep",
         "sweep --truck damped --road half-sine:height=0.06,length=10 --from-kmh 20 --to-kmh 30 "
         "--step-kmh 10 --duration 1"},
        {"replay", "replay --truck damped --road-file " + dir + "/route.csv --drive " + dir + "/drive.csv"},
        {"map", "map --truck damped --route-file " + dir + "/route.csv --threads 1"},
    };
}

TEST(PlotFormat, AnSvgNameGetsAnSvgAndAPngNameAPng) {
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
    const std::string dir = scratch_dir() + "/plot_format";
    std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
    for (const Command& c : commands(dir)) {
        SCOPED_TRACE(c.name);
        const std::string svg = dir + "/" + c.name + ".svg", png = dir + "/" + c.name + ".PNG";
        const CliResult a = run_halftruck(c.args + " --plot " + svg);
        ASSERT_EQ(a.exit_code, 0) << a.err;
        EXPECT_TRUE(is_svg(read_text(svg))) << svg << " is not an SVG: " << read_text(svg).substr(0, 16);
        const CliResult b = run_halftruck(c.args + " --plot " + png);
        ASSERT_EQ(b.exit_code, 0) << b.err;
        EXPECT_TRUE(is_png(read_text(png))) << png << " is not a PNG";
    }
}

TEST(PlotFormat, AnyOtherNameIsRefusedBeforeTheRun) {
    const std::string dir = scratch_dir() + "/plot_format_refused";
    std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
    for (const Command& c : commands(dir)) {
        for (const char* name : {"/plot.pdf", "/plot", "/plot.png.txt"}) {
            SCOPED_TRACE(std::string(c.name) + " " + name);
            const CliResult r = run_halftruck(c.args + " --json --plot " + dir + name);
            EXPECT_EQ(r.exit_code, 2);
            EXPECT_TRUE(r.out.empty()) << r.out;
            EXPECT_THAT(r.err, HasSubstr(dir + name + "': the name must end in .png or .svg"));
            EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
        }
    }
}

}  // namespace
}  // namespace halftruck::test
