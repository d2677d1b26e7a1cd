// Prints the stack's high-water mark (stack_paint.hpp) and says whether it kept
// clear of the stack's bottom by at least `margin` bytes.
#pragma once

#include <cstddef>

#include "semihosting.hpp"
#include "stack_paint.hpp"
#include "target_text.hpp"

namespace halftruck::selftest {

inline bool report_stack(std::size_t margin) {
    const std::size_t used = platform::stack_used_bytes(), size = platform::stack_size_bytes();
    const bool ok = used + margin <= size;
    platform::semihost_write(Line()
                                 .text(ok ? "ok   " : "FAIL ")
                                 .text("stack: ")
                                 .integer(static_cast<std::int64_t>(used))
                                 .text(" bytes used at most, of ")
                                 .integer(static_cast<std::int64_t>(size))
                                 .text(" (bar: ")
                                 .integer(static_cast<std::int64_t>(margin))
                                 .text(" bytes left)\n")
                                 .c_str());
    return ok;
}

}  // namespace halftruck::selftest
