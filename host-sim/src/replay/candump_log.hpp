// Recorded CAN logs in Linux can-utils' `candump -l` format, one frame a line:
//
//   (1700000000.123456) can0 18FEF100#FF001EFFFFFFFFFF
//
// the time (seconds since the epoch, a point, six digits of microseconds), the
// interface, and the frame: an identifier of 3 hex digits (standard, up to 7FF)
// or 8 (extended, up to 1FFFFFFF), `#`, and 0 to 8 data bytes as hex pairs.
// Also well formed, kept out of the replay: remote requests (`123#R`), CAN FD
// frames (`123##<flags><up to 64 bytes>`) and error frames (an 8-digit
// identifier with bit 29, CAN_ERR_FLAG, set). A trailing direction flag (` R`,
// ` T`) is read and dropped. Empty lines and `#` lines are skipped.
//
// For `halftruck replay --can-log` (the frames become a Drive, drive_file.hpp) and
// `--can-out` (the monitor's own frames written back in the same format).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "halftruck/platform/can/can_frame.hpp"
#include "io/output_file.hpp"
#include "replay/drive_file.hpp"

namespace halftruck::host {

// Throws InputError naming the file, the line and what is wrong for: a line that
// is not `(SECONDS.USECS) IFACE FRAME`, a time that goes backwards or more than
// 24 h after the first, an identifier of the wrong length or beyond its range, an
// odd or too long data field, a character that is not hex; a log with no frame
// or no CCVS1 (PGN 65265) frame. The drive's times are the frames' less the
// first's (`bus_start_us`); VW frames mark it as having loads.
Drive parse_candump(const std::string& text, const std::string& source_name);
Drive read_candump_file(const std::string& path);

// One frame as a `candump -l` line (with its newline): time in microseconds
// since the epoch.
std::string candump_line(std::uint64_t time_us, const std::string& interface, const CanFrame& frame);

// The frames, each at start_us plus its time, into the file, and closes it.
void write_candump(OutputFile& file, const std::vector<BusFrame>& frames, std::uint64_t start_us,
                   const std::string& interface);

}  // namespace halftruck::host
