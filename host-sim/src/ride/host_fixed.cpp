#include "ride/host_fixed.hpp"

#include <cmath>
#include <cstdio>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {

namespace {
// A run stays on one thread, and a sweep runs its speeds on several at once:
// a counter per thread, reset at the start of each run.
std::uint64_t& saturations() {
    thread_local std::uint64_t n = 0;
    return n;
}
}  // namespace

void HostSaturations::add() {
    ++saturations();
}
std::uint64_t HostSaturations::count() {
    return saturations();
}
void HostSaturations::reset() {
    saturations() = 0;
}

void require_fixed_point_height(double height_m, const std::string& where) {
    if (std::fabs(height_m) <= kFixedPointRoadRangeM) return;  // NaN fails too
    throw InputError(where + ", beyond the fixed-point range of +-" +
                     std::to_string(std::lround(kFixedPointRoadRangeM)) +
                     " m (half the length format's range, the rest is headroom for the motion; "
                     "see docs/fixed-point.md); use --scalar double or float, or --detrend");
}

std::string fixed_point_speed_range() {
    char range[32];
    std::snprintf(range, sizeof range, "%.1f", kFixedPointMaxSpeedKmh);
    return std::string("above the fixed-point speed range (") + range +
           " km/h, the velocity format's +-64 m/s); use --scalar double or float";
}

}  // namespace halftruck::host
