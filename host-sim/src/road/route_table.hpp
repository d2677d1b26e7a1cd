// Building a compact route (core/include/halftruck/road/compact_route.hpp) from a
// road profile on the host: the 16-bit table an ECU would hold in flash.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "halftruck/road/compact_route.hpp"
#include "road/road_csv.hpp"

namespace halftruck::host {

class RouteTable {
public:
    // Keeps the profile's samples when they are evenly spaced (to 1e-9 of the
    // spacing); otherwise resamples it at `spacing_m` by linear interpolation.
    // The base elevation is the middle of the profile's range, and the quantum
    // the smallest of kRouteQuantaM that holds the range in int16 counts.
    // InputError, naming `source_name`, when no quantum can (a range over 327 m)
    // or the spacing is not positive.
    static RouteTable from_profile(const RoadProfile& profile, const std::string& source_name,
                                   double spacing_m = 0.05);

    // Valid while this table lives and is not moved.
    const CompactRoute& route() const { return route_; }
    std::size_t bytes() const { return counts_.size() * sizeof(std::int16_t); }
    // The largest difference between the profile and the table at its samples, m.
    double max_error_m() const { return max_error_m_; }
    // The table as a profile again (its samples, their quantised elevations).
    RoadProfile profile() const;
    // InputError, naming the distance, when an elevation lies beyond +-8 m of the
    // first sample's: the digital twin runs the whole route relative to it, and
    // fixed point holds lengths of +-16 m (half is headroom for the motion).
    void check_fits_fixed_point() const;

    // A copy points at its own table; a move keeps the vector's buffer, so the default is right.
    RouteTable(const RouteTable& other) { *this = other; }
    RouteTable& operator=(const RouteTable& other);
    RouteTable(RouteTable&&) = default;
    RouteTable& operator=(RouteTable&&) = default;

private:
    RouteTable() = default;
    std::vector<std::int16_t> counts_;
    CompactRoute route_{};
    double max_error_m_ = 0.0;
};

}  // namespace halftruck::host
