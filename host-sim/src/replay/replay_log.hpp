// The files `halftruck replay` writes: the per-tick log and the event list.
#pragma once

#include <string>
#include <vector>

#include "io/output_file.hpp"
#include "replay/replay_run.hpp"

namespace halftruck::host {

// One row per tick; columns in docs/replay.md.
class ReplayLogWriter {
public:
    explicit ReplayLogWriter(const std::string& path);  // InputError when it cannot be created
    void write(const ReplayTick& tick);
    void close() { file_.close(); }
    static const char* header();

private:
    OutputFile file_;
};

// t_s,x_m,speed_kmh,limit_kmh,limit_from_m,kind,reason
void write_replay_events(OutputFile& file, const std::vector<ReplayEvent>& events);

// from_m,to_m,apply_from_m,apply_to_m,limit_kmh,status,steps,done_t_s
void write_replay_windows(OutputFile& file, const std::vector<ReplayWindow>& windows);

}  // namespace halftruck::host
