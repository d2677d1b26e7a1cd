// The core in float and in fixed point against the core in double, on the
// parity cases of the float/fixed issue (host-sim/src/ride/parity.cpp: the spec's
// obstacles at 30, 60 and 90 km/h, ISO 8608 roads of classes A to E (500 m,
// seeded) at 40, 70 and 100 km/h, the Belgian-block track at 20 and 40 km/h,
// both model variants), with the issue's bars:
//  * float: peak acceleration within 0.1 %, peak RCL within 0.01 dB on every
//    case; every sample within 0.1 % of the peak where every wheel keeps contact
//    and no bump stop strikes, within 2 % where one does (the dynamics there
//    amplify any rounding).
//  * fixed: peak within 1 %, peak RCL within 0.1 dB, comfort limit within
//    0.5 km/h; samples within 1 % (contact kept) and 5 % (otherwise); zero
//    saturations.
//  * both: ISO 2631-1's aw, MTVV and VDV (Wk) within 0.1 % of double's.
// The truck is the damped example truck: with the paper's 0.4 %-damped truck
// the non-linear model hops chaotically over rough roads at speed, and any
// rounding, even another order of double operations, grows to the size of the
// motion itself (docs/fixed-point.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "ride/parity.hpp"
#include "ride/quantities_table.hpp"

namespace halftruck::host {
namespace {

std::string what(const ParityCase& c) {
    return c.road + " at " + std::to_string(c.speed_kmh) + " km/h, " + (c.linear ? "linear" : "nonlinear") +
           (c.contact_lost_or_bump ? " (wheel off or bump stop)" : "");
}

// One test, one run of the whole set (a minute of sanitized work; ctest runs
// each test in its own process, so separate tests would repeat it).
TEST(ScalarParity, FloatAndFixedMeetTheIssuesBarsOnEveryCase) {
    const auto roads =
        parity_roads(std::string(HALFTRUCK_TEST_DATA_DIR) + "/../../data/roads/belgian_block_track.csv");
    const ParityReport report = run_parity(roads, true);

    // 4 obstacles x 3 speeds + 5 ISO classes x 3 speeds + Belgian block x 2, in two variants.
    EXPECT_EQ(report.cases.size(), std::size_t{(12 + 15 + 2) * 2});
    for (const ParityCase& c : report.cases) {
        EXPECT_LE(c.single.peak_acc, kFloatPeakBar) << "float, " << what(c);
        EXPECT_LE(c.single.peak_rcl_db, kFloatRclBarDb) << "float, " << what(c);
        EXPECT_LE(c.single.sample_acc, c.contact_lost_or_bump ? kFloatRoughBar : kFloatSmoothBar)
            << "float, " << what(c);
        EXPECT_LE(c.fixed.peak_acc, kFixedPeakBar) << "fixed, " << what(c);
        EXPECT_LE(c.fixed.peak_rcl_db, kFixedRclBarDb) << "fixed, " << what(c);
        EXPECT_LE(c.fixed.sample_acc, c.contact_lost_or_bump ? kFixedRoughBar : kFixedSmoothBar)
            << "fixed, " << what(c);
        EXPECT_EQ(c.fixed.saturations, 0u) << "fixed, " << what(c);
        // ISO 2631-1's measures of the same runs (issue 12: weighted RMS within 0.1 %).
        for (const auto& [name, e] : {std::pair{"float", c.single}, std::pair{"fixed", c.fixed}}) {
            EXPECT_LE(e.aw, kIsoMeasureBar) << name << " aw, " << what(c);
            EXPECT_LE(e.mtvv, kIsoMeasureBar) << name << " MTVV, " << what(c);
            EXPECT_LE(e.vdv, kIsoMeasureBar) << name << " VDV, " << what(c);
        }
        EXPECT_GT(c.aw_mps2, 0.0) << what(c);  // measured at all
    }

    ASSERT_FALSE(report.limits.empty());
    int found = 0;
    for (const ParityLimit& l : report.limits) {
        const std::string name = l.road + (l.linear ? ", linear" : ", nonlinear");
        EXPECT_LE(std::fabs(l.fixed_kmh - l.double_kmh), kFixedLimitBarKmh) << "limit, " << name;
        EXPECT_EQ(l.fixed_saturations, 0u) << "limit, " << name;
        found += l.status == "found";
    }
    // The comparison means something only where a limit lies inside the range.
    EXPECT_GE(found, 6);

    // docs/fixed-point.md's table: every quantity stays within half its format's
    // range on these roads (the other half is headroom for harsher roads).
    for (const QuantityRange& q : quantity_ranges(report.peaks)) {
        EXPECT_GT(q.peak, 0.0) << q.name;  // measured at all
        EXPECT_LE(q.peak, 0.5 * q.range) << q.name;
    }
    const ParitySummary s = summarize(report);
    std::printf(
        "float vs double: peak %.2e, RCL %.2e dB, samples %.2e (contact) %.2e (off/bump), limit %.2f km/h\n"
        "fixed vs double: peak %.2e, RCL %.2e dB, samples %.2e (contact) %.2e (off/bump), limit %.2f km/h, "
        "%llu saturations\n%s",
        s.float_peak, s.float_rcl_db, s.float_smooth, s.float_rough, s.float_limit_kmh, s.fixed_peak,
        s.fixed_rcl_db, s.fixed_smooth, s.fixed_rough, s.fixed_limit_kmh,
        static_cast<unsigned long long>(s.fixed_saturations), quantity_ranges_text(report.peaks).c_str());
}

}  // namespace
}  // namespace halftruck::host
