// A stretch of exactly 2 * turns instructions (subs, bne per turn): under QEMU's
// -icount shift=0 that is 2 * turns nanoseconds of virtual time.
#pragma once

#include <cstdint>

namespace halftruck::selftest {

inline void busy_instructions(std::uint32_t turns) {
    __asm__ volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(turns)::"cc");
}

}  // namespace halftruck::selftest
