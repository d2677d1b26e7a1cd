// libFuzzer target: any bytes as a `road compose` spec (without `file` lines,
// which would read whatever path the fuzzer spells). The composer must either
// return a route or throw InputError; a route it returns must be a profile the
// core accepts and a 16-bit table the monitor accepts.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli/input_error.hpp"
#include "halftruck/road/road_source.hpp"
#include "road/route_compose.hpp"
#include "road/route_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    if (text.find("file") != std::string::npos || size > 4096) return 0;
    try {
        // Routes up to 2 000 samples: the composer's checks are the same at any
        // length, and a fuzzer that builds million-sample roads runs a few
        // hundred inputs where it could run hundreds of thousands.
        const auto route = halftruck::host::compose_route(text, "fuzz.spec", 2000);
        const auto& p = route.profile;
        const auto road = halftruck::RoadSource<double>::profile(
            {p.distance_m.data(), p.distance_m.size()}, {p.elevation_m.data(), p.elevation_m.size()});
        if (road.check() != halftruck::RoadStatus::ok) std::abort();
        const auto table = halftruck::host::RouteTable::from_profile(p, "fuzz.spec", route.spacing_m);
        if (halftruck::check_route(table.route()) != halftruck::RouteStatus::ok) std::abort();
    } catch (const halftruck::host::InputError&) {
    }
    return 0;
}
