// A compact route table as C source, for firmware that links its route (as a
// map's C array is linked beside it): the integrator's route in flash.
#pragma once

#include <string>

#include "halftruck/road/compact_route.hpp"

namespace halftruck::host {

// C99: `const int16_t NAME_counts[]`, `const size_t NAME_count` and the table's
// doubles (spacing, quantum, base elevation, begin; %.17g, so they read back
// bit for bit), under a comment naming `source` (made printable).
std::string route_c_array(const CompactRoute& route, const std::string& name, const std::string& source);

}  // namespace halftruck::host
