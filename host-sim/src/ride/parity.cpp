#include "ride/parity.hpp"

#include <algorithm>
#include <cmath>

#include "ride/comfort_limit.hpp"
#include "road/iso8608_road.hpp"
#include "road/road_spec.hpp"

namespace halftruck::host {

std::vector<ParityRoad> parity_roads(const std::string& belgian_csv) {
    std::vector<ParityRoad> roads;
    const auto add = [&](std::string name, HostRoad road, std::vector<double> speeds) {
        roads.push_back({std::move(name), std::make_unique<HostRoad>(std::move(road)), std::move(speeds)});
    };
    // The spec's section 12 obstacles: the paper's rectangular bump and its half-sine bumps.
    for (const char* spec : {"trapezoid:height=0.1,length=0.3", "half-sine:height=0.1,length=1",
                             "half-sine:height=0.05,length=1", "half-sine:height=0.2,length=1"})
        add(spec, HostRoad::from_spec(parse_road_spec(spec)), {30.0, 60.0, 90.0});
    for (char c = 'A'; c <= 'E'; ++c)
        add(std::string("iso8608:") + c,
            HostRoad::from_profile(iso8608_profile(c, 500.0, 0.05, 2026), std::string("ISO 8608 class ") + c),
            {40.0, 70.0, 100.0});
    add("belgian_block", HostRoad::from_file(belgian_csv), {20.0, 40.0});
    for (const char* spec : {"half-sine:height=0.06,length=10", "trapezoid:height=0.07,length=8,ramp=3"})
        add(spec, HostRoad::from_spec(parse_road_spec(spec)), {});
    return roads;
}

namespace {

const VehicleParams kTruck = damped_example_truck();

void widen(double& peak, double v) {
    peak = std::max(peak, std::fabs(v));
}

void widen(QuantityPeaks& p, const RideSample& s) {
    for (double v : {s.state.z_m, s.state.zf_m, s.state.zr_m, s.eval.front.tire_compression_m,
                     s.eval.rear.tire_compression_m, s.eval.front.suspension_travel_m,
                     s.eval.rear.suspension_travel_m, s.road_front.elevation_m, s.road_rear.elevation_m})
        widen(p.length_m, v);
    widen(p.ratio, s.state.theta_rad);
    for (double v : {s.state.vz_mps, s.state.vtheta_radps, s.state.vzf_mps, s.state.vzr_mps})
        widen(p.velocity_mps, v);
    for (const auto* f : {&s.eval.front, &s.eval.rear})
        for (double v : {f->spring, f->damper, f->bump_stop, f->suspension, f->tire}) widen(p.accel_mps2, v);
    for (double v :
         {s.eval.rate.vz, s.eval.rate.vtheta, s.eval.rate.vzf, s.eval.rate.vzr, s.eval.comfort_acc_mps2})
        widen(p.accel_mps2, v);
    widen(p.slope, s.road_front.slope);
    widen(p.slope, s.road_rear.slope);
    widen(p.acc_square, s.eval.comfort_acc_mps2 * s.eval.comfort_acc_mps2);
}

struct Series {
    std::vector<double> acc;
    double peak_acc = 0.0;
    double peak_rcl_db = 0.0;
    double aw = 0.0, mtvv = 0.0, vdv = 0.0;  // ISO 2631-1's measures of the whole run
    bool contact_lost_or_bump = false;
    std::uint64_t saturations = 0;
};

Series run(const HostRoad& road, const ModelFeatures& features, double speed_kmh, Scalar scalar,
           QuantityPeaks* peaks = nullptr) {
    RideRunConfig config;
    config.params = kTruck;
    config.features = features;
    config.speed_kmh = speed_kmh;
    config.scalar = scalar;
    Series s;
    const RideRunInfo info = run_ride(road, config, [&](const RideSample& sample) {
        const double a = sample.eval.comfort_acc_mps2;
        s.acc.push_back(a);
        s.peak_acc = std::max(s.peak_acc, std::fabs(a));
        s.peak_rcl_db = sample.peak_rcl_db;
        s.aw = sample.iso.aw_mps2;
        s.mtvv = sample.iso.mtvv_mps2;
        s.vdv = sample.iso.vdv_mps175;
        if (peaks) {
            widen(*peaks, sample);
            const double v = speed_kmh / 3.6;
            widen(peaks->velocity_mps, v);
            widen(peaks->velocity_mps,
                  v * sample.road_front.slope - sample.state.vzf_mps);  // tire compression rate
            widen(peaks->velocity_mps, v * sample.road_rear.slope - sample.state.vzr_mps);
            // The pitch moments per body mass, and the centripetal term, live in the acceleration format too.
            widen(peaks->accel_mps2, sample.eval.front.suspension * sample.params->front_axle_x_m);
            widen(peaks->accel_mps2, sample.eval.rear.suspension * sample.params->rear_axle_x_m);
            widen(peaks->accel_mps2, sample.state.vtheta_radps * sample.state.vtheta_radps);
        }
        const auto& f = sample.eval.front;
        const auto& r = sample.eval.rear;
        if (f.tire == 0.0 || r.tire == 0.0 || f.bump_stop > 0.0 || r.bump_stop > 0.0)
            s.contact_lost_or_bump = true;
    });
    s.saturations = info.saturations;
    return s;
}

ScalarError compare(const Series& d, const Series& other) {
    ScalarError e;
    e.peak_acc = std::fabs(other.peak_acc - d.peak_acc) / d.peak_acc;
    e.peak_rcl_db = std::fabs(other.peak_rcl_db - d.peak_rcl_db);
    const std::size_t n = std::min(d.acc.size(), other.acc.size());
    for (std::size_t i = 0; i < n; ++i)
        e.sample_acc = std::max(e.sample_acc, std::fabs(other.acc[i] - d.acc[i]) / d.peak_acc);
    if (d.acc.size() != other.acc.size()) e.sample_acc = HUGE_VAL;  // never expected: same steps
    // A missing measure (NaN: never at the parity cases' 1 ms step) is the largest error, not none.
    const auto relative = [](double want, double have) {
        const double r = std::fabs(have - want) / want;
        return r == r ? r : HUGE_VAL;
    };
    e.aw = relative(d.aw, other.aw);
    e.mtvv = relative(d.mtvv, other.mtvv);
    e.vdv = relative(d.vdv, other.vdv);
    e.saturations = other.saturations;
    return e;
}

double limit_in(const HostRoad& road, const ModelFeatures& features, Scalar scalar, std::string* status,
                std::uint64_t* saturations) {
    RideRunConfig config;
    config.params = kTruck;
    config.features = features;
    config.scalar = scalar;
    const LimitResult r = find_comfort_limit(road, config, SweepConfig{});
    if (status) *status = limit_status_name(r.status);
    if (saturations) *saturations = r.saturations;
    return r.limit_kmh;
}

}  // namespace

ParityReport run_parity(const std::vector<ParityRoad>& roads, bool with_limits) {
    ParityReport report;
    for (const ParityRoad& road : roads) {
        for (const bool linear : {true, false}) {
            const ModelFeatures features = linear ? ModelFeatures::linear() : ModelFeatures::nonlinear();
            for (const double v : road.speeds_kmh) {
                const Series d = run(*road.road, features, v, Scalar::double_precision, &report.peaks);
                ParityCase c;
                c.road = road.name;
                c.speed_kmh = v;
                c.linear = linear;
                c.contact_lost_or_bump = d.contact_lost_or_bump;
                c.peak_acc_mps2 = d.peak_acc;
                c.peak_rcl_db = d.peak_rcl_db;
                c.aw_mps2 = d.aw;
                c.single = compare(d, run(*road.road, features, v, Scalar::single_precision));
                c.fixed = compare(d, run(*road.road, features, v, Scalar::fixed_point));
                report.cases.push_back(c);
            }
            if (!with_limits) continue;
            ParityLimit l;
            l.road = road.name;
            l.linear = linear;
            l.double_kmh = limit_in(*road.road, features, Scalar::double_precision, &l.status, nullptr);
            l.float_kmh = limit_in(*road.road, features, Scalar::single_precision, nullptr, nullptr);
            l.fixed_kmh = limit_in(*road.road, features, Scalar::fixed_point, nullptr, &l.fixed_saturations);
            report.limits.push_back(l);
        }
    }
    return report;
}

ParitySummary summarize(const ParityReport& report) {
    ParitySummary s;
    for (const ParityCase& c : report.cases) {
        s.float_peak = std::max(s.float_peak, c.single.peak_acc);
        s.float_rcl_db = std::max(s.float_rcl_db, c.single.peak_rcl_db);
        s.fixed_peak = std::max(s.fixed_peak, c.fixed.peak_acc);
        s.fixed_rcl_db = std::max(s.fixed_rcl_db, c.fixed.peak_rcl_db);
        double& fs = c.contact_lost_or_bump ? s.float_rough : s.float_smooth;
        fs = std::max(fs, c.single.sample_acc);
        double& xs = c.contact_lost_or_bump ? s.fixed_rough : s.fixed_smooth;
        xs = std::max(xs, c.fixed.sample_acc);
        s.fixed_saturations += c.fixed.saturations;
        s.float_aw = std::max(s.float_aw, c.single.aw);
        s.float_mtvv = std::max(s.float_mtvv, c.single.mtvv);
        s.float_vdv = std::max(s.float_vdv, c.single.vdv);
        s.fixed_aw = std::max(s.fixed_aw, c.fixed.aw);
        s.fixed_mtvv = std::max(s.fixed_mtvv, c.fixed.mtvv);
        s.fixed_vdv = std::max(s.fixed_vdv, c.fixed.vdv);
    }
    for (const ParityLimit& l : report.limits) {
        s.float_limit_kmh = std::max(s.float_limit_kmh, std::fabs(l.float_kmh - l.double_kmh));
        s.fixed_limit_kmh = std::max(s.fixed_limit_kmh, std::fabs(l.fixed_kmh - l.double_kmh));
        s.fixed_saturations += l.fixed_saturations;
    }
    return s;
}

}  // namespace halftruck::host
