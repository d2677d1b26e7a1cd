// Recorded drives (DRIVE.csv) for `halftruck replay`: a header naming the
// columns `time_s,speed_kmh[,acc_mps2][,speed_valid]` in any order, then one row
// per bus frame.
// Each row is held until the next one (zero-order hold, as a bus signal holds
// its last frame), and each row advances the speed frame counter, so a gap
// longer than the monitor's stale timeout is a stuck bus.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "replay_platform.hpp"

namespace halftruck::host {

struct Drive {
    std::vector<DriveFrame> frames;
    bool has_acc_column = false;

    // Or a recorded CAN log (candump_log.hpp): its frames, the speed and the load
    // from them, the times relative to its first line's.
    std::vector<BusFrame> bus;
    std::uint64_t bus_start_us = 0;  // the first line's time, microseconds since the epoch
    std::uint64_t bus_end_us = 0;    // the last line's, from the first
    std::string bus_interface;       // of its first CCVS1 frame
    std::size_t can_lines = 0, speed_frames = 0, load_frames = 0;
    bool has_loads = false;  // VW frames: the load input (a load sensor)

    bool from_can_log() const { return can_lines > 0; }
    // Drive time of the first and last row or line, s.
    double first_s() const { return from_can_log() ? 0.0 : frames.front().time_s; }
    double last_s() const {
        return from_can_log() ? static_cast<double>(bus_end_us) * 1e-6 : frames.back().time_s;
    }
};

// The longest drive a replay takes: 24 h of ticks.
inline constexpr double kMaxDriveSpanS = 86400.0;
// The largest |time_s|: beyond it a 1 ms tick is not resolved in double.
inline constexpr double kMaxDriveTimeS = 1e9;

// Throws InputError naming the file, the line, the column and the value for: a
// file that cannot be read, no header, an unknown, repeated or missing column, a
// row with the wrong number of fields, a time that is not a finite number or
// does not increase strictly, lies beyond +-1e9 s or more than 24 h after the first row's, a speed or
// acceleration that is not a number, no rows. For fault injection the speed and the acceleration may be
// `nan`, `inf` or `-inf` (and the speed negative): the monitor must see them. An empty acc_mps2 cell is a
// frame without a valid reading. A speed_valid cell is 1 or 0: 0 is a frame whose
// speed is marked not available (J1939's 0xFFFF; the monitor's speed_invalid),
// and its speed cell may be empty. `#` lines are comments.
Drive read_drive_file(const std::string& path);
Drive parse_drive(const std::string& text, const std::string& source_name);

}  // namespace halftruck::host
