// What every road reader's fuzz target asks of a profile the reader accepted:
// the core accepts it too, and its IRI is a finite number or an InputError
// (too short, too coarse). Anything else aborts, so libFuzzer keeps the input.
#pragma once

#include <cmath>
#include <cstdlib>

#include "cli/input_error.hpp"
#include "halftruck/road/road_source.hpp"
#include "road/iri.hpp"
#include "road/road_csv.hpp"

namespace halftruck::fuzz {

// `segment_m` short enough that small fuzz inputs still reach the IRI's
// quarter car rather than stop at the length check.
inline void check_profile(const host::RoadProfile& p, const char* source, double segment_m) {
    const auto road = RoadSource<double>::profile({p.distance_m.data(), p.distance_m.size()},
                                                  {p.elevation_m.data(), p.elevation_m.size()});
    if (road.check() != RoadStatus::ok) std::abort();
    try {
        if (!std::isfinite(host::road_iri(p, source, segment_m).iri_m_per_km)) std::abort();
    } catch (const host::InputError&) {
    }
}

}  // namespace halftruck::fuzz
