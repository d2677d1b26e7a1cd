// ARM semihosting: the console and exit status of a program on the emulator.
#pragma once

#include <cstdint>

namespace halftruck::platform {

inline int semihost_call(int operation, const void* argument) {
    register int r0 __asm__("r0") = operation;
    register const void* r1 __asm__("r1") = argument;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

inline void semihost_write(const char* text) {
    semihost_call(0x04, text);
}  // SYS_WRITE0

// SYS_EXIT_EXTENDED: "application exit" with a status the emulator returns.
[[noreturn]] inline void semihost_exit(int status) {
    const std::uint32_t block[2] = {0x20026u, static_cast<std::uint32_t>(status)};
    semihost_call(0x20, block);
    for (;;) {
    }
}

}  // namespace halftruck::platform
