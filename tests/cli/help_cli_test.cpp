// Every command's --help: exit 0, and every page of docs/ it points to exists
// and says what the help sends the reader there for (issue 18: `road compose
// --help` sent the reader to docs/monitor.md for the spec format that
// docs/replay.md describes).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;

TEST(HelpCli, EveryPageAHelpNamesExists) {
    for (const char* command : {"simulate", "sweep", "limit", "paper", "parity", "replay", "map", "road info",
                                "road iso8608", "road export", "road compose"}) {
        SCOPED_TRACE(command);
        const CliResult r = run_halftruck(std::string(command) + " --help");
        EXPECT_EQ(r.exit_code, 0) << r.err;
        // Every docs/NAME.md the help names.
        for (auto at = r.out.find("docs/"); at != std::string::npos; at = r.out.find("docs/", at + 1)) {
            auto end = at + 5;
            while (end < r.out.size() &&
                   (std::islower(static_cast<unsigned char>(r.out[end])) || r.out[end] == '-'))
                ++end;
            if (r.out.compare(end, 3, ".md") != 0) continue;
            const std::string page = r.out.substr(at, end + 3 - at);
            EXPECT_FALSE(read_text(std::string(HALFTRUCK_SOURCE_DIR) + "/" + page).empty())
                << page << " does not exist";
        }
    }
}

TEST(HelpCli, RoadComposePointsToThePageOfTheSpecFormat) {
    const CliResult r = run_halftruck("road compose --help");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("(see docs/replay.md)"));
    const std::string page = read_text(std::string(HALFTRUCK_SOURCE_DIR) + "/docs/replay.md");
    EXPECT_THAT(page, HasSubstr("## Building routes: `halftruck road compose`"));
    for (const char* segment :
         {"    flat 100", "    bump 0.08 3.5", "    trapezoid 0.1 4 0.5", "    pothole 0.05",
          "    iso8608 B 300 7", "    file ../roads/belgian_block_track.csv"})
        EXPECT_THAT(page, HasSubstr(segment)) << "the format of every segment the help lists";
}

}  // namespace
}  // namespace halftruck::test
