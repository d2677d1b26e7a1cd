#include "cortex_m_platform.hpp"

#include "semihosting.hpp"
#include "systick.hpp"

namespace halftruck::platform {

namespace {
// MPS2 FPGA I/O: LED register, bit 0 drives the board's first user LED.
volatile std::uint32_t& fpgaio_led() {
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): a memory-mapped register
    return *reinterpret_cast<volatile std::uint32_t*>(0x40028000u);
}
}  // namespace

std::uint64_t CortexMPlatform::now_us() {
    return ticks() * (1000000u / kTickHz);  // the 64-bit count: never backwards
}

void CortexMPlatform::wait_until_us(std::uint64_t deadline_us) {
    const std::uint64_t per_tick = 1000000u / kTickHz;
    wait_for_tick((deadline_us + per_tick - 1) / per_tick);
}

void CortexMPlatform::set_warning(bool on, WarningReason /*reason*/) {
    if (on != lamp_) ++switches_;
    lamp_ = on;
    fpgaio_led() = on ? 1u : 0u;
}

void CortexMPlatform::log_line(const char* text) {
    semihost_write(text);
    semihost_write("\n");
}

}  // namespace halftruck::platform
