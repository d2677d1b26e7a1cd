// The main stack's high-water mark: the reset handler paints the whole stack
// with a pattern (paint_stack), and stack_used_bytes() later finds the deepest
// byte that no longer holds it. The stack is the linker script's .stack section
// (_sstack .. _estack, __stack_size bytes); it grows down from _estack.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" {
extern std::uint32_t _sstack, _estack;
}

namespace halftruck::platform {

inline constexpr std::uint32_t kStackPaint = 0x5AC3A55Cu;

// Paints from the bottom of the stack up to the current stack pointer (the
// words above it are the caller's frame). Called once, first thing at reset.
__attribute__((always_inline)) inline void paint_stack() {
    const std::uint32_t* sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    for (std::uint32_t* p = &_sstack; p < sp; ++p) *p = kStackPaint;
}

inline std::size_t stack_size_bytes() {
    return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(&_estack) -
                                    reinterpret_cast<std::uintptr_t>(&_sstack));
}

// Bytes of stack ever used since reset: from the top of the stack down to the
// deepest byte that differs from the paint. Only if the deepest bytes ever
// written happen to equal the paint's own does the figure read low (by them);
// a stack used to its bottom reads as its size.
inline std::size_t stack_used_bytes() {
    const auto* bottom = reinterpret_cast<const volatile std::uint8_t*>(&_sstack);
    const auto* top = reinterpret_cast<const volatile std::uint8_t*>(&_estack);
    const auto* p = bottom;
    while (p < top &&
           p[0] == static_cast<std::uint8_t>(kStackPaint >> (8 * (reinterpret_cast<std::uintptr_t>(p) % 4))))
        ++p;
    return static_cast<std::size_t>(top - p);
}

}  // namespace halftruck::platform
