// libFuzzer target: any bytes as a parameter file. Either a parameter set that
// passes validation, or an InputError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli/input_error.hpp"
#include "halftruck/model/param_check.hpp"
#include "io/param_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto params = halftruck::host::parse_params(text, "fuzz.params");
        if (!halftruck::check_params(params).ok()) std::abort();  // accepted means valid
    } catch (const halftruck::host::InputError&) {
    }
    return 0;
}
