// halftruck: ride comfort of a non-linear half truck, from the command line.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/input_error.hpp"
#include "io/whole_file.hpp"

namespace {

// Every command, once: the dispatch, the help and the unknown command's list
// all read this table, so none can leave one out.
struct Command {
    const char* name;
    int (*run)(const std::vector<std::string>&);
    const char* what;
};

const Command kCommands[] = {
    {"simulate", halftruck::host::simulate_command, "run the half truck at constant speed over a road"},
    {"sweep", halftruck::host::sweep_command, "peak and overall RCL at each speed of a range"},
    {"limit", halftruck::host::limit_command, "the comfort speed limit of a road (peak RCL <= 113 dB)"},
    {"paper", halftruck::host::paper_command, "the paper's cases, ours beside its: docs/paper.md and plots"},
    {"road", halftruck::host::road_command,
     "road files: info, export, compose a route, ISO 8608 random roads"},
    {"replay", halftruck::host::replay_command,
     "the comfort monitor over a recorded drive on a route, as the ECU runs it"},
    {"map", halftruck::host::map_command,
     "the comfort-limit map of a route, its flash image, and the image's check"},
    {"parity", halftruck::host::parity_command, "float and fixed point against double on the parity cases"},
};

void usage(std::FILE* to) {
    std::fprintf(to, "usage: halftruck COMMAND [options]\n\ncommands:\n");
    for (const Command& c : kCommands) std::fprintf(to, "  %-10s %s\n", c.name, c.what);
    std::fprintf(to, "\n'halftruck COMMAND --help' lists a command's options.\n");
}

std::string command_names() {
    std::string names;
    for (const Command& c : kCommands) names += std::string(names.empty() ? "" : ", ") + c.name;
    return names;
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
        for (const Command& c : kCommands)
            if (command == c.name) return c.run(args);
        if (command == "--help" || command == "help") {
            usage(stdout);
            return 0;
        }
        std::fprintf(stderr,
                     "halftruck: error: unknown command '%s' (commands: %s; see 'halftruck --help')\n",
                     command.c_str(), command_names().c_str());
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
