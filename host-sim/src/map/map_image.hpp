// The comfort-limit map as bytes: the flash image the core's ComfortLimitMap
// reads (format in core/include/halftruck/limit/comfort_limit_map.hpp and
// docs/map.md), and the same bytes as a C array for firmware that links them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "map/map_builder.hpp"

namespace halftruck::host {

std::vector<std::uint8_t> encode_map_image(const RouteMap& map, const CompactRoute& route);

// `const uint8_t NAME[] = {...}; const size_t NAME_size = N;`, with a comment
// naming `source` (sanitised: no line break or comment end can come from it).
std::string map_c_array(const std::vector<std::uint8_t>& image, const std::string& name,
                        const std::string& source);

// `source` as text a C comment can hold: printable ASCII only, '*' and the rest
// as '?', so no line break or comment end can come from it.
std::string c_comment_text(const std::string& source);

// A C identifier that is not a keyword: letters, digits and '_', not starting with a digit.
bool is_c_identifier(const std::string& name);

// InputError naming the file when it cannot be written or read.
void write_binary_file(const std::string& path, const std::vector<std::uint8_t>& bytes);
std::vector<std::uint8_t> read_binary_file(const std::string& path);

}  // namespace halftruck::host
