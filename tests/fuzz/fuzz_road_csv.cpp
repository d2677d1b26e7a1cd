// libFuzzer target: any bytes as a CSV road profile. The reader must either
// return a valid profile or throw InputError; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli/input_error.hpp"
#include "halftruck/road/road_source.hpp"
#include "road/road_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto profile = halftruck::host::parse_road_csv(text, "fuzz.csv");
        // What the reader accepts, the core must accept too.
        const auto road =
            halftruck::RoadSource<double>::profile({profile.distance_m.data(), profile.distance_m.size()},
                                                   {profile.elevation_m.data(), profile.elevation_m.size()});
        if (road.check() != halftruck::RoadStatus::ok) std::abort();
        (void)road.at(profile.distance_m.front() +
                      0.5 * (profile.distance_m.back() - profile.distance_m.front()));
    } catch (const halftruck::host::InputError&) {
    }
    return 0;
}
