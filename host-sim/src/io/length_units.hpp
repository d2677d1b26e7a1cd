// Units of length as profilers and their exports write them (m, mm, in, ft,
// ...): metres per unit, for converting a profile to metres.
#pragma once

#include <optional>
#include <string_view>

namespace halftruck::host {

// Metres per `unit` (any letter case, blanks around ignored); none when it is
// not a unit of length this tool knows.
std::optional<double> metres_per_unit(std::string_view unit);

// "m, cm, mm, um, km, in, ft, mi, mils": for messages.
const char* known_length_units();

}  // namespace halftruck::host
