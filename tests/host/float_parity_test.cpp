// The core in float against the core in double, on the parity cases of the
// float/fixed issue: the paper's obstacles at 30, 60 and 90 km/h, ISO 8608 roads
// of classes A to E (500 m, seeded) at 40, 70 and 100 km/h, the Belgian-block
// track at 20 and 40 km/h, both model variants.
//
// Bars (the issue's): peak acceleration within 0.1 %, peak RCL within 0.01 dB on
// every case; every sample's acceleration within 0.1 % of the peak where every
// wheel keeps contact and no bump stop strikes, within 2 % where one does (the
// dynamics there amplify any rounding: a float state alone moves the
// acceleration by about 0.3 % of its peak within seconds).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "iso8608_road.hpp"
#include "ride_run.hpp"
#include "road_spec.hpp"

namespace halftruck::host {
namespace {

// The damped example truck: with the paper's own (0.4 % damped) truck the non-linear model
// hops chaotically over rough roads at speed, and any rounding, float or a
// different order of double operations, grows to the size of the motion itself.
const VehicleParams kTruck = damped_example_truck();

struct Series {
    std::vector<double> acc;
    double peak_acc = 0.0;
    double peak_rcl_db = 0.0;
    bool contact_lost_or_bump = false;
};

Series run(const HostRoad& road, const ModelFeatures& features, double speed_kmh, Scalar scalar) {
    RideRunConfig config;
    config.params = kTruck;
    config.features = features;
    config.speed_kmh = speed_kmh;
    config.scalar = scalar;
    Series s;
    run_ride(road, config, [&](const RideSample& sample) {
        const double a = sample.eval.comfort_acc_mps2;
        s.acc.push_back(a);
        s.peak_acc = std::max(s.peak_acc, std::fabs(a));
        s.peak_rcl_db = sample.peak_rcl_db;
        const auto& f = sample.eval.front;
        const auto& r = sample.eval.rear;
        if (f.tire == 0.0 || r.tire == 0.0 || f.bump_stop > 0.0 || r.bump_stop > 0.0)
            s.contact_lost_or_bump = true;
    });
    return s;
}

struct Case {
    std::string name;
    const HostRoad* road;
    double speed_kmh;
};

TEST(FloatParity, EveryCaseMeetsTheFloatBars) {
    std::vector<HostRoad> roads;
    roads.reserve(16);
    std::vector<Case> cases;
    for (const char* spec : {"trapezoid:height=0.1,length=0.3", "half-sine:height=0.1,length=1",
                             "half-sine:height=0.05,length=1", "half-sine:height=0.2,length=1"}) {
        roads.push_back(HostRoad::from_spec(parse_road_spec(spec)));
        for (double v : {30.0, 60.0, 90.0}) cases.push_back({spec, &roads.back(), v});
    }
    for (char c = 'A'; c <= 'E'; ++c) {
        roads.push_back(
            HostRoad::from_profile(iso8608_profile(c, 500.0, 0.05, 2026), std::string("ISO ") + c));
        for (double v : {40.0, 70.0, 100.0})
            cases.push_back({std::string("ISO 8608 class ") + c, &roads.back(), v});
    }
    roads.push_back(HostRoad::from_file(std::string(HALFTRUCK_TEST_DATA_DIR) +
                                        "/../../data/roads/belgian_block_track.csv"));
    for (double v : {20.0, 40.0}) cases.push_back({"Belgian block", &roads.back(), v});

    double worst_peak = 0.0, worst_rcl = 0.0, worst_smooth = 0.0, worst_rough = 0.0;
    for (const Case& c : cases) {
        for (const ModelFeatures& features : {ModelFeatures::linear(), ModelFeatures::nonlinear()}) {
            const Series d = run(*c.road, features, c.speed_kmh, Scalar::double_precision);
            const Series f = run(*c.road, features, c.speed_kmh, Scalar::single_precision);
            ASSERT_EQ(d.acc.size(), f.acc.size());
            const std::string what = c.name + " at " + std::to_string(c.speed_kmh) + " km/h, " +
                                     (features == ModelFeatures::linear() ? "linear" : "nonlinear");
            const double peak_error = std::fabs(f.peak_acc - d.peak_acc) / d.peak_acc;
            const double rcl_error = std::fabs(f.peak_rcl_db - d.peak_rcl_db);
            double sample_error = 0.0;
            for (std::size_t i = 0; i < d.acc.size(); ++i)
                sample_error = std::max(sample_error, std::fabs(f.acc[i] - d.acc[i]) / d.peak_acc);
            const bool rough = d.contact_lost_or_bump;
            EXPECT_LE(peak_error, 1e-3) << what;
            EXPECT_LE(rcl_error, 0.01) << what;
            EXPECT_LE(sample_error, rough ? 0.02 : 1e-3)
                << what << (rough ? " (wheel off or bump stop)" : "");
            worst_peak = std::max(worst_peak, peak_error);
            worst_rcl = std::max(worst_rcl, rcl_error);
            (rough ? worst_rough : worst_smooth) = std::max(rough ? worst_rough : worst_smooth, sample_error);
        }
    }
    std::printf(
        "float vs double over %zu cases x 2 variants: peak acceleration %.2e, peak RCL %.2e dB, "
        "per sample %.2e of the peak (contact kept), %.2e (wheel off or bump stop)\n",
        cases.size(), worst_peak, worst_rcl, worst_smooth, worst_rough);
}

}  // namespace
}  // namespace halftruck::host
