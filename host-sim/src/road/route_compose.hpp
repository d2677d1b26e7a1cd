// `halftruck road compose`: a route built from a small text spec of segments,
// one a line, laid end to end at a fixed spacing, each continuing from the
// height where the last one ended:
//
//     spacing 0.05                 # metres between samples (default 0.05; before any segment)
//     flat 100                     # L m of level road
//     bump 0.08 3.5                # a half-sine hump: height H m, length L m
//     trapezoid 0.1 4 0.5          # height H, length L, ramp R (a negative H is a pothole)
//     pothole 0.05 1.2 0.3         # depth D, length L, ramp R: a trapezoid of height -D
//     iso8608 B 300 7              # ISO 8608 random road: class, length L, seed
//     file belgian.crg track-v=-0.9 detrend envelope-m=0.25   # a road file (relative to the spec)
//
// `#` starts a comment. Every error names the spec file and line. Each shape
// starts and ends at its level; lengths and ramps must be whole numbers of
// spacings, ramps at least one, bumps at least 4 spacings long, and a file at
// least half a spacing (docs/replay.md says why).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "road/road_csv.hpp"

namespace halftruck::host {

struct RouteStretch {
    std::string kind;  // flat, bump, trapezoid, pothole, iso8608, file
    std::string text;  // the spec line as written
    double from_m = 0.0;
    double to_m = 0.0;
};

struct ComposedRoute {
    RoadProfile profile;
    std::vector<RouteStretch> stretches;
    double spacing_m = 0.05;
};

// max_samples: the longest route built, refused (InputError) before its
// samples are made; the tool's 5e7 (2 500 km at 5 cm), a fuzzer's far fewer.
inline constexpr std::size_t kMaxRouteSamples = 50000000;
ComposedRoute compose_route(const std::string& spec_text, const std::string& spec_path,
                            std::size_t max_samples = kMaxRouteSamples);
ComposedRoute read_route_spec(const std::string& spec_path);

}  // namespace halftruck::host
