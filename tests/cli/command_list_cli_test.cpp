// The tool's commands, listed alike by --help and by the error an unknown
// command gets (the error once left out `parity`).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;

// The command names of --help's "commands:" list.
std::vector<std::string> help_commands() {
    const CliResult help = run_halftruck("--help");
    EXPECT_EQ(help.exit_code, 0);
    std::vector<std::string> names;
    std::istringstream lines(help.out.substr(help.out.find("commands:\n") + 10));
    std::string line;
    while (std::getline(lines, line) && line.rfind("  ", 0) == 0)
        names.push_back(line.substr(2, line.find(' ', 2) - 2));
    return names;
}

TEST(CommandList, AnUnknownCommandListsEveryCommandTheHelpDoes) {
    const std::vector<std::string> names = help_commands();
    ASSERT_GE(names.size(), 8u);
    const CliResult r = run_halftruck("frobnicate");
    EXPECT_EQ(r.exit_code, 2);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    EXPECT_THAT(r.err, HasSubstr("(commands: " + list + ";")) << r.err;
    EXPECT_THAT(r.err, HasSubstr("parity"));
}

TEST(CommandList, EveryListedCommandRunsItsHelp) {
    for (const std::string& n : help_commands()) {
        const CliResult r = run_halftruck(n + " --help");
        EXPECT_EQ(r.exit_code, 0) << n << ": " << r.err;
        EXPECT_THAT(r.out, HasSubstr("usage: halftruck " + n)) << n;
    }
}

}  // namespace
}  // namespace halftruck::test
