// The calibration the emulated ECUs run: the defaults, with the tick's budget
// of model steps sized to each part (docs/ecu.md, "The budget") and no
// refinement of band answers (it would spend the budget on every tick: an ECU
// keeps its mean load down instead; the band's answers carry the warnings).
#pragma once

#include <cstdint>

#include "halftruck/monitor/monitor_calibration.hpp"

namespace halftruck::selftest {

// Model steps a tick, the twin's one and the search's: what 20 % of a 168 MHz
// Cortex-M4F's millisecond (34 000 instructions) and 50 % of a 72 MHz
// Cortex-M3's (36 000) hold at the step's measured cost, less the tick's own work.
// A run's start (about 12 000 instructions of set-up, double in software on
// both parts) is charged as 3 of the M3's steps (about 5 000 each), so that its
// worst tick is its budget's; on the M4F it would be 8 of 20 steps, and its
// worst tick fits without (docs/ecu.md).
// The search steps 5 ms (the twin 1 ms): a window's search in a fifth of the
// steps, its limits within the bisection's 0.31 km/h of 1 ms's on the bundled
// route, and the look-ahead keeps up at every cruise to 91 km/h on either
// part (docs/ecu.md, "The sustained speed").
inline constexpr double kEcuSearchDtS = 0.005;
#if defined(HALFTRUCK_TARGET_SCALAR_FIXED)
inline constexpr std::uint32_t kEcuBudgetSteps = 8;
inline constexpr std::uint32_t kEcuRunStartSteps = 3;
#else
inline constexpr std::uint32_t kEcuBudgetSteps = 20;
inline constexpr std::uint32_t kEcuRunStartSteps = 0;
#endif

inline constexpr MonitorCalibration ecu_calibration() {
    MonitorCalibration c = kDefaultMonitorCalibration;
    c.budget_steps_per_tick = kEcuBudgetSteps;
    c.refine_steps_per_tick = 0;
    c.search_run_start_steps = kEcuRunStartSteps;
    c.search_dt_s = kEcuSearchDtS;
    return c;
}
inline constexpr MonitorCalibration kEcuCalibration = ecu_calibration();

}  // namespace halftruck::selftest
