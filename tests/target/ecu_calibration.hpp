// The calibration the emulated ECUs run: the defaults, with the tick's budget
// of model steps sized to each part (docs/ecu.md, "The budget") and no
// refinement of band answers (it would spend the budget on every tick: an ECU
// keeps its mean load down instead; the band's answers carry the warnings).
#pragma once

#include <cstdint>

#include "halftruck/monitor_calibration.hpp"

namespace halftruck::selftest {

// Model steps a tick, the twin's one and the search's: what 20 % of a 168 MHz
// Cortex-M4F's millisecond (34 000 instructions) and 50 % of a 72 MHz
// Cortex-M3's (36 000) hold at the step's measured cost, less the tick's own work.
#if defined(HALFTRUCK_TARGET_SCALAR_FIXED)
inline constexpr std::uint32_t kEcuBudgetSteps = 8;
#else
inline constexpr std::uint32_t kEcuBudgetSteps = 20;
#endif

inline constexpr MonitorCalibration ecu_calibration() {
    MonitorCalibration c = kDefaultMonitorCalibration;
    c.budget_steps_per_tick = kEcuBudgetSteps;
    c.refine_steps_per_tick = 0;
    return c;
}
inline constexpr MonitorCalibration kEcuCalibration = ecu_calibration();

}  // namespace halftruck::selftest
