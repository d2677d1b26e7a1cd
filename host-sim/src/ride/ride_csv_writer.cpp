#include "ride/ride_csv_writer.hpp"

#include <cmath>

namespace halftruck::host {

const char* RideCsvWriter::header() {
    return "t_s,x_m,z_m,theta_rad,zf_m,zr_m,acc_mps2,vz_mps,vtheta_radps,vzf_mps,vzr_mps,"
           "road_front_m,road_rear_m,spring_front_n,spring_rear_n,damper_front_n,damper_rear_n,"
           "bump_front_n,bump_rear_n,suspension_front_n,suspension_rear_n,tire_front_n,tire_rear_n,"
           "travel_front_m,travel_rear_m,contact_front,contact_rear,rcl_run_db,acc_wk_mps2,wk_run_rms_mps2";
}

RideCsvWriter::RideCsvWriter(const std::string& path) : file_(path) {
    file_.print("%s\n", header());
}

void RideCsvWriter::write(const RideSample& s) {
    const auto& y = s.state;
    const auto& e = s.eval;
    const auto& p = *s.params;
    const double body = p.sprung_mass_kg;
    const double mf = p.front_unsprung_mass_kg;
    const double mr = p.rear_unsprung_mass_kg;
    file_.print(
        "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.8g,%.8g,%.8g,%.8g,%."
        "8g,"
        "%.8g,%.8g,%.8g,%.8g,%.8g,%.10g,%.10g,%d,%d,",
        s.t_s, s.front_x_m, y.z_m, y.theta_rad, y.zf_m, y.zr_m, e.comfort_acc_mps2, y.vz_mps, y.vtheta_radps,
        y.vzf_mps, y.vzr_mps, s.road_front.elevation_m, s.road_rear.elevation_m, e.front.spring * body,
        e.rear.spring * body, e.front.damper * body, e.rear.damper * body, e.front.bump_stop * body,
        e.rear.bump_stop * body, e.front.suspension * body, e.rear.suspension * body, e.front.tire * mf,
        e.rear.tire * mr, e.front.suspension_travel_m, e.rear.suspension_travel_m, e.front.tire > 0.0 ? 1 : 0,
        e.rear.tire > 0.0 ? 1 : 0);
    // No level (-inf dB while the body is at rest): an empty cell, as every CSV of ours says it.
    if (std::isfinite(s.running_rcl_db)) file_.print("%.6f", s.running_rcl_db);
    // ISO 2631-1's weighted acceleration and its 1 s running RMS: empty cells where
    // the step cannot carry the weighting.
    if (std::isfinite(s.iso.weighted_acc_mps2))
        file_.print(",%.10g,%.10g\n", s.iso.weighted_acc_mps2, s.iso.running_rms_mps2);
    else
        file_.print(",,\n");
}

}  // namespace halftruck::host
