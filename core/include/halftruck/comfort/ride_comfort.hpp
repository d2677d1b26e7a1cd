// Ride Comfort Level (paper eq. 23, spec section 10): RCL = 20 log10(A_rms / A_ref)
// dB, A_ref = 1e-6 m/s^2, and the comfort classes of the paper's Table 1.
#pragma once

#include "halftruck/scalar/decibel_ratio.hpp"
#include "halftruck/scalar/scalar_traits.hpp"

namespace halftruck {

inline constexpr double kReferenceAccMps2 = 1e-6;  // assumed in the spec: the usual reference
inline constexpr double kComfortLimitDb = 113.0;

enum class ComfortClass {
    very_comfortable,    // below 103 dB
    comfortable,         // [103, 108)
    medium,              // [108, 113)
    uncomfortable,       // [113, 118)
    very_uncomfortable,  // 118 dB and above
};

inline constexpr double kComfortClassLowerDb[] = {103.0, 108.0, 113.0, 118.0};

constexpr const char* comfort_class_name(ComfortClass c) {
    switch (c) {
        case ComfortClass::very_comfortable:
            return "very_comfortable";
        case ComfortClass::comfortable:
            return "comfortable";
        case ComfortClass::medium:
            return "medium";
        case ComfortClass::uncomfortable:
            return "uncomfortable";
        case ComfortClass::very_uncomfortable:
            return "very_uncomfortable";
    }
    return "unknown";
}

constexpr ComfortClass comfort_class_of_db(double rcl_db) {
    int index = 0;
    for (double lower : kComfortClassLowerDb)
        if (rcl_db >= lower) ++index;
    return static_cast<ComfortClass>(index);
}

// The mean square of acceleration at a level: A_ref^2 10^(dB/10). Worked out
// once, so a limit test compares a sum of squares with no sqrt or log per sample.
inline double mean_square_at_db(double rcl_db) {
    return kReferenceAccMps2 * kReferenceAccMps2 * power_ratio_of_db(rcl_db);
}

// The class from a mean square, by the same boundaries, without a logarithm.
inline ComfortClass comfort_class_of_mean_square(double mean_square) {
    int index = 0;
    for (double lower : kComfortClassLowerDb)
        if (mean_square >= mean_square_at_db(lower)) ++index;
    return static_cast<ComfortClass>(index);
}

// RCL in dB of an RMS acceleration; -infinity for zero.
template <typename T>
T rcl_db_of_rms(T rms_mps2) {
    return lit<T>(20.0) * ScalarTraits<T>::log10(rms_mps2 / lit<T>(kReferenceAccMps2));
}

// The same from a mean square (10 log10), saving the square root.
template <typename T>
T rcl_db_of_mean_square(T mean_square) {
    return lit<T>(10.0) * ScalarTraits<T>::log10(mean_square / lit<T>(kReferenceAccMps2 * kReferenceAccMps2));
}

}  // namespace halftruck
