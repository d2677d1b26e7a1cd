// Test helper: the message of the InputError that `f` throws.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "cli/input_error.hpp"

namespace halftruck::host::testing {

template <typename F>
std::string input_error_message(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError, none was thrown";
    return "";
}

}  // namespace halftruck::host::testing
