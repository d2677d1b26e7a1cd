// Whether the look-ahead's ring of windows can serve min_lookahead_m. The ring
// holds window_capacity windows: from the one under the rear axle to the one
// being searched, so it serves (window_capacity - 2) * hop - wheelbase metres
// (LookaheadLimits::max_lookahead_m), and the monitor clips its look-ahead
// there: a calibration asking for more silently got less (9 m for 20 m).
#pragma once

#include <cstddef>

#include "halftruck/base/setup_code.hpp"
#include "halftruck/monitor/monitor_calibration.hpp"

namespace halftruck {

// The hop here is the calibrated one; the ring's is rounded to the route's
// sample grid, within half a sample spacing of it.
HALFTRUCK_SETUP constexpr CalibrationCheck check_lookahead_fits(const MonitorCalibration& c,
                                                                std::size_t window_capacity,
                                                                double wheelbase_m) {
    if (window_capacity < 3) return {"min_lookahead_m"};  // no window ahead at all
    const double most_m = static_cast<double>(window_capacity - 2) * c.window_hop_m - wheelbase_m;
    if (!(c.min_lookahead_m <= most_m)) return {"min_lookahead_m"};
    return {};
}

}  // namespace halftruck
