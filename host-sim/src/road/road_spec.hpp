// The command line's road SPEC: `flat`, `half-sine:height=H,length=L[,start=X0]`,
// `trapezoid:height=H,length=L[,ramp=R][,start=X0]`, in metres.
#pragma once

#include <string>

#include "halftruck/road/road_source.hpp"

namespace halftruck::host {

struct RoadSpec {
    RoadKind kind = RoadKind::flat;
    double height_m = 0.0;
    double length_m = 0.0;
    double ramp_m = 0.0;   // trapezoid only: length/3 unless given (spec section 8)
    double start_m = 1.0;  // obstacle start: 1 m ahead of the front axle unless given
    std::string text;      // the SPEC as given, for reports
};

// Throws InputError quoting the SPEC and naming the bad part for: an unknown
// road kind, an unknown or repeated key, a missing height or length, a value
// that is not a finite number, a length that is not positive, a ramp outside
// [0, length/2]. Whitespace is not allowed.
RoadSpec parse_road_spec(const std::string& spec);

// A one-line description, e.g. "half-sine height=0.1 m length=1 m start=1 m".
std::string describe_road(const RoadSpec& spec);

}  // namespace halftruck::host
