// libFuzzer target: any bytes as a profiler's plain text export. The reader
// either returns columns whose profiles the core accepts (and whose IRI is a
// finite number or an InputError), or throws InputError; anything else
// (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cli/input_error.hpp"
#include "profile_check.hpp"
#include "road/profile_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        const auto file = halftruck::host::parse_profile_text(bytes, "fuzz.txt");
        for (std::size_t c = 0; c < file.names.size(); ++c) {
            const auto p = halftruck::host::profile_text_channel(file, std::to_string(c + 1));
            halftruck::fuzz::check_profile(p, "fuzz.txt", 10.0);
        }
    } catch (const halftruck::host::InputError&) {
    }
    return 0;
}
