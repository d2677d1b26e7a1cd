// halftruck: ride comfort of a non-linear half truck, from the command line.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "input_error.hpp"
#include "whole_file.hpp"

namespace {

void usage(std::FILE* to) {
    std::fprintf(to,
                 "usage: halftruck COMMAND [options]\n\n"
                 "commands:\n"
                 "  simulate   run the half truck at constant speed over a road\n"
                 "  sweep      peak and overall RCL at each speed of a range\n"
                 "  limit      the comfort speed limit of a road (peak RCL <= 113 dB)\n"
                 "  paper      the paper's cases, ours beside its: docs/paper.md and plots\n"
                 "  road       road files: info, export, compose a route, ISO 8608 random roads\n"
                 "  replay     the comfort monitor over a recorded drive on a route, as the ECU runs it\n"
                 "  map        the comfort-limit map of a route, its flash image, and the image's check\n"
                 "  parity     float and fixed point against double on the parity cases\n\n"
                 "'halftruck COMMAND --help' lists a command's options.\n");
}

// The command, and the standard output checked: a report that could not be
// written (a full disk, /dev/full, a closed pipe's EPIPE) is an error, as a
// file that could not be is.
int finish(int status) {
    errno = 0;
    const bool flush_failed = std::fflush(stdout) != 0;
    const int error = errno;
    if (status != 0 || (!flush_failed && std::ferror(stdout) == 0)) return status;  // one error line at most
    std::fprintf(stderr, "halftruck: error: cannot write the standard output%s%s\n", error ? ": " : "",
                 error ? std::strerror(error) : " (a write failed)");
    return 2;
}

int run(const std::string& command, const std::vector<std::string>& args);

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        usage(stderr);
        return 2;
    }
    const std::string command = args.front();
    args.erase(args.begin());
    // Ctrl-C (or SIGTERM, SIGHUP) removes the files still being written: none
    // is left half-written under its name (whole_file.hpp).
    halftruck::host::remove_partial_files_on_signals();
    return finish(run(command, args));
}

namespace {

int run(const std::string& command, const std::vector<std::string>& args) {
    try {
        if (command == "simulate") return halftruck::host::simulate_command(args);
        if (command == "sweep") return halftruck::host::sweep_command(args);
        if (command == "limit") return halftruck::host::limit_command(args);
        if (command == "paper") return halftruck::host::paper_command(args);
        if (command == "road") return halftruck::host::road_command(args);
        if (command == "parity") return halftruck::host::parity_command(args);
        if (command == "replay") return halftruck::host::replay_command(args);
        if (command == "map") return halftruck::host::map_command(args);
        if (command == "--help" || command == "help") {
            usage(stdout);
            return 0;
        }
        std::fprintf(stderr,
                     "halftruck: error: unknown command '%s' (commands: simulate, sweep, limit, paper, road, "
                     "replay, map; "
                     "see 'halftruck --help')\n",
                     command.c_str());
        return 2;
    } catch (const halftruck::host::InputError& e) {
        std::fprintf(stderr, "halftruck: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "halftruck: internal error: %s\n", e.what());
        return 1;
    }
}

}  // namespace
