// Parameter validation (spec section 2): an invalid set is reported, never simulated.
#pragma once

#include "halftruck/base/setup_code.hpp"
#include "halftruck/model/param_fields.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

enum class ParamStatus {
    ok,
    not_finite,
    not_positive,
    negative,
    cg_not_between_axles,
    outside_scalar_range,  // a folded coefficient does not fit the model's scalar
    implausible,           // outside the key's plausible range (ParamField::min, max)
};

struct ParamCheck {
    ParamStatus status = ParamStatus::ok;
    const char* key = nullptr;  // the offending parameter's file key
    double value = 0.0;
    const ParamField* field = nullptr;  // implausible: the key's row, with its range

    constexpr bool ok() const { return status == ParamStatus::ok; }
};

constexpr const char* describe(ParamStatus s) {
    switch (s) {
        case ParamStatus::ok:
            return "ok";
        case ParamStatus::not_finite:
            return "must be a finite number";
        case ParamStatus::not_positive:
            return "must be finite and greater than zero";
        case ParamStatus::negative:
            return "must be finite and not negative";
        case ParamStatus::cg_not_between_axles:
            return "the CG must lie strictly between the axles (rear_axle_x_m < 0 < front_axle_x_m)";
        case ParamStatus::outside_scalar_range:
            return "gives a model coefficient outside the range of the scalar in use (see "
                   "docs/fixed-point.md)";
        case ParamStatus::implausible:
            return "outside the key's plausible range (docs/model.md)";
    }
    return "unknown";
}

HALFTRUCK_SETUP constexpr ParamCheck check_params(const VehicleParams& p) {
    for (const ParamField& f : kParamFields) {
        const double v = p.*(f.member);
        if (!is_finite(v)) return {ParamStatus::not_finite, f.key, v};
        if (f.rule == ParamRule::positive && !(v > 0.0)) return {ParamStatus::not_positive, f.key, v};
        if (f.rule == ParamRule::non_negative && v < 0.0) return {ParamStatus::negative, f.key, v};
        if (v < f.min || v > f.max) return {ParamStatus::implausible, f.key, v, &f};
    }
    // A derived bump-stop stiffness (10 k) of a finite k can still overflow to infinity.
    if (!is_finite(p.front_bump_stiffness()))
        return {ParamStatus::not_finite, "front_bump_stiffness_npm", p.front_bump_stiffness()};
    if (!is_finite(p.rear_bump_stiffness()))
        return {ParamStatus::not_finite, "rear_bump_stiffness_npm", p.rear_bump_stiffness()};
    if (!(p.front_axle_x_m > 0.0))
        return {ParamStatus::cg_not_between_axles, "front_axle_x_m", p.front_axle_x_m};
    if (!(p.rear_axle_x_m < 0.0))
        return {ParamStatus::cg_not_between_axles, "rear_axle_x_m", p.rear_axle_x_m};
    return {};
}

}  // namespace halftruck
