// A file that appears under its name whole or not at all.
//
// It is written under a temporary name in the same directory (".NAME.partial-PID-N",
// created at once, so a path that cannot be written fails before any work) and
// renamed onto its name when complete: rename(2) replaces the old file in one
// step, so a reader sees the old file or the new one, never part of one. A run
// that fails (the object destroyed before commit()) removes the temporary; so
// does one interrupted by SIGINT (Ctrl-C), SIGTERM or SIGHUP, once
// remove_partial_files_on_signals() is in force: the handler removes every
// temporary still open, then the tool dies of the signal, which a shell reports
// as 128 + its number (130 for Ctrl-C), so a script that runs it stops too.
//
// A path that is not a regular file (/dev/null, a FIFO, a terminal) is written
// directly: it has no name to keep whole, and replacing it would be wrong. A
// symbolic link is followed: its target is written (under a temporary beside
// the target) and the link stays a link.
#pragma once

#include <cstdio>
#include <string>

namespace halftruck::host {

class WholeFile {
public:
    // InputError when the file cannot be created: a directory that does not
    // exist or cannot be written, a name that is a directory, a file that
    // exists and may not be written.
    // check_only: a check that the path could be written, never committed
    // (check_writable); a FIFO or a device is then not opened at all.
    enum class Probe { write, check_only };
    explicit WholeFile(const std::string& path, Probe probe = Probe::write);
    ~WholeFile();  // not committed: the temporary is removed
    WholeFile(const WholeFile&) = delete;
    WholeFile& operator=(const WholeFile&) = delete;

    std::FILE* stream() { return file_; }
    // Flushes and closes the temporary and renames it onto the path; InputError
    // (and the temporary removed, the old file, if any, left as it was) when
    // any write, the close or the rename failed. `failed` adds a failure the
    // caller saw (a write it checked itself), `failed_errno` its reason.
    void commit(bool failed = false, int failed_errno = 0);
    const std::string& path() const { return path_; }

private:
    void discard();

    std::FILE* file_ = nullptr;
    std::string path_;
    std::string target_;   // the file renamed onto: the path through its links
    std::string partial_;  // empty when the path is written directly
    int slot_ = -1;        // in the signal handler's table
};

// Writes `bytes` to `path` whole (InputError when it cannot).
void write_whole_file(const std::string& path, const std::string& bytes);

// That `path` could be written as a WholeFile (InputError naming why not),
// without leaving anything behind: for outputs made later by another program.
void check_writable(const std::string& path);

// A scratch file or directory of the tool's own (a plot's script and data)
// that the signal handlers remove while this object lives; directories after
// the files. The path's string must outlive it unchanged.
class RemovedOnSignal {
public:
    enum class Kind { file, directory };
    RemovedOnSignal(const std::string& path, Kind kind);
    ~RemovedOnSignal();
    RemovedOnSignal(const RemovedOnSignal&) = delete;
    RemovedOnSignal& operator=(const RemovedOnSignal&) = delete;

private:
    int slot_ = -1;
};

// Installs the handlers of SIGINT, SIGTERM and SIGHUP that remove every
// temporary of a WholeFile still open, and every RemovedOnSignal, before the
// tool dies of the signal.
void remove_partial_files_on_signals();

}  // namespace halftruck::host
