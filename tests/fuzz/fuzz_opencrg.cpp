// libFuzzer target: any bytes as an OpenCRG file. The reader either returns a
// surface whose profiles the core accepts (and whose IRI is finite or an
// InputError), or throws InputError; anything else
// (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cli/input_error.hpp"
#include "profile_check.hpp"
#include "road/opencrg/opencrg_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        // $ROAD_CRG_FILE references read the same bytes again under the name
        // given: chains of names, loops, and options replaced along them.
        const auto surface = halftruck::host::parse_crg(bytes, "fuzz.crg", [&](const std::string& path) {
            return halftruck::host::CrgFile{bytes, path};
        });
        halftruck::fuzz::check_profile(halftruck::host::crg_track(surface, 0.0), "fuzz.crg", 5.0);
        halftruck::fuzz::check_profile(halftruck::host::crg_track(surface, surface.v_m.front() - 0.3),
                                       "fuzz.crg", 5.0);
        halftruck::fuzz::check_profile(
            halftruck::host::crg_band_mean(surface, surface.v_m.front(), surface.v_m.back()), "fuzz.crg",
            5.0);
    } catch (const halftruck::host::InputError&) {
    }
    return 0;
}
