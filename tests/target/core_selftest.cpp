// The core on the emulated ECU (float on the Cortex-M4F, fixed point on the
// Cortex-M3): the host's golden runs again, compared sample by sample; then the
// stack's high-water mark against its size. The result is the emulator's exit
// status.
//
// Tolerances. Fixed point: none, bit for bit; integer arithmetic is the same on
// every machine, and the few double operations (positions along the road, the
// conversions into the formats) are IEEE double on both sides, soft-float here.
// Float: both sides round every float operation the same way (IEEE single, no
// fused multiply-add: -std=c++17 turns contraction off); only sinf and cosf come
// from different libraries (newlib here, glibc on the host) and may differ in the
// last bit. Where every wheel keeps contact that stays below 1e-5 of the peak;
// where wheels leave the road the dynamics amplify it, and the float parity bar
// of 2 % of the peak applies.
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

#if defined(HALFTRUCK_TARGET_SCALAR_FIXED)
const auto& kGoldenCount = halftruck::selftest::kGoldenCountFixed;
const auto& kGoldenTrace = halftruck::selftest::kGoldenTraceFixed;
constexpr double kGoldenHumpLimitKmh = halftruck::selftest::kGoldenHumpLimitKmhFixed;
constexpr double kSmoothBarPpm = 0.0, kRoughBarPpm = 0.0;  // bit for bit
#else
const auto& kGoldenCount = halftruck::selftest::kGoldenCountFloat;
const auto& kGoldenTrace = halftruck::selftest::kGoldenTraceFloat;
constexpr double kGoldenHumpLimitKmh = halftruck::selftest::kGoldenHumpLimitKmhFloat;
constexpr double kSmoothBarPpm = 10.0, kRoughBarPpm = 20000.0;  // 1e-5 and 2 % of the peak
#endif

double magnitude(double v) {
    return v < 0 ? -v : v;
}

int check_trace(int c, double tolerance_ppm) {
    using namespace halftruck::selftest;
    double got[kTraceMax] = {};
    const int count = trace(kTraceCases[c], g_sim, got);
    if (count != kGoldenCount[c]) {
        semihost_write(Line()
                           .text("FAIL ")
                           .text(kTraceCases[c].name)
                           .text(": sample count ")
                           .integer(count)
                           .text(", host ")
                           .integer(kGoldenCount[c])
                           .text("\n")
                           .c_str());
        return 1;
    }
    double peak = 0.0, worst = 0.0;
    for (int i = 0; i < count; ++i)
        peak = magnitude(kGoldenTrace[c][i]) > peak ? magnitude(kGoldenTrace[c][i]) : peak;
    for (int i = 0; i < count; ++i) {
        const double e = magnitude(got[i] - kGoldenTrace[c][i]) / peak * 1e6;
        worst = e > worst ? e : worst;
    }
    bool exact = true;
    for (int i = 0; i < count; ++i) exact = exact && got[i] == kGoldenTrace[c][i];
    const bool ok = tolerance_ppm == 0.0 ? exact : worst <= tolerance_ppm;
    Line line;
    line.text(ok ? "ok   " : "FAIL ").text(kTraceCases[c].name).text(": worst sample ").decimal(worst, 3);
    if (tolerance_ppm == 0.0)
        line.text(" ppm of the peak (bar: bit for bit, ").text(exact ? "equal" : "differs").text(")\n");
    else
        line.text(" ppm of the peak (bar ").decimal(tolerance_ppm, 0).text(" ppm)\n");
    semihost_write(line.c_str());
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
    int failures =
        check_trace(0, kSmoothBarPpm) + check_trace(1, kRoughBarPpm) + check_trace(2, kSmoothBarPpm);
    const double limit = hump_limit_kmh(g_search);
    const bool limit_ok = limit == kGoldenHumpLimitKmh;
    semihost_write(Line()
                       .text(limit_ok ? "ok   " : "FAIL ")
                       .text("comfort limit of the gentle hump: ")
                       .decimal(limit, 4)
                       .text(" km/h (host ")
                       .decimal(kGoldenHumpLimitKmh, 4)
                       .text(")\n")
                       .c_str());
    failures += limit_ok ? 0 : 1;
    failures += report_stack(kStackMarginBytes) ? 0 : 1;
    semihost_write(failures == 0 ? "PASS\n" : "FAILED\n");
    return failures;
}
