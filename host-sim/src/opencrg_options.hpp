// $ROAD_CRG_OPTS (evaluation options) and $ROAD_CRG_MODS (data set modifiers):
// what each entry does to a longitudinal profile taken along the reference line,
// and so whether this reader can accept it.
#pragma once

#include <string>

#include "opencrg_blocks.hpp"

namespace halftruck::host::crg {

struct BorderV {
    int mode = 2;  // BORDER_MODE_V: 0 none, 1 zero, 2 keep last (default), 3 repeat, 4 reflect
    double offset_m = 0.0;
};

// Entries that do not change the profile are checked and ignored; the lateral
// border mode is returned (it matters only beyond the outer long sections);
// entries that would change the profile are refused by name with InputError,
// as are unknown entries and bad values. Either block may be null.
BorderV parse_options(const Block* opts, const Block* mods, const std::string& source);

}  // namespace halftruck::host::crg
