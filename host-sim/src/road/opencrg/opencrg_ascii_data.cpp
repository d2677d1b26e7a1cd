#include <algorithm>
#include <limits>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "road/opencrg/opencrg_payload.hpp"

namespace halftruck::host::crg {
namespace {

constexpr std::size_t kAsciiRecordChars = 80;  // characters of an ASCII record at most

std::string_view trim_right(std::string_view s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

// Lines of the data text, numbered on from the separator line.
class DataLines {
public:
    DataLines(std::string_view text, std::size_t separator_line) : rest_(text), number_(separator_line) {}
    bool next(std::string_view& line) {
        if (rest_.empty()) return false;
        const std::size_t nl = rest_.find('\n');
        line = rest_.substr(0, nl);
        rest_.remove_prefix(nl == std::string_view::npos ? rest_.size() : nl + 1);
        ++number_;
        return true;
    }
    std::size_t number() const { return number_; }

private:
    std::string_view rest_;
    std::size_t number_;
};

struct Reader {
    const ChannelDefs& defs;
    const GridLayout& layout;
    const std::string& source;
    std::size_t width, per_line;
    Payload out;

    [[noreturn]] void fail(std::size_t line, const std::string& what) const { fail_at(source, line, what); }

    std::string columns(std::size_t j) const {
        return "columns " + std::to_string(j * width + 1) + "-" + std::to_string((j + 1) * width);
    }

    // One record of row `row`: the values of channels from `channel` on.
    void record(std::string_view raw, std::size_t number, std::size_t row, std::size_t channel) {
        const std::string_view line = trim_right(raw);
        if (line.size() > kAsciiRecordChars)
            fail(number, "data row " + std::to_string(row + 1) + ": a record of " +
                             std::to_string(line.size()) + " characters; " + defs.format +
                             " records hold at most " + std::to_string(kAsciiRecordChars) + " (" +
                             std::to_string(per_line) + " fields of " + std::to_string(width) + ")");
        const std::size_t m = std::min(per_line, defs.channels - channel);
        for (std::size_t j = 0; j < m; ++j) {
            const std::string_view field = text::trim(line.substr(std::min(line.size(), j * width), width));
            const std::string at = "data row " + std::to_string(row + 1) + ", value " +
                                   std::to_string(channel + j + 1) + " (" + columns(j) + ")";
            double v = std::numeric_limits<double>::quiet_NaN();
            if (field.empty()) fail(number, at + " is empty");
            if (field.front() != '*') {
                if (const char* problem = text::parse_number(field, v))
                    fail(number, at + ": " + text::quote(field) + " " + problem + " (" + defs.format +
                                     " fields are " + std::to_string(width) + " characters wide)");
            }
            out.values.push_back(v);  // '*...' (e.g. "*missing*", "**unused**") stands for NaN
        }
        if (line.size() > m * width)
            fail(number, "data row " + std::to_string(row + 1) + ": " + text::quote(line.substr(m * width)) +
                             " after the last value; a row has " + std::to_string(defs.channels) +
                             " values ($KD_DEFINITION), " + std::to_string(per_line) + " to a record");
    }

    void read(DataLines& lines, std::size_t data_bytes) {
        const std::size_t per_row = (defs.channels + per_line - 1) / per_line;
        // Every value takes a byte at least: a large declared size alone reserves nothing large.
        if (layout.rows) out.values.reserve(std::min(*layout.rows * defs.channels, data_bytes));
        std::string_view line;
        while (lines.next(line)) {
            if (text::trim(line).empty()) {  // only blank lines may follow the last row
                const std::size_t blank = lines.number();
                while (lines.next(line))
                    if (!text::trim(line).empty())
                        fail(lines.number(), "data after a blank line (line " + std::to_string(blank) +
                                                 "); rows must follow each other without blank lines");
                break;
            }
            const std::size_t row = out.rows;
            if (layout.rows && row == *layout.rows)
                fail(lines.number(), "more data than the header declares: this would be row " +
                                         std::to_string(row + 1) + " of " + layout.rows_text);
            if ((row + 1) * defs.channels > kMaxValues)
                fail(lines.number(),
                     "more than the " + std::to_string(kMaxValues) + " values this reader accepts");
            record(line, lines.number(), row, 0);
            for (std::size_t k = 1; k < per_row; ++k) {
                if (!lines.next(line))
                    throw InputError(source + ": the file ends inside data row " + std::to_string(row + 1) +
                                     " (after line " + std::to_string(lines.number()) + "); a row of " +
                                     std::to_string(defs.channels) + " values takes " +
                                     std::to_string(per_row) + " records");
                record(line, lines.number(), row, k * per_line);
            }
            ++out.rows;
        }
        if (layout.rows && out.rows < *layout.rows)
            throw InputError(source + ": the data end after " + std::to_string(out.rows) + " rows (line " +
                             std::to_string(lines.number()) + "), but the header declares " +
                             layout.rows_text);
    }
};

}  // namespace

Payload read_ascii_payload(std::string_view bytes, const HeaderBlocks& blocks, const ChannelDefs& defs,
                           const GridLayout& layout, const std::string& source) {
    const std::size_t width = defs.double_precision() ? 20 : 10;
    Reader r{defs, layout, source, width, kAsciiRecordChars / width, {}};
    DataLines lines(bytes.substr(blocks.data_offset), blocks.separator_line);
    r.read(lines, bytes.size() - blocks.data_offset);
    r.out.source = source;
    r.out.binary = false;
    r.out.channels = defs.channels;
    r.out.first = blocks.separator_line + 1;
    r.out.per_line = r.per_line;
    return r.out;
}

std::string Payload::location(std::size_t row, std::size_t channel) const {
    if (binary)
        return source + ": binary data at byte " + std::to_string(first + (row * channels + channel) * width);
    const std::size_t per_row = (channels + per_line - 1) / per_line;
    return source + ":" + std::to_string(first + row * per_row + channel / per_line);
}

}  // namespace halftruck::host::crg
