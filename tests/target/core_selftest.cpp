// The core on the emulated ECU (Cortex-M4F or Cortex-M3), in float: the host's
// golden runs again, compared sample by sample; then the stack's high-water
// mark against its size. The result is the emulator's exit status.
//
// Tolerances: both sides round every float operation the same way (IEEE single,
// no fused multiply-add: -std=c++17 turns contraction off); only sinf and cosf
// come from different libraries (newlib here, glibc on the host) and may differ
// in the last bit. Where every wheel keeps contact that stays below 1e-5 of the
// peak; where wheels leave the road the dynamics amplify it, and the float
// parity bar of 2 % of the peak applies.
#include "golden_vectors.hpp"
#include "selftest_cases.hpp"
#include "semihosting.hpp"
#include "stack_report.hpp"
#include "target_config.hpp"
#include "target_text.hpp"

namespace {

using halftruck::platform::semihost_write;

// Static: the simulation and the search live in static storage, as they would in
// firmware (in .data: their members have initial values).
using halftruck::selftest::TargetScalar;
halftruck::RideSimulation<TargetScalar> g_sim;
halftruck::ComfortLimitSearch<TargetScalar, 1000> g_search;

// The self-test fails if its deepest stack use comes closer than this to the
// stack's bottom (the linker script's __stack_size).
constexpr std::size_t kStackMarginBytes = 512;

double magnitude(double v) {
    return v < 0 ? -v : v;
}

int check_trace(int c, double tolerance_ppm) {
    using namespace halftruck::selftest;
    double got[kTraceMax] = {};
    const int count = trace(kTraceCases[c], g_sim, got);
    if (count != kGoldenCountFloat[c]) {
        semihost_write(Line()
                           .text("FAIL ")
                           .text(kTraceCases[c].name)
                           .text(": sample count ")
                           .integer(count)
                           .text(", host ")
                           .integer(kGoldenCountFloat[c])
                           .text("\n")
                           .c_str());
        return 1;
    }
    double peak = 0.0, worst = 0.0;
    for (int i = 0; i < count; ++i)
        peak = magnitude(kGoldenTraceFloat[c][i]) > peak ? magnitude(kGoldenTraceFloat[c][i]) : peak;
    for (int i = 0; i < count; ++i) {
        const double e = magnitude(got[i] - kGoldenTraceFloat[c][i]) / peak * 1e6;
        worst = e > worst ? e : worst;
    }
    const bool ok = worst <= tolerance_ppm;
    semihost_write(Line()
                       .text(ok ? "ok   " : "FAIL ")
                       .text(kTraceCases[c].name)
                       .text(": worst sample ")
                       .decimal(worst, 3)
                       .text(" ppm of the peak (bar ")
                       .decimal(tolerance_ppm, 0)
                       .text(" ppm)\n")
                       .c_str());
    return ok ? 0 : 1;
}

}  // namespace

int main() {
    using namespace halftruck::selftest;
    semihost_write(Line()
                       .text("halftruck core self-test, ")
                       .text(kTargetScalarName)
                       .text(" on ")
                       .text(kTargetCpuName)
                       .text("\n")
                       .c_str());
    int failures = check_trace(0, 10.0) + check_trace(1, 20000.0);  // 1e-5 and 2 % of the peak
    const double limit = hump_limit_kmh(g_search);
    const bool limit_ok = limit == kGoldenHumpLimitKmhFloat;
    semihost_write(Line()
                       .text(limit_ok ? "ok   " : "FAIL ")
                       .text("comfort limit of the gentle hump: ")
                       .decimal(limit, 4)
                       .text(" km/h (host ")
                       .decimal(kGoldenHumpLimitKmhFloat, 4)
                       .text(")\n")
                       .c_str());
    failures += limit_ok ? 0 : 1;
    failures += report_stack(kStackMarginBytes) ? 0 : 1;
    semihost_write(failures == 0 ? "PASS\n" : "FAILED\n");
    return failures;
}
