// The data payload after the header separator: rows x channels numbers.
// ASCII (LRFI, LDFI): fixed-width fields of 10 / 20 characters, 8 / 4 to a
// record of at most 80 characters, each row starting a new record, '*...' for
// NaN. Binary (KRBI, KDBI): big-endian IEEE float32 / float64, rows back to
// back, NaN-padded to whole 80-byte records.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "road/opencrg/opencrg_blocks.hpp"
#include "road/opencrg/opencrg_channels.hpp"
#include "road/opencrg/opencrg_layout.hpp"

namespace halftruck::host::crg {

struct Payload {
    std::vector<double> values;  // row-major, NaN where the file has NaN or a placeholder
    std::size_t rows = 0;

    // Where a value is, for messages: "x.crg:123" (ASCII) or "x.crg: binary data at byte 9884".
    std::string location(std::size_t row, std::size_t channel) const;

    std::string source;
    bool binary = false;
    std::size_t channels = 0;
    std::size_t first = 0;     // first data line, or byte offset of the data
    std::size_t per_line = 0;  // ASCII: values per record
    std::size_t width = 0;     // binary: bytes per value
};

// InputError naming the line: a record longer than 80 characters, a field that
// is empty or not a number, values beyond a row's channels, a row cut short by
// the end of the file, more or fewer rows than the header declares.
Payload read_ascii_payload(std::string_view bytes, const HeaderBlocks& blocks, const ChannelDefs& defs,
                           const GridLayout& layout, const std::string& source);

// InputError naming the byte offset: a size that does not match the declared
// rows (or, undeclared, is not whole rows padded to 80-byte records), padding
// that is not NaN, infinite values.
Payload read_binary_payload(std::string_view bytes, const HeaderBlocks& blocks, const ChannelDefs& defs,
                            const GridLayout& layout, const std::string& source);

}  // namespace halftruck::host::crg
