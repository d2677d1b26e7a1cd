// Peaks and event counts of one run, gathered sample by sample.
#pragma once

#include <cstdint>

#include "ride/ride_run.hpp"

namespace halftruck::host {

struct AxleSummary {
    std::uint64_t liftoff_samples = 0;    // samples with the tire force exactly zero
    std::uint64_t bump_stop_samples = 0;  // samples with the bump stop pressed
    double peak_travel_m = 0.0;           // largest suspension compression from static
    double peak_rebound_m = 0.0;          // largest extension from static (positive)
    double peak_tire_force_n = 0.0;
    double min_tire_force_n = 0.0;
};

class RideSummary {
public:
    void add(const RideSample& sample);

    double peak_acc_mps2 = 0.0;  // largest |comfort-point acceleration|
    double peak_acc_time_s = 0.0;
    double peak_z_m = 0.0;        // largest |body bounce|
    double peak_theta_rad = 0.0;  // largest |pitch|
    double peak_zf_m = 0.0;
    double peak_zr_m = 0.0;
    AxleSummary front{};
    AxleSummary rear{};
    std::uint64_t samples = 0;
    double peak_rcl_db = 0.0;     // largest running-RMS level
    double overall_rcl_db = 0.0;  // level of the RMS over the whole run
    IsoSample iso{};              // ISO 2631-1's measures over the whole run (NaN: none)

private:
    static void add_axle(AxleSummary& s, const AxleForces<double>& f, double wheel_mass_kg, bool first);
};

}  // namespace halftruck::host
