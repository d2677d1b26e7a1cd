// The block structure of an OpenCRG header: "$NAME" ... "$" blocks ($CT first),
// then a "$$$$" separator line after which the data payload begins.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace halftruck::host::crg {

// One meaningful line of a block: characters beyond column 72 (which the format
// ignores), '!' comments and surrounding blanks removed; never empty, never a
// '*' comment line.
struct HeaderLine {
    std::size_t number = 0;
    std::string_view text;
};

struct Block {
    std::string name;  // upper case, without the '$'
    std::size_t line = 0;
    std::vector<HeaderLine> lines;
};

struct HeaderBlocks {
    std::vector<Block> blocks;       // in file order; $CT is the first
    std::size_t separator_line = 0;  // the "$$$$" line; 0 in a file with only a $ROAD_CRG_FILE reference
    std::size_t data_offset = 0;     // first byte after it
    const Block* find(std::string_view name) const;
};

// InputError naming the file and line for a file that does not start with $CT,
// unknown or repeated blocks, a block opened inside another or never closed,
// text outside the blocks, and a missing separator (unless a $ROAD_CRG_FILE
// block names the file with the data).
HeaderBlocks split_header(std::string_view bytes, const std::string& source);

// "KEY = VALUE" of a parameter line; InputError naming the line without '='.
struct Assignment {
    std::string_view key;  // as written
    std::string name;      // lower case, for matching
    std::string_view value;
};
Assignment split_assignment(const HeaderLine& line, const Block& block, const std::string& source);

// "source:line: what", thrown as InputError.
[[noreturn]] void fail_at(const std::string& source, std::size_t line, const std::string& what);

std::string lower_case(std::string_view s);

}  // namespace halftruck::host::crg
