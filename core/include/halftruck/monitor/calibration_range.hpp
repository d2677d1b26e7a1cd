// The calibration checks that need the scalar the monitor computes in: every
// speed a model runs at must lie in the scalar's velocity format. In fixed
// point that is +-64 m/s (230.4 km/h): a sweep top above it made every window's
// search fail at its first run beyond, and the window's limit 0 (a false
// warning over a 3 mm bump); a max_speed_kmh above it let the twin's speed
// saturate. check_calibration() holds the rest.
#pragma once

#include "halftruck/base/setup_code.hpp"
#include "halftruck/monitor/monitor_calibration.hpp"
#include "halftruck/scalar/quantities.hpp"

namespace halftruck {

// Whether the scalar family T's velocity format holds this speed.
template <typename T>
constexpr bool holds_speed_kmh(double speed_kmh) {
    return in_range<typename Quantities<T>::velocity>(speed_kmh / 3.6);
}

// Whether the sweep's top and every speed a search with it runs (valid per
// check_sweep) fit T.
template <typename T>
constexpr bool sweep_fits(const SweepConfig& sweep) {
    return holds_speed_kmh<T>(sweep.v_hi_kmh) && holds_speed_kmh<T>(sweep_top_speed_kmh(sweep));
}

// check_calibration(), then the speeds the scalar family T must hold.
template <typename T>
HALFTRUCK_SETUP constexpr CalibrationCheck check_calibration_for(const MonitorCalibration& c) {
    const CalibrationCheck base = check_calibration(c);
    if (!base.ok()) return base;
    if (!sweep_fits<T>(c.sweep)) return {"sweep.v_hi_kmh"};
    if (!holds_speed_kmh<T>(c.max_speed_kmh)) return {"max_speed_kmh"};
    return {};
}

}  // namespace halftruck
