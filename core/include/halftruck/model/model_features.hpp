// The five non-linear features of spec section 7, each a switch of its own.
#pragma once

namespace halftruck {

struct ModelFeatures {
    bool large_angle = true;
    bool spring = true;
    bool damper = true;
    bool bump_stop = true;
    bool tire_liftoff = true;

    static constexpr ModelFeatures linear() { return {false, false, false, false, false}; }
    static constexpr ModelFeatures nonlinear() { return {true, true, true, true, true}; }

    constexpr bool operator==(const ModelFeatures& o) const {
        return large_angle == o.large_angle && spring == o.spring && damper == o.damper &&
               bump_stop == o.bump_stop && tire_liftoff == o.tire_liftoff;
    }
};

struct FeatureName {
    const char* name;
    bool ModelFeatures::*member;
};

inline constexpr FeatureName kFeatureNames[] = {
    {"large_angle", &ModelFeatures::large_angle},
    {"spring", &ModelFeatures::spring},
    {"damper", &ModelFeatures::damper},
    {"bump_stop", &ModelFeatures::bump_stop},
    {"tire_liftoff", &ModelFeatures::tire_liftoff},
};

}  // namespace halftruck
