// Output is whole or absent (issue 16). A standard output that cannot be
// written is an error (exit 2, one line), as a file is. Files are written under
// a temporary name and renamed when complete, so a run that fails (a write
// beyond the file-size limit) or is interrupted (Ctrl-C: the tool dies of
// SIGINT, exit 130 as a shell reports it) leaves nothing under the final name,
// and no temporary: the old file, if there was one, stays as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

using ::testing::HasSubstr;

struct ShellResult {
    int exit_code = -1;
    std::string err;
};

// `script` run by sh in the source folder, with `$H` the tool; stderr captured.
ShellResult shell(const std::string& script) {
    static int counter = 0;
    const std::string err = scratch_dir() + "/whole" + std::to_string(++counter) + ".err";
    const std::string command = std::string("cd ") + HALFTRUCK_SOURCE_DIR + " && H=" + HALFTRUCK_BIN +
                                " sh -c '" + script + "' 2>" + err;
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), read_text(err)};
}

// The names in a directory (a temporary left behind would show here).
std::vector<std::string> names_in(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(WholeOutput, AStandardOutputThatCannotBeWrittenIsAnError) {
    if (!path_exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
    for (const std::string command : {
             "simulate --truck damped --road half-sine:height=0.06,length=10 --speed-kmh 30",
             "simulate --truck damped --road half-sine:height=0.06,length=10 --speed-kmh 30 --json",
             "sweep --truck damped --road flat --from-kmh 10 --to-kmh 30 --step-kmh 10",
             "limit --truck damped --road half-sine:height=0.06,length=10 --json",
             "road info data/roads/belgian_block_track.csv",
             "--help",
         }) {
        SCOPED_TRACE(command);
        const ShellResult r = shell("$H " + command + " >/dev/full");
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_EQ(r.err, "halftruck: error: cannot write the standard output: No space left on device\n");
    }
    // The control: the same commands with somewhere to write succeed.
    EXPECT_EQ(shell("$H road info data/roads/belgian_block_track.csv >/dev/null").exit_code, 0);
}

TEST(WholeOutput, AFailedWriteLeavesNoFileAndKeepsTheOldOne) {
    // A file-size limit of 64 KiB (ulimit -f counts 1024-byte blocks), with
    // SIGXFSZ ignored: the write past it fails with EFBIG, as a full disk's does.
    const std::string dir = fresh_dir("failed_write");
    const std::string limit = "ulimit -f 64; trap \"\" XFSZ; ";
    const ShellResult r = shell(limit + "$H simulate --road flat --speed-kmh 30 --duration 2 --out " + dir +
                                "/run.csv >/dev/null");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("halftruck: error: writing '" + dir + "/run.csv' failed: File too large"));
    EXPECT_EQ(names_in(dir), std::vector<std::string>{});  // neither the file nor a temporary
    // An older run's file stays whole.
    write_text(dir + "/run.csv", "the old run\n");
    EXPECT_EQ(shell(limit + "$H simulate --road flat --speed-kmh 30 --duration 2 --out " + dir +
                    "/run.csv >/dev/null")
                  .exit_code,
              2);
    EXPECT_EQ(read_text(dir + "/run.csv"), "the old run\n");
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"run.csv"});
    // The control: under the limit the same run writes its file.
    EXPECT_EQ(shell(limit + "$H simulate --road flat --speed-kmh 30 --duration 0.1 --out " + dir +
                    "/run.csv >/dev/null")
                  .exit_code,
              0);
    EXPECT_THAT(read_text(dir + "/run.csv"), HasSubstr("t_s,"));
}

TEST(WholeOutput, AFlashImageCutShortIsNeverWritten) {
    // A 3 km level route: a map image of 1 278 bytes, over a limit of 1 KiB.
    const std::string dir = fresh_dir("image");
    write_text(dir + "/route.spec", "flat 3000\n");
    ASSERT_EQ(
        shell("$H road compose " + dir + "/route.spec --out " + dir + "/route.csv >/dev/null").exit_code, 0);
    // The plot, checked before the search and drawn after the image, is not
    // there either (its check once left an empty file under its name).
    const std::string map = "$H map --route-file " + dir + "/route.csv --truck damped --image " + dir +
                            "/map.bin --plot " + dir + "/map.png";
    const ShellResult r = shell("ulimit -f 1; trap \"\" XFSZ; " + map + " >/dev/null");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("writing '" + dir + "/map.bin' failed: File too large"));
    EXPECT_FALSE(path_exists(dir + "/map.bin"));
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"route.csv", "route.spec"}));
    ASSERT_EQ(shell(map + " >/dev/null").exit_code, 0);  // the control
    EXPECT_GT(std::filesystem::file_size(dir + "/map.bin"), 1024u);
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"map.bin", "map.png", "route.csv", "route.spec"}));
}

TEST(WholeOutput, ABadPathFailsBeforeTheRunAndLeavesNothing) {
    const std::string dir = fresh_dir("bad_path");
    std::filesystem::create_directories(dir + "/a_directory");
    const CliResult r = run_halftruck("simulate --road flat --speed-kmh 30 --out " + dir + "/a_directory");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "halftruck: error: cannot create '" + dir + "/a_directory': Is a directory\n");
    EXPECT_EQ(r.out, "");
    write_text(dir + "/read_only.csv", "kept\n");
    ::chmod((dir + "/read_only.csv").c_str(), 0444);
    if (::geteuid() != 0) {  // root may write anything: access() says yes
        const CliResult ro =
            run_halftruck("simulate --road flat --speed-kmh 30 --out " + dir + "/read_only.csv");
        EXPECT_EQ(ro.exit_code, 2);
        EXPECT_THAT(ro.err, HasSubstr("Permission denied"));
    }
    EXPECT_EQ(read_text(dir + "/read_only.csv"), "kept\n");
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a_directory", "read_only.csv"}));
}

TEST(WholeOutput, ADeviceIsWrittenDirectly) {
    // /dev/null is no file to keep whole: written to, never replaced.
    const CliResult r = run_halftruck("simulate --road flat --speed-kmh 30 --duration 0.1 --out /dev/null");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    struct stat st {};
    ASSERT_EQ(::stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
}

// Runs the tool in the background, waits until its output's temporary holds
// data, sends `signal_number`, and returns the wait status.
int interrupted_run(const std::string& dir, int signal_number) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const std::string out = dir + "/run.csv";
        ::freopen("/dev/null", "w", stdout);
        ::execl(HALFTRUCK_BIN, HALFTRUCK_BIN, "simulate", "--road", "flat", "--speed-kmh", "30", "--duration",
                "100000", "--out", out.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    bool writing = false;
    while (!writing && std::chrono::steady_clock::now() < deadline) {
        for (const std::string& name : names_in(dir))
            if (name.rfind(".run.csv.partial-", 0) == 0 &&
                std::filesystem::file_size(dir + "/" + name) > 100000)
                writing = true;
        if (!writing) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_TRUE(writing) << "the run's temporary never grew";
    ::kill(pid, signal_number);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
}

TEST(WholeOutput, CtrlCLeavesNoHalfWrittenFile) {
    const std::string dir = fresh_dir("interrupted");
    const int status = interrupted_run(dir, SIGINT);
    ASSERT_TRUE(WIFSIGNALED(status));  // dies of the signal: a shell's $? is 130
    EXPECT_EQ(128 + WTERMSIG(status), 130);
    EXPECT_EQ(names_in(dir), std::vector<std::string>{});
    // With an older file there: kept as it was.
    write_text(dir + "/run.csv", "the old run\n");
    const int term = interrupted_run(dir, SIGTERM);
    ASSERT_TRUE(WIFSIGNALED(term));
    EXPECT_EQ(WTERMSIG(term), SIGTERM);
    EXPECT_EQ(read_text(dir + "/run.csv"), "the old run\n");
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"run.csv"});
}

}  // namespace
}  // namespace halftruck::test

namespace halftruck::test {
namespace {

TEST(WholeOutput, ASymbolicLinkIsWrittenThroughAndStaysALink) {
    // As fopen would: the link's target gets the run, the link stays a link
    // (once the rename replaced the link with a file of its own).
    const std::string dir = fresh_dir("symlinks");
    write_text(dir + "/target.csv", "the old run\n");
    std::filesystem::create_symlink("target.csv", dir + "/out.csv");
    std::filesystem::create_symlink("new.csv", dir + "/dangling.csv");  // creates its target, as fopen
    for (const char* name : {"out.csv", "dangling.csv"}) {
        const CliResult r =
            run_halftruck("simulate --road flat --speed-kmh 30 --duration 0.1 --out " + dir + "/" + name);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_TRUE(std::filesystem::is_symlink(dir + "/" + name)) << name;
    }
    EXPECT_THAT(read_text(dir + "/target.csv"), ::testing::StartsWith("t_s,"));
    EXPECT_EQ(read_text(dir + "/new.csv"), read_text(dir + "/target.csv"));
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"dangling.csv", "new.csv", "out.csv", "target.csv"}));
}

TEST(WholeOutput, AFifoGetsTheWholeRunAndAPlotIsNotProbedIntoIt) {
    // A FIFO is written directly. The plot's early check must not open it: a
    // reader would get an end of file before the plot, and the tool would wait
    // for a second reader that never comes.
    const std::string dir = fresh_dir("fifos");
    ASSERT_EQ(::mkfifo((dir + "/run.csv").c_str(), 0600), 0);
    ASSERT_EQ(::mkfifo((dir + "/plot.png").c_str(), 0600), 0);
    const ShellResult csv =
        shell("cat " + dir + "/run.csv > " + dir +
              "/got.csv & timeout 60 $H simulate --road flat --speed-kmh 30 --duration 0.1 "
              "--out " +
              dir + "/run.csv >/dev/null; s=$?; wait; exit $s");
    ASSERT_EQ(csv.exit_code, 0) << csv.err;
    ASSERT_EQ(run_halftruck("simulate --road flat --speed-kmh 30 --duration 0.1 --out " + dir + "/file.csv")
                  .exit_code,
              0);
    EXPECT_EQ(read_text(dir + "/got.csv"), read_text(dir + "/file.csv"));
    const ShellResult plot = shell(
        "cat " + dir + "/plot.png > " + dir +
        "/got.png & timeout 60 $H sweep --road half-sine:height=0.05,length=1 --from-kmh 10 --to-kmh 30 "
        "--step-kmh 10 --plot " +
        dir + "/plot.png >/dev/null; s=$?; wait; exit $s");
    ASSERT_EQ(plot.exit_code, 0) << plot.err;  // 124: timed out waiting for a reader
    EXPECT_EQ(read_text(dir + "/got.png").substr(0, 4), "\x89PNG");
}

}  // namespace
}  // namespace halftruck::test

namespace halftruck::test {
namespace {

// Runs the tool with `args` (the plot's path last) against a gnuplot that never
// finishes (a script first on PATH), interrupts it while the plot's scratch
// directory exists, and checks that nothing is left: not the scratch files,
// not the plot.
void interrupt_while_drawing(const std::string& name, std::vector<std::string> args) {
    const std::string dir = fresh_dir(name);
    std::filesystem::create_directories(dir + "/bin");
    std::filesystem::create_directories(dir + "/tmp");
    write_text(dir + "/bin/gnuplot", "#!/bin/sh\nexec sleep 60\n");
    std::filesystem::permissions(dir + "/bin/gnuplot", std::filesystem::perms::owner_all);
    const std::string plot = dir + "/plot.png";
    args.push_back(plot);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::setpgid(0, 0);  // the tool and its gnuplot in a group of their own, for the clean-up
        ::signal(SIGINT, SIG_DFL);
        ::setenv("PATH", (dir + "/bin:" + std::getenv("PATH")).c_str(), 1);
        ::setenv("TMPDIR", (dir + "/tmp").c_str(), 1);
        ::freopen("/dev/null", "w", stdout);
        std::vector<char*> argv{const_cast<char*>(HALFTRUCK_BIN)};
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(HALFTRUCK_BIN, argv.data());
        ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    bool drawing = false;
    while (!drawing && std::chrono::steady_clock::now() < deadline) {
        drawing = !names_in(dir + "/tmp").empty();
        if (!drawing) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(drawing) << name << ": the plot's scratch directory never appeared in $TMPDIR";
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // its files written, gnuplot started
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ::kill(-pid, SIGKILL);  // the stand-in gnuplot
    ASSERT_TRUE(WIFSIGNALED(status)) << name;
    EXPECT_EQ(WTERMSIG(status), SIGINT) << name;
    EXPECT_EQ(names_in(dir + "/tmp"), std::vector<std::string>{}) << name;
    EXPECT_FALSE(std::filesystem::exists(plot)) << name;
}

TEST(WholeOutput, CtrlCWhileGnuplotDrawsLeavesNoScratchFiles) {
    interrupt_while_drawing("plot_interrupted_sweep",
                            {"sweep", "--road", "half-sine:height=0.05,length=1", "--from-kmh", "10",
                             "--to-kmh", "30", "--step-kmh", "10", "--plot"});
    // The map's and the IRI's plots, their data files (profile, limits, IRI) included.
    interrupt_while_drawing("plot_interrupted_map",
                            {"map", "--route-file", obstacle_route_csv(), "--truck", "damped", "--plot"});
    interrupt_while_drawing("plot_interrupted_iri",
                            {"road", "iri", obstacle_route_csv(), "--segment-m", "50", "--plot"});
}

}  // namespace
}  // namespace halftruck::test
