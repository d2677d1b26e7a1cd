// ride_end_figures (ride_run.hpp), a sweep's point without a sample a step,
// against run_ride's samples folded as a sweep folded them before: the largest
// |comfort acceleration| (std::max from 0) and the last sample's levels and
// ISO 2631-1 measures. Bit for bit in every scalar and by either metric, with
// the short rings (a 1 s window) and the host's long ones (a 5 s window past
// the short rings' 4 000 entries): the same run, so no tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "ride/ride_run.hpp"
#include "road/road_spec.hpp"

namespace halftruck::host {
namespace {

// A NaN (the ISO measures a step cannot carry) equals itself too.
bool end_same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

struct EndFolded {
    double peak_acc_mps2 = 0.0;
    RideSample last{};
    RideRunInfo info{};
};

EndFolded end_folded_run(const HostRoad& road, const RideRunConfig& config) {
    EndFolded f;
    f.info = run_ride(road, config, [&](const RideSample& s) {
        f.peak_acc_mps2 = std::max(f.peak_acc_mps2, std::fabs(s.eval.comfort_acc_mps2));
        f.last = s;
    });
    return f;
}

TEST(RideEndFigures, AreTheRunsSamplesFoldedBitForBit) {
    const HostRoad hump = HostRoad::from_spec(parse_road_spec("half-sine:height=0.06,length=10"));
    const HostRoad bump = HostRoad::from_spec(parse_road_spec("trapezoid:height=0.08,length=3.5"));
    int compared = 0;
    for (const HostRoad* road : {&hump, &bump})
        for (Scalar scalar : {Scalar::double_precision, Scalar::single_precision, Scalar::fixed_point})
            for (ComfortMetric metric : {ComfortMetric::rcl, ComfortMetric::iso2631})
                for (double tau_s : {1.0, 5.0})
                    for (double speed_kmh : {12.0, 45.0}) {
                        RideRunConfig config;
                        config.params = damped_example_truck();
                        config.scalar = scalar;
                        config.metric = metric;
                        config.tau_s = tau_s;
                        config.speed_kmh = speed_kmh;
                        SCOPED_TRACE(road->description() + ", " + scalar_name(scalar) + ", tau " +
                                     std::to_string(tau_s) + " s, " + std::to_string(speed_kmh) + " km/h" +
                                     (metric == ComfortMetric::iso2631 ? ", iso2631" : ""));
                        const EndFolded want = end_folded_run(*road, config);
                        const RideEndFigures got = ride_end_figures(*road, config);
                        EXPECT_TRUE(end_same_bits(got.peak_acc_mps2, want.peak_acc_mps2));
                        EXPECT_TRUE(end_same_bits(got.peak_rcl_db, want.last.peak_rcl_db));
                        EXPECT_TRUE(end_same_bits(got.overall_rcl_db, want.last.overall_rcl_db));
                        EXPECT_TRUE(
                            end_same_bits(got.iso.weighted_acc_mps2, want.last.iso.weighted_acc_mps2));
                        EXPECT_TRUE(end_same_bits(got.iso.running_rms_mps2, want.last.iso.running_rms_mps2));
                        EXPECT_TRUE(end_same_bits(got.iso.aw_mps2, want.last.iso.aw_mps2));
                        EXPECT_TRUE(end_same_bits(got.iso.mtvv_mps2, want.last.iso.mtvv_mps2));
                        EXPECT_TRUE(end_same_bits(got.iso.vdv_mps175, want.last.iso.vdv_mps175));
                        EXPECT_TRUE(end_same_bits(got.iso.crest_factor, want.last.iso.crest_factor));
                        EXPECT_EQ(got.info.steps, want.info.steps);
                        EXPECT_EQ(got.info.saturations, want.info.saturations);
                        EXPECT_GT(got.peak_acc_mps2, 0.0);  // the obstacle moved the truck
                        ++compared;
                    }
    EXPECT_EQ(compared, 48);
}

TEST(RideEndFigures, RefuseWhatRunRideRefusesWithItsMessage) {
    const HostRoad hump = HostRoad::from_spec(parse_road_spec("half-sine:height=0.06,length=10"));
    RideRunConfig config;
    config.params = damped_example_truck();
    config.speed_kmh = 30.0;
    config.tau_s = 0.0;  // a window of no step
    std::string want, got;
    try {
        run_ride(hump, config, [](const RideSample&) {});
    } catch (const std::exception& e) {
        want = e.what();
    }
    try {
        ride_end_figures(hump, config);
    } catch (const std::exception& e) {
        got = e.what();
    }
    EXPECT_NE(want.find("--tau 0"), std::string::npos) << want;
    EXPECT_EQ(got, want);
}

}  // namespace
}  // namespace halftruck::host
