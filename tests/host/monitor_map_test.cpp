// The monitor with a comfort-limit map (issue 11, item 3): the tick is the
// twin, a lookup and the warning; the warnings are those of its own search (the
// hump warned before it at 32 km/h, nothing at walking pace); a map that does
// not match the route is refused as a fault and the monitor searches itself;
// a load outside the map's payloads does the same.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "../core/monitor_test_support.hpp"
#include "halftruck/monitor/comfort_monitor.hpp"
#include "map/map_builder.hpp"
#include "map/map_image.hpp"

namespace halftruck {
namespace {

using test_support::drive;
using test_support::hump;
using test_support::TestRoute;

constexpr double kHumpM = 100.0;

const TestRoute& hump_route() {
    static const TestRoute r(160.0, hump(0.06, 10.0, kHumpM));
    return r;
}

VehicleParams truck_of_mass(double kg) {
    VehicleParams p = damped_example_truck();
    p.pitch_inertia_kgm2 *= kg / p.sprung_mass_kg;
    p.sprung_mass_kg = kg;
    return p;
}

// The map of the hump route for the damped truck and a heavier one.
const std::vector<std::uint8_t>& hump_map() {
    static const std::vector<std::uint8_t> image = [] {
        host::MapBuildConfig config;
        config.payloads = {damped_example_truck(), truck_of_mass(9000.0)};
        config.features = ModelFeatures::nonlinear();
        config.threads = 2;
        return host::encode_map_image(host::build_route_map(hump_route().route, config), hump_route().route);
    }();
    return image;
}

double first_warning_x(const std::vector<MonitorOutputs>& log) {
    for (const MonitorOutputs& o : log)
        if (o.warning) return o.front_x_m;
    return std::nan("");
}

std::unique_ptr<ComfortMonitor<double>> monitor_with_map(const std::vector<std::uint8_t>& image,
                                                         const MonitorCalibration& cal) {
    static const VehicleParams truck = damped_example_truck();
    auto m = std::make_unique<ComfortMonitor<double>>();
    EXPECT_TRUE(m->initialize(truck, ModelFeatures::nonlinear(), hump_route().route, cal).ok());
    m->attach_map(image.data(), image.size());
    return m;
}

TEST(MonitorMap, WarnsAsItsOwnSearchDoesForATwinStepALookup) {
    auto with = monitor_with_map(hump_map(), kDefaultMonitorCalibration);
    ASSERT_EQ(with->map_status(), MapStatus::ok);
    auto without = test_support::monitor_on(hump_route(), kDefaultMonitorCalibration);
    const auto fast = [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 32.0; };
    const auto a = drive(*with, 16.0, fast), b = drive(*without, 16.0, fast);
    const double xa = first_warning_x(a), xb = first_warning_x(b);
    ASSERT_FALSE(std::isnan(xa)) << "no warning at 32 km/h before a 25 km/h hump, with the map";
    EXPECT_LT(xa, kHumpM);
    // The map is ready from the first tick; the search needs a few windows first.
    EXPECT_LE(xa, xb + 0.5);
    for (const auto& o : a) {
        ASSERT_TRUE(o.limit_from_map);
        ASSERT_FALSE(o.fault) << fault_reason_name(o.fault_reason);
        ASSERT_EQ(o.steps_this_tick, o.twin_steps_this_tick);  // no search at all
    }
    // The hump's limit by the spec's full search (25.3 km/h by `halftruck limit`).
    double lowest = 1e9;
    for (const auto& o : a) lowest = std::min(lowest, o.limit_ahead_kmh);
    EXPECT_NEAR(lowest, 25.3, 0.5);
    EXPECT_FALSE(a.back().warning);
}

TEST(MonitorMap, QuietAtWalkingPace) {
    auto m = monitor_with_map(hump_map(), kDefaultMonitorCalibration);
    const auto log = drive(*m, 60.0, [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 6.0; });
    EXPECT_TRUE(std::isnan(first_warning_x(log)));
}

TEST(MonitorMap, ACorruptMapIsRefusedAndTheMonitorSearchesItself) {
    std::vector<std::uint8_t> corrupt = hump_map();
    corrupt[corrupt.size() / 2] ^= 0x01;
    auto m = monitor_with_map(corrupt, kDefaultMonitorCalibration);
    EXPECT_EQ(m->map_status(), MapStatus::crc_mismatch);
    EXPECT_FALSE(m->has_map());
    const auto log = drive(*m, 16.0, [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 32.0; });
    EXPECT_LT(first_warning_x(log), kHumpM);  // its own search still warns
    for (const auto& o : log) {
        ASSERT_FALSE(o.limit_from_map);
        ASSERT_TRUE(o.fault_bits & fault_bit(FaultReason::map_refused));
    }
}

TEST(MonitorMap, AMapOfAnotherRouteIsRefused) {
    const TestRoute other(160.0, hump(0.06, 10.0, 90.0));
    static const VehicleParams truck = damped_example_truck();
    auto m = std::make_unique<ComfortMonitor<double>>();
    ASSERT_TRUE(
        m->initialize(truck, ModelFeatures::nonlinear(), other.route, kDefaultMonitorCalibration).ok());
    EXPECT_EQ(m->attach_map(hump_map().data(), hump_map().size()), MapStatus::route_checksum_mismatch);
    const auto log = drive(*m, 2.0, [](std::uint64_t, MonitorInputs& in) { in.speed_kmh = 20.0; });
    EXPECT_EQ(log.back().fault_reason, FaultReason::map_refused);
}

TEST(MonitorMap, TheLoadPicksThePayloadAndOutsideItTheMonitorSearches) {
    MonitorCalibration cal;
    cal.has_load_sensor = true;
    auto m = monitor_with_map(hump_map(), cal);
    // Between the two payloads for 4 s, then heavier than the heaviest.
    const auto log = drive(*m, 8.0, [](std::uint64_t t, MonitorInputs& in) {
        in.speed_kmh = 20.0;
        in.load_valid = true;
        in.sprung_mass_kg = t < 4000 ? 8000.0 : 12000.0;
    });
    EXPECT_TRUE(log[3999].limit_from_map);
    EXPECT_FALSE(log[3999].fault);
    EXPECT_FALSE(log[4000].limit_from_map);
    EXPECT_EQ(log[4000].fault_reason, FaultReason::load_outside_map);
    EXPECT_GT(log[4500].steps_this_tick, log[4500].twin_steps_this_tick);  // searching itself
}

}  // namespace
}  // namespace halftruck
