// libFuzzer target: any bytes as an OpenCRG file. The reader either returns a
// surface whose profiles the core accepts, or throws InputError; anything else
// (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "halftruck/road_source.hpp"
#include "input_error.hpp"
#include "opencrg_reader.hpp"

namespace {

void check_profile(const halftruck::host::RoadProfile& p) {
    const auto road = halftruck::RoadSource<double>::profile({p.distance_m.data(), p.distance_m.size()},
                                                             {p.elevation_m.data(), p.elevation_m.size()});
    if (road.check() != halftruck::RoadStatus::ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        const auto surface = halftruck::host::parse_crg(bytes, "fuzz.crg");
        check_profile(halftruck::host::crg_track(surface, 0.0));
        check_profile(halftruck::host::crg_track(surface, surface.v_m.front() - 0.3));
        check_profile(halftruck::host::crg_band_mean(surface, surface.v_m.front(), surface.v_m.back()));
    } catch (const halftruck::host::InputError&) {
    }
    return 0;
}
