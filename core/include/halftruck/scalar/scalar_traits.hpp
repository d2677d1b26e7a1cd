// The one place where the core learns how to do maths in its scalar.
// double and float map onto the compiler's builtins (libm on the host,
// newlib on the ECU); the fixed-point type brings its own specialisation.
#pragma once

#include "halftruck/scalar/road_position.hpp"

namespace halftruck {

template <typename T>
struct ScalarTraits;

// Every scalar's traits also name its position type: the distance along the
// road, kept apart from the model's scalar. A float's 24 bits cannot say on which
// side of a road's corner (or a profile's sample) a truck 500 m down the road
// is: the double build keeps positions in double, float and fixed point in a
// 64-bit integer (road_position.hpp), which the ECUs add without soft-float calls.
template <>
struct ScalarTraits<double> {
    static constexpr const char* name = "double";
    using position = double;
    static constexpr double max_value = 1.7976931348623157e308;
    static constexpr double from_double(double v) { return v; }
    static constexpr double to_double(double v) { return v; }
    static double sin(double v) { return __builtin_sin(v); }
    static double cos(double v) { return __builtin_cos(v); }
    static double sqrt(double v) { return __builtin_sqrt(v); }
    static double log10(double v) { return __builtin_log10(v); }
};

template <>
struct ScalarTraits<float> {
    static constexpr const char* name = "float";
    using position = RoadPosition;
    static constexpr double max_value = 3.4028234663852886e38;
    static constexpr float from_double(double v) { return static_cast<float>(v); }
    static constexpr double to_double(float v) { return static_cast<double>(v); }
    static float sin(float v) { return __builtin_sinf(v); }
    static float cos(float v) { return __builtin_cosf(v); }
    static float sqrt(float v) { return __builtin_sqrtf(v); }
    static float log10(float v) { return __builtin_log10f(v); }
};

template <typename T>
using Position = typename ScalarTraits<T>::position;

// Shorthand for a constant in the scalar of the calling algorithm.
template <typename T>
constexpr T lit(double v) {
    return ScalarTraits<T>::from_double(v);
}

template <typename T>
constexpr T max_of(T a, T b) {
    return a < b ? b : a;
}

template <typename T>
constexpr T min_of(T a, T b) {
    return b < a ? b : a;
}

template <typename T>
constexpr T abs_of(T a) {
    return a < T(lit<T>(0.0)) ? -a : a;
}

// True for a finite double: NaN fails both comparisons, infinities fail the bound.
constexpr bool is_finite(double v) {
    // cppcheck-suppress incorrectLogicOperator ; not always true: NaN fails it
    return v == v && v <= 1.7976931348623157e308 && v >= -1.7976931348623157e308;
}

}  // namespace halftruck
