// The parity cases of the float/fixed-point issue and their measurement: each
// case run in double, float and fixed point, the two narrow scalars compared
// against double. Shared by `halftruck parity` and the parity test, so the tool
// prints exactly what the test asserts.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "halftruck/model/model_features.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "ride/ride_run.hpp"
#include "road/host_road.hpp"

namespace halftruck::host {

// One road of the parity set and the speeds it is run at.
struct ParityRoad {
    std::string name;
    std::unique_ptr<HostRoad> road;
    std::vector<double> speeds_kmh;  // empty: a road for the comfort limit only
};

// The cases: the spec's obstacles at 30, 60, 90 km/h; ISO 8608 classes A
// to E (500 m, seed 2026) at 40, 70, 100 km/h; the Belgian-block track at 20 and
// 40 km/h. belgian_csv is the bundled track (data/roads/belgian_block_track.csv).
// Most of these are over the limit at 5 km/h already (the damped truck on the
// paper's obstacles), so two roads are added whose limits lie mid-range, for the
// comfort-limit comparison only: a gentle hump and a long speed table.
std::vector<ParityRoad> parity_roads(const std::string& belgian_csv);

// How far one scalar's run is from double's, on one case.
struct ScalarError {
    double peak_acc = 0.0;          // |peak - peak_double| / peak_double
    double peak_rcl_db = 0.0;       // |peak RCL - double's|
    double sample_acc = 0.0;        // max |a - a_double| / peak_double over every sample
    double aw = 0.0;                // ISO 2631-1 (Wk): |aw - aw_double| / aw_double
    double mtvv = 0.0;              // the same of the MTVV
    double vdv = 0.0;               // the same of the VDV
    std::uint64_t saturations = 0;  // fixed point only
};

struct ParityCase {
    std::string road;
    double speed_kmh = 0.0;
    bool linear = false;
    bool contact_lost_or_bump = false;  // in the double run: a wheel off the road or a bump stop
    double peak_acc_mps2 = 0.0;         // double's
    double peak_rcl_db = 0.0;           // double's
    double aw_mps2 = 0.0;               // double's ISO 2631-1 weighted RMS
    ScalarError single{};
    ScalarError fixed{};
};

// The comfort limit of one road and variant in each scalar.
struct ParityLimit {
    std::string road;
    bool linear = false;
    double double_kmh = 0.0, float_kmh = 0.0, fixed_kmh = 0.0;
    std::string status;  // double's: found, above_range, below_range
    std::uint64_t fixed_saturations = 0;
};

// The largest magnitude of each kind of quantity over every double run: what
// the fixed-point formats must hold (quantities.hpp).
struct QuantityPeaks {
    double length_m = 0.0;      // state, travels, tire compressions, road heights
    double ratio = 0.0;         // pitch angle (sin and cos are at most 1)
    double velocity_mps = 0.0;  // state velocities, pitch rate, truck speed, tire compression rates
    double accel_mps2 = 0.0;    // every force per mass, every rate of a velocity
    double slope = 0.0;         // road slope
    double acc_square = 0.0;    // the comfort acceleration squared
};

struct ParityReport {
    std::vector<ParityCase> cases;
    std::vector<ParityLimit> limits;
    QuantityPeaks peaks{};
};

// Runs every case in both model variants, and (with_limits) the comfort limit of
// every road in every scalar. The truck is the damped example truck: the paper's
// 0.4 %-damped truck hops chaotically on rough roads at speed, where any rounding
// (even another order of double operations) grows to the size of the motion.
ParityReport run_parity(const std::vector<ParityRoad>& roads, bool with_limits);

// The bars, and the worst figures of a report.
struct ParitySummary {
    double float_peak = 0.0, float_rcl_db = 0.0, float_smooth = 0.0, float_rough = 0.0, float_limit_kmh = 0.0;
    double fixed_peak = 0.0, fixed_rcl_db = 0.0, fixed_smooth = 0.0, fixed_rough = 0.0, fixed_limit_kmh = 0.0;
    std::uint64_t fixed_saturations = 0;
    // ISO 2631-1's measures (Wk), worst relative error over every case.
    double float_aw = 0.0, float_mtvv = 0.0, float_vdv = 0.0;
    double fixed_aw = 0.0, fixed_mtvv = 0.0, fixed_vdv = 0.0;
};
ParitySummary summarize(const ParityReport& report);

inline constexpr double kFloatPeakBar = 1e-3, kFloatRclBarDb = 0.01, kFloatSmoothBar = 1e-3,
                        kFloatRoughBar = 0.02;
inline constexpr double kFixedPeakBar = 1e-2, kFixedRclBarDb = 0.1, kFixedSmoothBar = 1e-2,
                        kFixedRoughBar = 0.05, kFixedLimitBarKmh = 0.5;
// ISO 2631-1's issue: float and fixed point within 0.1 % of double's weighted
// RMS; MTVV and VDV, a maximum and a fourth-power sum of the same weighted
// signal, are held to the same bar.
inline constexpr double kIsoMeasureBar = 1e-3;

}  // namespace halftruck::host
