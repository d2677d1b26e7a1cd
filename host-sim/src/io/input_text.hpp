// Text helpers shared by the host readers (parameter files, road CSV, road SPEC):
// strict number parsing, safe quoting of untrusted text, line splitting.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace halftruck::host::text {

// Reads a whole file; throws InputError "cannot open 'path': reason" on failure.
std::string read_file(const std::string& path);

// Strips spaces, tabs and carriage returns at both ends.
std::string_view trim(std::string_view s);

// The whole of `s` must be one finite decimal number (an optional leading '+' is
// accepted). Returns nullptr and sets `out` on success, else the problem, e.g.
// "is not a number", to follow the quoted text in a message.
const char* parse_number(std::string_view s, double& out);

// `s` in single quotes, made printable (control and non-ASCII bytes as \xNN) and
// shortened, so that a message quoting binary or huge input stays one short line.
std::string quote(std::string_view s);

// The shortest decimal text that reads back as exactly `v`: for a value a user
// gave, named back in a message.
std::string format_number(double v);

// `v` for people, in labels and descriptions: at most 12 significant digits, so
// that arithmetic's last bits do not show (0.3 / 3 is 0.1, not
// 0.09999999999999999; 52614 x 0.05 m is 2630.7, not 2630.7000000000003).
std::string format_label(double v);

// `v` rounded down (or up) to `decimals` digits after the point, without
// trailing zeros: for a figure whose side matters (a speed limit printed
// must not be above the limit found). A `v` within 1e-9 relative of such a
// number is that number.
std::string format_rounded(double v, int decimals, bool down);

// Splits text into lines ('\n', with a trailing '\r' dropped); skips a UTF-8 BOM.
class LineReader {
public:
    explicit LineReader(std::string_view text);
    // The next line and its 1-based number; false at the end.
    bool next(std::string_view& line, std::size_t& number);

private:
    std::string_view rest_;
    std::size_t number_ = 0;
    bool done_ = false;
};

}  // namespace halftruck::host::text
