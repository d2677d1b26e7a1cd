// `halftruck sweep --threads N` as a user runs it: the JSON and the CSV are
// the same bytes on 1, 2 and 3 threads in every scalar and by either metric,
// and a --threads that is not a whole 1 to 1024 is refused on one line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;

struct ThreadedSweep {
    CliResult result;
    std::string csv;
};

ThreadedSweep sweep_on_threads(const std::string& extra, unsigned threads) {
    const std::string csv = scratch_dir() + "/sweep_threads_" + std::to_string(threads) + ".csv";
    ThreadedSweep s;
    s.result =
        run_halftruck("sweep " + std::string(kDampedHump) + " --from-kmh 20 --to-kmh 40 --step-kmh 5 " +
                      extra + " --json --threads " + std::to_string(threads) + " --out " + csv);
    s.csv = read_text(csv);
    return s;
}

TEST(SweepThreadsCli, OutputDoesNotDependOnTheThreadCount) {
    for (const char* extra : {"--scalar double", "--scalar float", "--scalar fixed", "--metric iso2631"}) {
        SCOPED_TRACE(extra);
        const ThreadedSweep one = sweep_on_threads(extra, 1);
        ASSERT_EQ(one.result.exit_code, 0) << one.result.err;
        EXPECT_THAT(one.csv, HasSubstr("\n40,"));  // the last speed's row: the sweep ran whole
        EXPECT_THAT(one.result.out, HasSubstr("\"speed_kmh\": 40"));
        for (unsigned threads : {2u, 3u}) {
            SCOPED_TRACE(std::to_string(threads) + " threads");
            const ThreadedSweep more = sweep_on_threads(extra, threads);
            ASSERT_EQ(more.result.exit_code, 0) << more.result.err;
            EXPECT_EQ(more.result.out, one.result.out);
            EXPECT_EQ(more.csv, one.csv);
            EXPECT_EQ(more.result.err, "");
        }
    }
}

TEST(SweepThreadsCli, ThreadsMustBeAWhole1To1024) {
    for (const char* bad : {"0", "1.5", "-1", "2000", "x"}) {
        SCOPED_TRACE(bad);
        const CliResult r = run_halftruck("sweep " + std::string(kDampedHump) +
                                          " --from-kmh 20 --to-kmh 30 --step-kmh 5 --threads " + bad);
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_THAT(r.err, HasSubstr("--threads"));
        EXPECT_THAT(r.err, HasSubstr(bad));
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
        EXPECT_EQ(r.out, "");
    }
}

}  // namespace
}  // namespace halftruck::test
