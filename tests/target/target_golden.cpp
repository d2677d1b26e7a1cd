// Writes the golden vectors of the target self-tests (golden_vectors.hpp): the
// host's float and fixed-point runs of every case, printed with enough digits
// to read back (float: 9 significant digits; fixed: 17, so exact).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include "map/map_builder.hpp"
#include "map/map_image.hpp"
#include "monitor_app.hpp"
#include "selftest_cases.hpp"

namespace {

using namespace halftruck;
using namespace halftruck::selftest;

template <typename S>
void print_scalar(const char* suffix, const char* digits) {
    auto sim = std::make_unique<RideSimulation<S>>();
    double traces[kTraceCaseCount][kTraceMax] = {};
    int counts[kTraceCaseCount] = {};
    std::printf("inline constexpr int kGoldenCount%s[kTraceCaseCount] = {", suffix);
    for (int c = 0; c < kTraceCaseCount; ++c) {
        counts[c] = selftest::trace(selftest::kTraceCases[c], *sim, traces[c]);
        std::printf("%s%d", c ? ", " : "", counts[c]);
    }
    std::printf("};\n\ninline constexpr double kGoldenTrace%s[kTraceCaseCount][kTraceMax] = {\n", suffix);
    for (int c = 0; c < kTraceCaseCount; ++c) {
        std::printf("    {");
        for (int i = 0; i < counts[c]; ++i) {
            std::printf(i ? ", " : "");
            std::printf(digits, traces[c][i]);
        }
        std::printf("},\n");
    }
    auto search = std::make_unique<ComfortLimitSearch<S, 1000>>();
    std::printf("};\n\ninline constexpr double kGoldenHumpLimitKmh%s = ", suffix);
    std::printf(digits, selftest::hump_limit_kmh(*search));
    std::printf(";\n\n");
}

// The firmware's route: the hump in 0.1 mm counts.
std::vector<std::int16_t> route_counts() {
    std::vector<std::int16_t> c(kRouteSamples);
    for (std::size_t i = 0; i < kRouteSamples; ++i) {
        const double x = kRouteSpacingM * static_cast<double>(i);
        double z = 0.0;
        if (x >= kHumpStartM && x <= kHumpStartM + kHumpLengthM)
            z = kHumpHeightM * std::sin(3.14159265358979323846 * (x - kHumpStartM) / kHumpLengthM);
        c[i] = static_cast<std::int16_t>(std::lround(z / kRouteQuantumM));
    }
    return c;
}

// The firmware route's comfort-limit map, as `halftruck map` builds it (the
// spec's full search, one payload: the damped truck).
std::vector<std::uint8_t> route_map(const std::int16_t* counts) {
    const CompactRoute route = monitor_route(counts);
    host::MapBuildConfig config;
    config.payloads = {damped_example_truck()};
    config.features = ModelFeatures::nonlinear();
    config.calibration = kFirmwareCalibration;
    return host::encode_map_image(host::build_route_map(route, config), route);
}

// The ISO drive (iso): the ISO calibration with the accelerometer, offered the
// RCL's map, which it must refuse (and search on board).
template <typename S>
void print_monitor(const char* suffix, const char* digits, const std::int16_t* counts,
                   const std::vector<std::uint8_t>* map = nullptr, bool iso = false) {
    auto digest = std::make_unique<MonitorDigest>();
    DigestRecorder recorder(*digest);
    SimulatedPlatform platform(recorder, iso);
    auto app = std::make_unique<MonitorApp<S>>(platform, counts);
    const bool ok = app->initialize(map ? map->data() : nullptr, map ? map->size() : 0,
                                    iso ? kFirmwareIsoCalibration : kFirmwareCalibration);
    if (!ok && !(iso && app->map_status() == MapStatus::metric_mismatch))
        std::fprintf(stderr, "the monitor did not initialise\n");
    while (app->step()) {
    }
    digest->overruns = app->loop().overruns();
    const MonitorDigest& d = *digest;
    const auto list = [&](const char* name, auto get, int n, const char* format) {
        std::printf("    /* %s */ {", name);
        for (int i = 0; i < n; ++i) {
            std::printf(i ? ", " : "");
            std::printf(format, get(i));
        }
        std::printf("},\n");
    };
    std::printf("inline constexpr MonitorDigest kGoldenMonitor%s = {\n    %d,\n", suffix, d.events);
    list(
        "event_tick", [&](int i) { return static_cast<unsigned>(d.event_tick[i]); }, d.events, "%uu");
    list(
        "event_kind", [&](int i) { return static_cast<unsigned>(d.event_kind[i]); }, d.events, "%u");
    list(
        "event_x_m", [&](int i) { return d.event_x_m[i]; }, d.events, digits);
    std::printf("    %d,\n", d.samples);
    list(
        "predicted_acc", [&](int i) { return d.predicted_acc[i]; }, d.samples, digits);
    list(
        "limit_kmh", [&](int i) { return d.limit_kmh[i]; }, d.samples, digits);
    list(
        "limit_state", [&](int i) { return static_cast<unsigned>(d.limit_state[i]); }, d.samples, "%u");
    std::printf(
        "    %lluu, %lluu, %uu, %lluu, %lluu, %lluu};\n\n", static_cast<unsigned long long>(d.total_steps),
        static_cast<unsigned long long>(d.windows_searched), static_cast<unsigned>(d.max_steps_per_tick),
        static_cast<unsigned long long>(d.overruns), static_cast<unsigned long long>(d.map_ticks),
        static_cast<unsigned long long>(d.measured_iso_ticks));
}

}  // namespace

int main() {
    std::printf(
        "// Generated by halftruck_target_golden from selftest_cases.hpp: the host's float\n"
        "// and fixed-point runs. Regenerate with\n"
        "// build/host/bin/halftruck_target_golden > tests/target/golden_vectors.hpp\n"
        "#pragma once\n\n#include <cstdint>\n\n#include \"monitor_app.hpp\"\n#include "
        "\"selftest_cases.hpp\"\n\n// clang-format off\nnamespace "
        "halftruck::selftest {\n\n");
    print_scalar<float>("Float", "%.9g");
    print_scalar<TargetFixed>("Fixed", "%.17g");
    const std::vector<std::int16_t> counts = route_counts();
    std::printf("// The firmware's route (monitor_app.hpp), 0.1 mm counts: in flash on the ECU.\n");
    std::printf("inline constexpr std::int16_t kMonitorRouteCounts[kRouteSamples] = {");
    for (std::size_t i = 0; i < counts.size(); ++i)
        std::printf("%s%d", i ? (i % 20 ? ", " : ",\n    ") : "", counts[i]);
    std::printf("};\n\n");
    print_monitor<float>("Float", "%.9g", counts.data());
    print_monitor<TargetFixed>("Fixed", "%.17g", counts.data());
    const std::vector<std::uint8_t> map = route_map(counts.data());
    std::printf("// The route's comfort-limit map (halftruck map, docs/map.md): in flash beside it.\n");
    std::printf("inline constexpr std::size_t kMonitorMapBytes = %zu;\n", map.size());
    std::printf("inline constexpr std::uint8_t kMonitorMap[kMonitorMapBytes] = {");
    for (std::size_t i = 0; i < map.size(); ++i)
        std::printf("%s%u", i ? (i % 20 ? ", " : ",\n    ") : "", static_cast<unsigned>(map[i]));
    std::printf("};\n\n");
    print_monitor<float>("MapFloat", "%.9g", counts.data(), &map);
    print_monitor<TargetFixed>("MapFixed", "%.17g", counts.data(), &map);
    std::printf(
        "// The ISO 2631-1 drive: the monitor judging by the MTVV, with the accelerometer's burst,\n"
        "// offered the RCL's map above (refused: metric_mismatch).\n");
    print_monitor<float>("IsoFloat", "%.9g", counts.data(), &map, true);
    print_monitor<TargetFixed>("IsoFixed", "%.17g", counts.data(), &map, true);
    std::printf("}  // namespace halftruck::selftest\n// clang-format on\n");
    return 0;
}
