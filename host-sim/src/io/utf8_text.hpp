// Untrusted text (file names, road descriptions) made safe to hand on: valid
// UTF-8 for JSON and terminals, one line for titles, comments and messages.
#pragma once

#include <string>
#include <string_view>

namespace halftruck::host::text {

// The Unicode replacement character U+FFFD, in UTF-8.
inline constexpr const char* kReplacement = "\xEF\xBF\xBD";

// `s` with every byte that is not part of a well-formed UTF-8 sequence (stray
// continuation bytes, overlong forms, surrogates, beyond U+10FFFF, cut
// sequences) replaced by U+FFFD, one for each such byte. Valid text is kept.
std::string valid_utf8(std::string_view s);

// valid_utf8(s) on one line: control characters (below 0x20, and 0x7f) are
// written \xNN, so that a newline in a name can never start a new line of a
// script, a CSV file or a message. Nothing is cut.
std::string printable_line(std::string_view s);

// printable_line(s) in single quotes: how a description names a file.
std::string quote_name(std::string_view s);

}  // namespace halftruck::host::text
