// The power ratio of a level in decibels, 10^(dB/10), without libm's pow:
// pow is 3 KiB of flash on a Cortex-M3 (soft-float double), a third of what
// the image is over 64 KiB with it, for a figure worked out when a run starts.
#pragma once

namespace halftruck {

// Within four units in the last place of pow(10, db / 10) from -200 to 300 dB
// (decibel_ratio_test); infinity above 3 090 dB, 0 below -3 300.
// 10^t = 10^n · √10 · e^((r − ½) ln 10), t = n + r, n whole, r in [0, 1).
inline double power_ratio_of_db(double db) {
    const double t = db / 10.0;
    if (t != t) return t;                   // NaN stays NaN
    if (t > 309.0) return __builtin_inf();  // beyond the largest double
    if (t < -330.0) return 0.0;             // below the smallest
    double n = static_cast<double>(static_cast<long>(t));
    if (n > t) n -= 1.0;  // floor: r = t − n is exact
    double e = 1.0;       // 10^r, exactly 1 for whole tens of dB
    if (t != n) {
        const double x = (t - n - 0.5) * 2.302585092994045684;  // |x| <= 1.152
        for (int k = 22; k > 0; --k) e = 1.0 + e * x / k;       // e^x to x^22: last term < 1e-19
        e *= 3.162277660168379332;                              // √10
    }
    double p = 1.0;  // 10^|n|: exact up to 10^22
    for (long k = static_cast<long>(n < 0 ? -n : n); k > 0; --k) p *= 10.0;
    return n < 0 ? e / p : e * p;
}

}  // namespace halftruck
