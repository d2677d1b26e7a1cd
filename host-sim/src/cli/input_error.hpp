// The one error type of the host side: a message that names what is wrong and
// where (file, line, field, value). main() prints it on one line and exits 2.
#pragma once

#include <stdexcept>
#include <string>

namespace halftruck::host {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace halftruck::host
