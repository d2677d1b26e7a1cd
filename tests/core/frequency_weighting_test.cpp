// The ISO 2631-1 weightings against the standard: the digital filters' magnitude
// at the 1/3-octave centre frequencies against the standard's own table of
// weighting factors, sines of known weighted RMS against the analog definition
// (written here again, from the standard, not from the core's design), and the
// float and fixed-point filters against double.
#include "halftruck/comfort/frequency_weighting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

namespace halftruck {
namespace {

struct TableRow {
    double f_hz;
    double factor_x1000;
};

// ISO 2631-1:1997, Table 3, principal frequency weightings: the Wk column
// (factor x 1000) at the nominal 1/3-octave centre frequencies 0.5 to 80 Hz.
constexpr TableRow kWkTable[] = {
    {0.5, 418},  {0.63, 459}, {0.8, 477},  {1.0, 482},  {1.25, 484}, {1.6, 494},  {2.0, 531},  {2.5, 631},
    {3.15, 804}, {4.0, 967},  {5.0, 1039}, {6.3, 1054}, {8.0, 1036}, {10.0, 988}, {12.5, 902}, {16.0, 768},
    {20.0, 636}, {25.0, 513}, {31.5, 405}, {40.0, 314}, {50.0, 246}, {63.0, 186}, {80.0, 132},
};

// The same table's Wd column.
constexpr TableRow kWdTable[] = {
    {0.5, 853},   {0.63, 944},  {0.8, 992},   {1.0, 1011},  {1.25, 1008}, {1.6, 968},
    {2.0, 890},   {2.5, 776},   {3.15, 642},  {4.0, 512},   {5.0, 409},   {6.3, 323},
    {8.0, 253},   {10.0, 202},  {12.5, 161},  {16.0, 125},  {20.0, 100},  {25.0, 80.0},
    {31.5, 63.2}, {40.0, 49.4}, {50.0, 38.8}, {63.0, 29.5}, {80.0, 21.1},
};

// The analog weighting of ISO 2631-1 Annex A at f, from its parameters, in the
// standard's own form: Hh Hl Ht Hs with p = j 2 pi f.
double analog_magnitude(const WeightingParams& w, double f_hz) {
    using C = std::complex<double>;
    const C p(0.0, 2.0 * M_PI * f_hz);
    const double w1 = 2 * M_PI * w.f1_hz, w2 = 2 * M_PI * w.f2_hz, q1 = 1.0 / std::sqrt(2.0);
    C h = 1.0 / (1.0 + w1 / (q1 * p) + (w1 / p) * (w1 / p));  // high pass
    h *= 1.0 / (1.0 + p / (q1 * w2) + (p / w2) * (p / w2));   // low pass
    if (w.f3_hz > 0) {
        const double w3 = 2 * M_PI * w.f3_hz, w4 = 2 * M_PI * w.f4_hz;
        h *= (1.0 + p / w3) / (1.0 + p / (w.q4 * w4) + (p / w4) * (p / w4));
    }
    if (w.f5_hz > 0) {
        const double w5 = 2 * M_PI * w.f5_hz, w6 = 2 * M_PI * w.f6_hz;
        h *= (1.0 + p / (w.q5 * w5) + (p / w5) * (p / w5)) / (1.0 + p / (w.q6 * w6) + (p / w6) * (p / w6)) *
             (w5 / w6) * (w5 / w6);
    }
    return std::abs(h);
}

// The digital response of a filter's sections (as its scalar holds them) at f.
template <typename S>
double digital_magnitude(const FrequencyWeighting<S>& filter, double f_hz, double dt_s) {
    const std::complex<double> z1 = std::polar(1.0, -2.0 * M_PI * f_hz * dt_s);  // z^-1
    std::complex<double> h = 1.0;
    for (std::size_t i = 0; i < filter.sections(); ++i) {
        const WeightingSection s = filter.section(i);
        const double b1 = s.zs - s.b0 - s.b2, a1 = s.ps - 1.0 - s.a2;
        h *= (s.b0 + b1 * z1 + s.b2 * z1 * z1) / (1.0 + a1 * z1 + s.a2 * z1 * z1);
    }
    return std::abs(h);
}

template <typename S>
class FrequencyWeightingTyped : public ::testing::Test {};
using Scalars = ::testing::Types<double, float, FixedScalar<>>;
TYPED_TEST_SUITE(FrequencyWeightingTyped, Scalars);

template <typename S>
void expect_table(const WeightingParams& w, const TableRow (&table)[23], const char* name) {
    FrequencyWeighting<S> filter;
    ASSERT_EQ(filter.initialize(w, 0.001), WeightingStatus::ok);
    for (const TableRow& row : table) {
        const double db =
            20.0 * std::log10(digital_magnitude(filter, row.f_hz, 0.001) / (row.factor_x1000 / 1000.0));
        // The bars at a 1 ms step: 0.1 dB to 20 Hz, 0.5 dB to 80 Hz. The table's
        // three digits round by at most 0.033 dB (0.5 in 132), inside either bar.
        EXPECT_LT(std::fabs(db), row.f_hz <= 20.0 ? 0.1 : 0.5) << name << " at " << row.f_hz << " Hz";
    }
}

TYPED_TEST(FrequencyWeightingTyped, WkMatchesTheStandardsTableAtOneMillisecond) {
    expect_table<TypeParam>(kWeightingWk, kWkTable, "Wk");
}

TYPED_TEST(FrequencyWeightingTyped, WdMatchesTheStandardsTableAtOneMillisecond) {
    expect_table<TypeParam>(kWeightingWd, kWdTable, "Wd");
}

TEST(FrequencyWeighting, WkIsCloseToTheAnalogDefinitionWellBelowTheBandLimit) {
    // Bilinear with each section prewarped at its poles: below 20 Hz the digital
    // response is the analog's within 0.02 dB at 1 ms (the frequency warping at 20 Hz
    // is 0.13 %); at 80 Hz the a-v transition's warping leaves it 0.2 dB low.
    for (const WeightingParams& w : {kWeightingWk, kWeightingWd, kWeightingWe}) {
        FrequencyWeighting<double> filter;
        ASSERT_EQ(filter.initialize(w, 0.001), WeightingStatus::ok);
        for (double f = 0.1; f <= 80.0; f *= 1.05) {
            const double db = 20.0 * std::log10(digital_magnitude(filter, f, 0.001) / analog_magnitude(w, f));
            EXPECT_LT(std::fabs(db), f <= 20.0 ? 0.02 : 0.25) << f << " Hz";
        }
    }
}

// The RMS of a sine of amplitude a at f through the running filter, over whole
// periods after the filter has settled.
template <typename S>
double weighted_sine_rms(const WeightingParams& w, double f_hz, double a, double dt_s) {
    FrequencyWeighting<S> filter;
    EXPECT_EQ(filter.initialize(w, dt_s), WeightingStatus::ok);
    using G = typename FrequencyWeighting<S>::G;
    // The 0.4 Hz high pass decays as exp(-1.78 t): 20 s leave e^-35 of the start.
    const long settle = std::lround(20.0 / dt_s);
    const long periods = std::max(1L, std::lround(std::ceil(20.0 * f_hz)));
    const long n = std::lround(static_cast<double>(periods) / f_hz / dt_s);
    double sum = 0.0;
    for (long i = 0; i < settle + n; ++i) {
        const double x = a * std::sin(2.0 * M_PI * f_hz * static_cast<double>(i) * dt_s);
        const double y = as_double(filter.step(lit<G>(x)));
        if (i >= settle) sum += y * y;
    }
    return std::sqrt(sum / static_cast<double>(n));
}

constexpr double kSineFrequencies[] = {0.5, 1.0, 2.0, 4.0, 6.3, 8.0, 16.0, 31.5, 63.0};

TYPED_TEST(FrequencyWeightingTyped, SinesHaveTheirKnownWeightedRms) {
    // A sine of amplitude a has RMS a / sqrt(2); weighted, a |Wk(f)| / sqrt(2), with
    // |Wk(f)| of the analog definition. The bar is the design's own deviation from the
    // analog (previous test) plus the 1 ms sampling of the RMS: 0.3 % (0.026 dB) to
    // 16 Hz, 3 % above.
    for (double f : kSineFrequencies) {
        const double a = 0.8;
        const double expected = a / std::sqrt(2.0) * analog_magnitude(kWeightingWk, f);
        const double got = weighted_sine_rms<TypeParam>(kWeightingWk, f, a, 0.001);
        EXPECT_NEAR(got / expected, 1.0, f <= 16.0 ? 0.003 : 0.03) << f << " Hz";
    }
}

TYPED_TEST(FrequencyWeightingTyped, WeightedRmsAgreesWithDoubleWithinATenthOfAPercent) {
    // The bar: float and fixed point within 0.1 % of double's weighted RMS,
    // on sines (small and large: 0.01 and 5 m/s^2) and on broadband noise carrying
    // gravity's 9.81 m/s^2 as a measured accelerometer does.
    for (double f : kSineFrequencies)
        for (double a : {0.01, 5.0}) {
            const double reference = weighted_sine_rms<double>(kWeightingWk, f, a, 0.001);
            EXPECT_NEAR(weighted_sine_rms<TypeParam>(kWeightingWk, f, a, 0.001) / reference, 1.0, 1e-3)
                << f << " Hz, " << a << " m/s^2";
        }
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.5);
    FrequencyWeighting<double> reference;
    FrequencyWeighting<TypeParam> filter;
    ASSERT_EQ(reference.initialize(kWeightingWk, 0.001), WeightingStatus::ok);
    ASSERT_EQ(filter.initialize(kWeightingWk, 0.001), WeightingStatus::ok);
    using G = typename FrequencyWeighting<TypeParam>::G;
    double sum_ref = 0.0, sum = 0.0;
    for (int i = 0; i < 120000; ++i) {
        const double x = 9.81 + noise(rng);
        const double yr = reference.step(x);
        const double y = as_double(filter.step(lit<G>(x)));
        if (i >= 20000) sum_ref += yr * yr, sum += y * y;
    }
    EXPECT_NEAR(std::sqrt(sum / sum_ref), 1.0, 1e-3);
}

TYPED_TEST(FrequencyWeightingTyped, GravityAloneIsWeightedToNothing) {
    // The high pass has an exact zero at 0 Hz (zs = 0): a constant 9.81 m/s^2 leaves
    // nothing after it has died away (e^-1.78 t: below 1e-9 of it after 15 s).
    FrequencyWeighting<TypeParam> filter;
    ASSERT_EQ(filter.initialize(kWeightingWk, 0.001), WeightingStatus::ok);
    using G = typename FrequencyWeighting<TypeParam>::G;
    double y = 1.0;
    for (int i = 0; i < 20000; ++i) y = as_double(filter.step(lit<G>(9.81)));
    EXPECT_LT(std::fabs(y), 1e-5);  // fixed point's resolution is 1.9e-6 m/s^2
}

TEST(FrequencyWeighting, SectionsKeepTheStatedHeadroom) {
    // frequency_weighting.hpp's headroom: the l1 norm of each section's impulse
    // response (the largest output a bounded input can give) is below 4.
    for (const WeightingParams& w : {kWeightingWk, kWeightingWd, kWeightingWe}) {
        const WeightingDesign d = design_weighting(w, 0.001);
        ASSERT_EQ(d.status, WeightingStatus::ok);
        for (std::size_t i = 0; i < d.count; ++i) {
            const WeightingSection& s = d.sections[i];
            const double b1 = s.zs - s.b0 - s.b2, a1 = s.ps - 1.0 - s.a2;
            double x1 = 0, x2 = 0, y1 = 0, y2 = 0, l1 = 0;
            for (int n = 0; n < 200000; ++n) {
                const double x = n == 0 ? 1.0 : 0.0;
                const double y = s.b0 * x + b1 * x1 + s.b2 * x2 - a1 * y1 - s.a2 * y2;
                x2 = x1, x1 = x, y2 = y1, y1 = y;
                l1 += std::fabs(y);
            }
            EXPECT_LT(l1, 4.0) << "section " << i;
        }
    }
}

TEST(FrequencyWeighting, RefusesStepsItCannotDesignFor) {
    FrequencyWeighting<double> filter;
    EXPECT_EQ(filter.initialize(kWeightingWk, 0.0), WeightingStatus::bad_step);
    EXPECT_EQ(filter.initialize(kWeightingWk, NAN), WeightingStatus::bad_step);
    EXPECT_EQ(filter.initialize(kWeightingWk, 0.005), WeightingStatus::step_too_long);  // 100 Hz at Nyquist
    EXPECT_FALSE(filter.ready());
    EXPECT_EQ(filter.step(1.0), 0.0);  // a filter that failed to initialise gives nothing
    WeightingParams bad = kWeightingWk;
    bad.q5 = -1.0;
    EXPECT_EQ(filter.initialize(bad, 0.001), WeightingStatus::bad_parameters);
    EXPECT_EQ(filter.initialize(kWeightingWk, 0.002), WeightingStatus::ok);
    EXPECT_EQ(filter.sections(), 4u);
    EXPECT_EQ(FrequencyWeighting<FixedScalar<>>().initialize(kWeightingWd, 0.001), WeightingStatus::ok);
}

}  // namespace
}  // namespace halftruck
