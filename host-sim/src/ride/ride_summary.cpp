#include "ride/ride_summary.hpp"

#include <algorithm>
#include <cmath>

namespace halftruck::host {

void RideSummary::add_axle(AxleSummary& s, const AxleForces<double>& f, double wheel_mass_kg, bool first) {
    const double tire_n = f.tire * wheel_mass_kg;
    if (f.tire == 0.0) ++s.liftoff_samples;
    if (f.bump_stop > 0.0) ++s.bump_stop_samples;
    s.peak_travel_m = std::max(s.peak_travel_m, f.suspension_travel_m);
    s.peak_rebound_m = std::max(s.peak_rebound_m, -f.suspension_travel_m);
    s.peak_tire_force_n = first ? tire_n : std::max(s.peak_tire_force_n, tire_n);
    s.min_tire_force_n = first ? tire_n : std::min(s.min_tire_force_n, tire_n);
}

void RideSummary::add(const RideSample& s) {
    const auto& y = s.state;
    const auto& e = s.eval;
    const auto& p = *s.params;
    const double acc = std::fabs(e.comfort_acc_mps2);
    if (acc > peak_acc_mps2 || samples == 0) {
        peak_acc_mps2 = acc;
        peak_acc_time_s = s.t_s;
    }
    peak_z_m = std::max(peak_z_m, std::fabs(y.z_m));
    peak_theta_rad = std::max(peak_theta_rad, std::fabs(y.theta_rad));
    peak_zf_m = std::max(peak_zf_m, std::fabs(y.zf_m));
    peak_zr_m = std::max(peak_zr_m, std::fabs(y.zr_m));
    add_axle(front, e.front, p.front_unsprung_mass_kg, samples == 0);
    add_axle(rear, e.rear, p.rear_unsprung_mass_kg, samples == 0);
    ++samples;
    peak_rcl_db = s.peak_rcl_db;
    overall_rcl_db = s.overall_rcl_db;
    iso = s.iso;
}

}  // namespace halftruck::host
