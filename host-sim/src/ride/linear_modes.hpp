// Undamped natural frequencies of the linear half truck (small angle, linear
// springs, tires bilateral): the eigenvalues of M^-1 K, for explaining results.
#pragma once

#include <array>

#include "halftruck/model/vehicle_params.hpp"

namespace halftruck::host {

// Four frequencies in Hz, ascending, and each mode's damping ratio estimated
// from the modal damping (the diagonal of Phi^T C Phi; the modes are nearly
// proportionally damped, so this is an approximation).
struct LinearModes {
    std::array<double, 4> frequency_hz{};
    std::array<double, 4> damping_ratio{};
    // Share of each mode's kinetic energy in the body (bounce + pitch), 0..1.
    std::array<double, 4> body_share{};
};

LinearModes linear_modes(const VehicleParams& p);

}  // namespace halftruck::host
