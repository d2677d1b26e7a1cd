#include "output_file.hpp"

#include <cerrno>
#include <cstdarg>
#include <cstring>

#include "input_error.hpp"
#include "input_text.hpp"

namespace halftruck::host {

OutputFile::OutputFile(const std::string& path) : path_(path) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) throw InputError("cannot create " + text::quote(path) + ": " + std::strerror(errno));
}

OutputFile::~OutputFile() {
    if (file_) std::fclose(file_);
}

void OutputFile::print(const char* format, ...) {
    if (!file_ || failed_) return;
    va_list args;
    va_start(args, format);
    if (std::vfprintf(file_, format, args) < 0) failed_ = true;
    va_end(args);
}

void OutputFile::close() {
    if (!file_) return;
    const bool flush_failed = std::fflush(file_) != 0;
    const int saved = errno;
    const bool close_failed = std::fclose(file_) != 0;
    file_ = nullptr;
    if (failed_ || flush_failed || close_failed)
        throw InputError("writing " + text::quote(path_) +
                         " failed: " + std::strerror(saved ? saved : errno));
}

}  // namespace halftruck::host
