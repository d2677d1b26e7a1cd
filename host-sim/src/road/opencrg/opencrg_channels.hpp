// The data definition of the $KD_DEFINITION block: the payload format ("#:"),
// the virtual u channel ("U:") and the data channels ("D:"), which are the
// values of every row of the payload, in order.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "road/opencrg/opencrg_blocks.hpp"

namespace halftruck::host::crg {

struct LongSection {
    double key = 0.0;  // its number N ("long section N") or its v ("long section at v = X")
    std::size_t channel = 0;
    std::size_t line = 0;
};

// "U:reference line u,m,START,INCREMENT": both numbers optional. The files of
// OpenCRG's own distribution also write the virtual u channel as
// "U:reference line x" (for viewing in IPLOS tools): its numbers are not u's,
// and $ROAD_CRG alone defines u then.
struct UChannel {
    std::size_t line = 0;
    std::optional<double> start, increment;
    bool x_spelling = false;
};

struct ChannelDefs {
    std::string format;  // "LRFI", "LDFI", "KRBI" or "KDBI"
    std::size_t format_line = 0;
    std::size_t channels = 0;           // values per row
    std::vector<LongSection> sections;  // in channel order
    bool by_position = false;
    std::optional<std::size_t> phi, slope, bank;  // channel indices
    std::optional<std::size_t> x, y;              // a reference line given by its points (both or neither)
    std::optional<UChannel> u;

    bool binary() const { return format == "KRBI" || format == "KDBI"; }
    bool double_precision() const { return format == "LDFI" || format == "KDBI"; }
};

// InputError naming the line for a missing or unknown format, a line that is
// not "#:", "U:" or "D:", a wrong unit, repeated channels, long sections mixing
// numbers and positions or numbered other than 1..N, fewer than two of them,
// "reference line" channels other than phi, slope, banking, x and y, and x
// without y or either beside phi. Other data
// channels (friction, ...) are counted and otherwise left alone.
ChannelDefs parse_channels(const Block& block, const std::string& source);

}  // namespace halftruck::host::crg
