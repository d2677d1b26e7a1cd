#include "io/output_file.hpp"

#include <cerrno>
#include <cstdarg>
#include <cstdio>

namespace halftruck::host {

OutputFile::OutputFile(const std::string& path) : file_(path) {}

void OutputFile::print(const char* format, ...) {
    if (closed_ || failed_) return;
    va_list args;
    va_start(args, format);
    errno = 0;
    if (std::vfprintf(file_.stream(), format, args) < 0) {
        failed_ = true;
        error_ = errno;
    }
    va_end(args);
}

void OutputFile::close() {
    if (closed_) return;
    closed_ = true;
    file_.commit(failed_, error_);
}

}  // namespace halftruck::host
