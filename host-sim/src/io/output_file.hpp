// A text file written by the tool: created up front (so a bad path fails before
// any work), every write checked, and close() reports a failed write (disk
// full) instead of losing data silently. It appears under its name only when
// close() has written it whole (whole_file.hpp): a run that fails or is
// interrupted leaves no half-written file there.
#pragma once

#include <string>

#include "io/whole_file.hpp"

namespace halftruck::host {

class OutputFile {
public:
    explicit OutputFile(const std::string& path);  // InputError when it cannot be created
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    void print(const char* format, ...) __attribute__((format(printf, 2, 3)));
    void close();  // InputError when any write failed; then the file is not there
    const std::string& path() const { return file_.path(); }

private:
    WholeFile file_;
    bool failed_ = false;
    int error_ = 0;  // errno of the first failed write
    bool closed_ = false;
};

}  // namespace halftruck::host
