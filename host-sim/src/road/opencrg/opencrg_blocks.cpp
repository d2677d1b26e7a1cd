#include "road/opencrg/opencrg_blocks.hpp"

#include <optional>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host::crg {
namespace {

constexpr std::size_t kHeaderColumns = 72;  // the format ignores what follows
constexpr std::size_t kMaxKeyword = 31;

constexpr const char* kKnownBlocks[] = {
    "CT", "ROAD_CRG", "ROAD_CRG_MPRO", "KD_DEFINITION", "ROAD_CRG_OPTS", "ROAD_CRG_MODS", "ROAD_CRG_FILE"};

bool is_letter(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}
bool is_keyword_char(char c) {
    return is_letter(c) || (c >= '0' && c <= '9') || c == '_';
}

std::string upper_case(std::string_view s) {
    std::string u(s);
    for (char& c : u) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
    return u;
}

// The keyword right after the '$' (letters, digits, '_'); empty for a block end.
std::string_view keyword_of(std::string_view line) {
    std::size_t n = 1;
    while (n < line.size() && is_keyword_char(line[n])) ++n;
    return line.substr(1, n - 1);
}

std::optional<HeaderLine> meaningful(std::string_view line, std::size_t number) {
    std::string_view t = text::trim(line.substr(0, kHeaderColumns));
    if (t.empty() || t.front() == '*') return std::nullopt;
    t = text::trim(t.substr(0, t.find('!')));
    if (t.empty()) return std::nullopt;
    return HeaderLine{number, t};
}

std::string opened(const Block& b) {
    return "the $" + b.name + " block opened at line " + std::to_string(b.line);
}

// Checks a "$NAME" line and returns the block it opens.
Block open_block(std::string_view line, std::size_t number, const HeaderBlocks& seen,
                 const std::string& source) {
    const std::string_view shown = text::trim(line.substr(0, kHeaderColumns));
    const std::string_view key = keyword_of(line);
    const std::string_view after = text::trim(line.substr(1 + key.size()));
    if (key.empty() || key.size() > kMaxKeyword || !is_letter(key.front()) ||
        (!after.empty() && after.front() != '!'))
        fail_at(source, number,
                text::quote(shown) + " is not a block keyword line ('$NAME', then only a '!' comment)");
    const std::string name = upper_case(key);
    bool known = false;
    for (const char* k : kKnownBlocks) known = known || name == k;
    if (!known)
        fail_at(source, number,
                "unknown block " + text::quote(shown) +
                    " (expected $CT, $ROAD_CRG, $ROAD_CRG_MPRO, $KD_DEFINITION, $ROAD_CRG_OPTS, "
                    "$ROAD_CRG_MODS or $ROAD_CRG_FILE)");
    if (const Block* earlier = seen.find(name))
        fail_at(source, number,
                "a second $" + name + " block (the first is at line " + std::to_string(earlier->line) +
                    "); each block may appear once");
    return Block{name, number, {}};
}

}  // namespace

void fail_at(const std::string& source, std::size_t line, const std::string& what) {
    throw InputError(source + ":" + std::to_string(line) + ": " + what);
}

std::string lower_case(std::string_view s) {
    std::string l(s);
    for (char& c : l) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return l;
}

const Block* HeaderBlocks::find(std::string_view name) const {
    for (const Block& b : blocks)
        if (b.name == name) return &b;
    return nullptr;
}

HeaderBlocks split_header(std::string_view bytes, const std::string& source) {
    if (bytes.empty()) throw InputError(source + ": empty file (an OpenCRG file starts with a $CT block)");
    HeaderBlocks out;
    bool in_block = false;
    text::LineReader reader(bytes);
    std::string_view line;
    std::size_t number = 0;
    while (reader.next(line, number)) {
        if (number == 1 && (line.empty() || line.front() != '$' || upper_case(keyword_of(line)) != "CT"))
            fail_at(source, 1, "an OpenCRG file starts with a $CT block, got " + text::quote(line));
        if (!line.empty() && line.front() == '$') {
            if (line.size() > 1 && line[1] == '$') {
                if (in_block)
                    fail_at(source, number,
                            "the '$$' data separator comes inside " + opened(out.blocks.back()) +
                                " (close the block with a '$' line first)");
                out.separator_line = number;
                // The line is a view into `bytes`; the data start after its '\n'.
                const auto end = static_cast<std::size_t>(line.data() - bytes.data()) + line.size();
                const std::size_t newline = bytes.find('\n', end);
                out.data_offset = newline == std::string_view::npos ? bytes.size() : newline + 1;
                return out;
            }
            if (keyword_of(line).empty()) {
                if (!in_block) fail_at(source, number, "a '$' block end, but no block is open");
                in_block = false;
                continue;
            }
            if (in_block)
                fail_at(source, number,
                        text::quote(text::trim(line.substr(0, kHeaderColumns))) + " starts a block inside " +
                            opened(out.blocks.back()) + " (close that block with a '$' line first)");
            out.blocks.push_back(open_block(line, number, out, source));
            in_block = true;
            continue;
        }
        if (in_block && out.blocks.back().name == "CT") continue;  // free text
        const std::optional<HeaderLine> h = meaningful(line, number);
        if (!h) continue;
        if (!in_block)
            fail_at(source, number,
                    "text outside any block: " + text::quote(h->text) +
                        " (blocks start with '$NAME' and end with '$'; comments start with '*')");
        out.blocks.back().lines.push_back(*h);
    }
    if (in_block)
        throw InputError(source + ": " + opened(out.blocks.back()) + " is never closed (no '$' line)");
    if (out.find("ROAD_CRG_FILE")) {  // the data are in the file it names
        out.data_offset = bytes.size();
        return out;
    }
    throw InputError(source + ": the header has no '$$$$' separator line, so the file has no road data");
}

Assignment split_assignment(const HeaderLine& line, const Block& block, const std::string& source) {
    const std::size_t eq = line.text.find('=');
    if (eq == std::string_view::npos)
        fail_at(source, line.number,
                "$" + block.name + ": expected KEY = VALUE, got " + text::quote(line.text));
    Assignment a;
    a.key = text::trim(line.text.substr(0, eq));
    a.name = lower_case(a.key);
    a.value = text::trim(line.text.substr(eq + 1));
    return a;
}

}  // namespace halftruck::host::crg
