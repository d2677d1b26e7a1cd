// The per-step table of `simulate --out`: one row per sample, forces in newtons.
#pragma once

#include <string>

#include "io/output_file.hpp"
#include "ride/ride_run.hpp"

namespace halftruck::host {

class RideCsvWriter {
public:
    explicit RideCsvWriter(const std::string& path);  // InputError when it cannot be created
    void write(const RideSample& sample);
    void close() { file_.close(); }  // InputError if any write failed
    static const char* header();

private:
    OutputFile file_;
};

}  // namespace halftruck::host
