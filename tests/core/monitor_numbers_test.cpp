// The numbers of the monitor's bookkeeping (monitor_numbers.hpp): durations in
// whole microseconds, and the float build's position along the route, a
// RoadPosition advanced by float spans tick by tick.
#include "halftruck/monitor/monitor_numbers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace halftruck {
namespace {

TEST(MonitorNumbers, DurationsAreWholeMicrosecondsRoundedAndSaturating) {
    EXPECT_EQ(us_of(0.2), 200000u);
    EXPECT_EQ(us_of(2.0), 2000000u);
    EXPECT_EQ(us_of(0.0005), 500u);
    EXPECT_EQ(us_of(0.0015), 1500u);  // 0.001 + 0.0005 in double is a hair under: still 1 500
    EXPECT_EQ(us_of(0.0), 0u);
    EXPECT_EQ(us_of(-1.0), 0u);
    // A hold of "for ever" stays for ever: no wrap to a short time.
    EXPECT_EQ(us_of(1e300), UINT64_MAX / 2);
    EXPECT_EQ(us_of(__builtin_huge_val()), UINT64_MAX / 2);
    EXPECT_EQ(us_of(__builtin_nan("")), UINT64_MAX / 2);
}

TEST(MonitorNumbers, AFloatSpanMovesTheIntegerPositionByItsValue) {
    const RoadPosition x(1000.0);
    for (float span : {0.0f, 0.025f, -0.025f, 0.4f, 1.5f, -3.0f, 250.0f}) {
        const double moved = static_cast<double>(pos_plus(x, span) - x);
        // Within the float's own rounding of the span times 2^32 (24 bits), and a unit.
        EXPECT_NEAR(moved, static_cast<double>(span),
                    std::fabs(static_cast<double>(span)) * 6e-8 + 1.0 / RoadPosition::kUnitsPerM)
            << span;
    }
    // A span that is not a number does not move it; one beyond any road clamps, never wraps.
    EXPECT_EQ(pos_plus(x, __builtin_nanf("")), x);
    EXPECT_GT(pos_plus(x, 1e30f), x);
    EXPECT_LT(pos_plus(x, -1e30f), x);
    EXPECT_NEAR(static_cast<double>(pos_minus(RoadPosition(12.5), RoadPosition(10.0))), 2.5, 1e-7);
}

// The soak's figure, for the float build's way of integrating: 2 000 km at
// 90 km/h in 1 ms ticks (8e7 spans of 25 mm, each rounded to a float and then
// to 2^-32 m) ends within 1 cm a kilometre of the exact distance. The bound is
// the float span's rounding (half an ulp of 25 mm: 9.3e-10 m) at every tick,
// 3.7e-5 m a km if every one rounded the same way: 270 times inside 1 cm.
TEST(MonitorNumbers, PositionIntegratedOver2000KmStaysWithinACentimetreAKilometre) {
    const float speed_mps = static_cast<float>(90.0 / 3.6);
    const float elapsed_s = static_cast<float>(1000) * 1e-6f;
    const float span_m = speed_mps * elapsed_s;
    const std::int64_t ticks = 80000000;  // 2 000 km at 25 m/s
    RoadPosition x;
    for (std::int64_t i = 0; i < ticks; ++i) x = pos_plus(x, span_m);
    const double exact_m = 90.0 / 3.6 * 1e-3 * static_cast<double>(ticks);
    const double km = exact_m / 1000.0;
    EXPECT_NEAR(km, 2000.0, 1e-9);
    EXPECT_LT(std::fabs(static_cast<double>(x) - exact_m) / km, 0.01)
        << "drift " << (static_cast<double>(x) - exact_m) << " m over " << km << " km";
}

}  // namespace
}  // namespace halftruck
