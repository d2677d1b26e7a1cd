// A text file written by the tool: created up front (so a bad path fails before
// any work), every write checked, and close() reports a failed write (disk
// full) instead of losing data silently.
#pragma once

#include <cstdio>
#include <string>

namespace halftruck::host {

class OutputFile {
public:
    explicit OutputFile(const std::string& path);  // InputError when it cannot be created
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    void print(const char* format, ...) __attribute__((format(printf, 2, 3)));
    void close();  // InputError when any write failed
    const std::string& path() const { return path_; }

private:
    std::FILE* file_ = nullptr;
    std::string path_;
    bool failed_ = false;
};

}  // namespace halftruck::host
