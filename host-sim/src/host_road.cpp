#include "host_road.hpp"

#include "input_error.hpp"
#include "input_text.hpp"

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
    road.source_name_ = source_name;
    const auto& x = road.profile_.distance_m;
    road.description_ = !description.empty()
                            ? description
                            : "profile '" + source_name + "': " + std::to_string(x.size()) + " samples from " +
                                  text::format_number(x.front()) + " m to " + text::format_number(x.back()) + " m";
    return road;
}

HostRoad HostRoad::from_file(const std::string& path, const RoadFileOptions& options) {
    RoadFile file = read_road_file(path, options);
    return from_profile(std::move(file.profile), path, file.description);
}

RoadSource<double> HostRoad::source() const {
    switch (kind_) {
        case RoadKind::flat: return RoadSource<double>::flat();
        case RoadKind::half_sine: return RoadSource<double>::half_sine(spec_.height_m, spec_.length_m, spec_.start_m);
        case RoadKind::trapezoid:
            return RoadSource<double>::trapezoid(spec_.height_m, spec_.length_m, spec_.ramp_m, spec_.start_m);
        case RoadKind::profile:
            return RoadSource<double>::profile({profile_.distance_m.data(), profile_.distance_m.size()},
                                               {profile_.elevation_m.data(), profile_.elevation_m.size()});
    }
    return RoadSource<double>::flat();
}

const char* HostRoad::kind_name() const {
    switch (kind_) {
        case RoadKind::flat: return "flat";
        case RoadKind::half_sine: return "half-sine";
        case RoadKind::trapezoid: return "trapezoid";
        case RoadKind::profile: return "profile";
    }
    return "unknown";
}

}  // namespace halftruck::host
