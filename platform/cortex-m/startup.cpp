// Reset and vector table for the Cortex-M targets: paint the stack (for its
// high-water mark, stack_paint.hpp), copy .data, clear .bss, turn the FPU on
// where there is one, run static constructors, call main(), and hand its result
// to the emulator as the exit status (semihosting).
#include <cstdint>

#include "semihosting.hpp"
#include "stack_paint.hpp"

// The linker script's symbols (mps2.ld, GNU ld's names): addresses, not variables.
// NOLINTBEGIN(cppcoreguidelines-avoid-non-const-global-variables,bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp)
extern "C" {
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
// NOLINTEND(cppcoreguidelines-avoid-non-const-global-variables,bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp)
int main();
void reset_handler();
void systick_handler();
}

namespace {

[[noreturn]] void fault_handler() {
    halftruck::platform::semihost_write("fault: the target trapped (hard fault or unexpected interrupt)\n");
    halftruck::platform::semihost_exit(3);
}

}  // namespace

// An image without a tick (systick.cpp) treats a SysTick exception as a fault.
extern "C" __attribute__((weak)) void systick_handler() {
    fault_handler();
}

extern "C" void reset_handler() {
    halftruck::platform::paint_stack();
    for (std::uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
    for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
#if defined(__ARM_FP)
    // CPACR: full access to coprocessors 10 and 11 (the FPU).
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): a memory-mapped register
    volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
    cpacr = cpacr | (0xFu << 20);
    __asm__ volatile("dsb\n isb" ::: "memory");
#endif
    // The linker's bounds, arrays of no known size: walked as pointers.
    // NOLINTNEXTLINE(cppcoreguidelines-pro-bounds-array-to-pointer-decay)
    for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
    halftruck::platform::semihost_exit(main());
}

// Initial stack pointer, reset, then the fifteen system exceptions.
__attribute__((section(".isr_vector"), used)) void (*const vector_table[16])() = {
    // The hardware's table starts with the stack's top, an address.
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast)
    reinterpret_cast<void (*)()>(&_estack),
    reset_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    fault_handler,
    fault_handler,
    nullptr,
    fault_handler,
    systick_handler,
};
