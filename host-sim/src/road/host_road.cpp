#include "road/host_road.hpp"

#include <cmath>

#include "cli/input_error.hpp"
#include "halftruck/scalar/scalar_traits.hpp"
#include "io/input_text.hpp"
#include "io/utf8_text.hpp"

namespace halftruck::host {

HostRoad HostRoad::from_spec(const RoadSpec& spec) {
    HostRoad road;
    road.kind_ = spec.kind;
    road.spec_ = spec;
    road.description_ = describe_road(spec);
    return road;
}

HostRoad HostRoad::from_profile(RoadProfile profile, const std::string& source_name,
                                const std::string& description) {
    HostRoad road;
    road.kind_ = RoadKind::profile;
    road.profile_ = std::move(profile);
    // Relative to the first sample before narrowing, as the core takes them: a
    // float keeps millimetres near a survey's 200 m elevation only poorly.
    const double base = road.profile_.elevation_m.front();
    const auto& z = road.profile_.elevation_m;
    using FixedLength = Quantities<HostFixed>::length;
    for (std::size_t i = 0; i < z.size(); ++i) {
        const double rise = z[i] - base;
        road.elevation_f_.push_back(static_cast<float>(rise));
        if (std::fabs(rise) > road.largest_rise_m_) {
            road.largest_rise_m_ = std::fabs(rise);
            road.largest_rise_x_m_ = road.profile_.distance_m[i];
        }
        // Out-of-range values are refused by check_fits_fixed_point before a run.
        road.elevation_q_.push_back(in_range<FixedLength>(rise) ? FixedLength::from_double(rise)
                                                                : FixedLength());
    }
    road.source_name_ = source_name;
    const auto& x = road.profile_.distance_m;
    road.description_ = !description.empty()
                            ? description
                            : "profile " + text::quote_name(source_name) + ": " + std::to_string(x.size()) +
                                  " samples from " + text::format_label(x.front()) + " m to " +
                                  text::format_label(x.back()) + " m";
    return road;
}

HostRoad HostRoad::from_file(const std::string& path, const RoadFileOptions& options) {
    RoadFile file = read_road_file(path, options);
    HostRoad road = from_profile(std::move(file.profile), path, file.description);
    road.run_out_grade_ = file.run_out_grade;
    return road;
}

template <typename T>
static RoadSource<T> obstacle(const RoadSpec& spec) {
    using L = typename Quantities<T>::length;
    const auto t = [](double v) { return ScalarTraits<L>::from_double(v); };
    switch (spec.kind) {
        // Along the road in the position type, the height in T.
        case RoadKind::half_sine:
            return RoadSource<T>::half_sine(t(spec.height_m), spec.length_m, spec.start_m);
        case RoadKind::trapezoid:
            return RoadSource<T>::trapezoid(t(spec.height_m), spec.length_m, spec.ramp_m, spec.start_m);
        default:
            return RoadSource<T>::flat();
    }
}

template <>
RoadSource<double> HostRoad::source<double>() const {
    if (kind_ != RoadKind::profile) return obstacle<double>(spec_);
    return RoadSource<double>::profile({profile_.distance_m.data(), profile_.distance_m.size()},
                                       {profile_.elevation_m.data(), profile_.elevation_m.size()})
        .with_run_out_grade(run_out_grade_);
}

template <>
RoadSource<float> HostRoad::source<float>() const {
    if (kind_ != RoadKind::profile) return obstacle<float>(spec_);
    return RoadSource<float>::profile({profile_.distance_m.data(), profile_.distance_m.size()},
                                      {elevation_f_.data(), elevation_f_.size()})
        .with_run_out_grade(run_out_grade_);
}

template <>
RoadSource<HostFixed> HostRoad::source<HostFixed>() const {
    if (kind_ != RoadKind::profile) return obstacle<HostFixed>(spec_);
    return RoadSource<HostFixed>::profile({profile_.distance_m.data(), profile_.distance_m.size()},
                                          {elevation_q_.data(), elevation_q_.size()})
        .with_run_out_grade(run_out_grade_);
}

void HostRoad::check_fits_fixed_point() const {
    if (kind_ == RoadKind::profile)
        require_fixed_point_height(
            largest_rise_m_,
            "road '" + source_name_ + "': the elevation at x = " + text::format_number(largest_rise_x_m_) +
                " m lies " + text::format_number(largest_rise_m_) + " m from the first sample's");
    else
        require_fixed_point_height(spec_.height_m,
                                   "road height " + text::format_number(spec_.height_m) + " m");
}

const char* HostRoad::kind_name() const {
    switch (kind_) {
        case RoadKind::flat:
            return "flat";
        case RoadKind::half_sine:
            return "half-sine";
        case RoadKind::trapezoid:
            return "trapezoid";
        case RoadKind::profile:
            return "profile";
        case RoadKind::route:
            return "route";
    }
    return "unknown";
}

}  // namespace halftruck::host
