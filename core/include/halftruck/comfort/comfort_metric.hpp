// What comfort is judged by: the RCL's peak level against its limit in dB, or
// ISO 2631-1's MTVV (the largest 1 s running RMS of the Wk-weighted
// acceleration) against a limit in m/s^2. Shared by the runs, the searches,
// the monitor's calibration and the comfort-limit map.
#pragma once

#include <cstdint>

namespace halftruck {

enum class ComfortMetric : std::uint8_t { rcl = 0, iso2631 = 1 };

constexpr const char* comfort_metric_name(ComfortMetric m) {
    return m == ComfortMetric::iso2631 ? "iso2631" : "rcl";
}

// The default MTVV limit of `--metric iso2631`: the upper bound of ISO 2631-1
// Annex C's 'not uncomfortable'.
inline constexpr double kIsoComfortLimitMps2 = 0.315;

struct MetricConfig {
    ComfortMetric metric = ComfortMetric::rcl;
    double limit_mps2 = kIsoComfortLimitMps2;  // the MTVV limit of the iso2631 metric
};

}  // namespace halftruck
