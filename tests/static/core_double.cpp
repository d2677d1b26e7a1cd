// The core and the platform seam in double, for static analysis only (core_uses.hpp).
#include "core_uses.hpp"

namespace halftruck::static_analysis {

// Called from nowhere: external, so that nothing is optimised away unanalysed.
double use_core_double(ControllerPlatform& platform, const CompactRoute& route, const std::uint8_t* map,
                       std::size_t map_bytes);

double use_core_double(ControllerPlatform& platform, const CompactRoute& route, const std::uint8_t* map,
                       std::size_t map_bytes) {
    return use_core<double>(platform, route, map, map_bytes);
}

}  // namespace halftruck::static_analysis
