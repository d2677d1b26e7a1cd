// The fixed-point family as the host runs it: saturating, and counting every
// saturation in a counter the host owns (the core keeps no state of its own).
#pragma once

#include <cstdint>

#include "halftruck/quantities.hpp"

namespace halftruck::host {

struct HostSaturations {
    static void add();
    static std::uint64_t count();
    static void reset();
};

using HostFixed = FixedScalar<CountSaturations<HostSaturations>>;

}  // namespace halftruck::host
