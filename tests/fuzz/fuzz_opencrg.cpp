// libFuzzer target: any bytes as an OpenCRG file. The reader either returns a
// surface whose profiles the core accepts (and whose IRI is finite or an
// InputError), or throws InputError; anything else
// (a crash, a sanitizer report, another exception) is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "halftruck/road_source.hpp"
#include "input_error.hpp"
#include "iri.hpp"
#include "opencrg_reader.hpp"

namespace {

void check_profile(const halftruck::host::RoadProfile& p) {
    const auto road = halftruck::RoadSource<double>::profile({p.distance_m.data(), p.distance_m.size()},
                                                             {p.elevation_m.data(), p.elevation_m.size()});
    if (road.check() != halftruck::RoadStatus::ok) std::abort();
    try {
        if (!std::isfinite(halftruck::host::road_iri(p, "fuzz.crg", 5.0).iri_m_per_km)) std::abort();
    } catch (const halftruck::host::InputError&) {
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        // $ROAD_CRG_FILE references read the same bytes again under the name
        // given: chains of names, loops, and options replaced along them.
        const auto surface = halftruck::host::parse_crg(bytes, "fuzz.crg", [&](const std::string& path) {
            return halftruck::host::CrgFile{bytes, path};
        });
        check_profile(halftruck::host::crg_track(surface, 0.0));
        check_profile(halftruck::host::crg_track(surface, surface.v_m.front() - 0.3));
        check_profile(halftruck::host::crg_band_mean(surface, surface.v_m.front(), surface.v_m.back()));
    } catch (const halftruck::host::InputError&) {
    }
    return 0;
}
