// libFuzzer target: any bytes as an ERD profilometer file. A line "--BIN--"
// splits the input: what follows is the binary part (the .bin beside it).
// The reader either returns channels whose profiles the core accepts (and
// whose IRI is a finite number or an InputError), or throws InputError;
// anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cli/input_error.hpp"
#include "profile_check.hpp"
#include "road/erd_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    const std::string marker = "\n--BIN--\n";
    const std::size_t split = bytes.find(marker);
    const std::string header = bytes.substr(0, split == std::string::npos ? bytes.size() : split + 1);
    const std::string binary =
        split == std::string::npos ? std::string() : bytes.substr(split + marker.size());
    try {
        const auto erd =
            halftruck::host::parse_erd(header, "fuzz.erd", [&](const std::string&) { return binary; });
        for (std::size_t c = 0; c < erd.names.size(); ++c)
            halftruck::fuzz::check_profile(halftruck::host::erd_profile(erd, std::to_string(c + 1)),
                                           "fuzz.erd", 10.0);
    } catch (const halftruck::host::InputError&) {
    }
    return 0;
}
