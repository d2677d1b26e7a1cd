// The ISO 2631-1 measures on signals whose values are known in closed form: a
// steady sine (aw = A |W| / sqrt 2, VDV = A |W| (3 T / 8)^(1/4), crest factor
// sqrt 2) and a one-second burst in a quiet minute (the MTVV is the burst's RMS,
// the overall aw its RMS diluted over the minute); the comfort reactions' bands;
// float and fixed point against double.
#include "halftruck/comfort/whole_body_vibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>
#include <random>

namespace halftruck {
namespace {

// |Wk(f)| of ISO 2631-1 Annex A, written here from the standard's parameters.
double wk_magnitude(double f_hz) {
    using C = std::complex<double>;
    const C p(0.0, 2.0 * M_PI * f_hz);
    const auto w = [](double f) { return 2.0 * M_PI * f; };
    const double q1 = 1.0 / std::sqrt(2.0);
    C h = 1.0 / (1.0 + w(0.4) / (q1 * p) + (w(0.4) / p) * (w(0.4) / p));
    h *= 1.0 / (1.0 + p / (q1 * w(100)) + (p / w(100)) * (p / w(100)));
    h *= (1.0 + p / w(12.5)) / (1.0 + p / (0.63 * w(12.5)) + (p / w(12.5)) * (p / w(12.5)));
    h *= (1.0 + p / (0.91 * w(2.37)) + (p / w(2.37)) * (p / w(2.37))) /
         (1.0 + p / (0.91 * w(3.35)) + (p / w(3.35)) * (p / w(3.35))) * (2.37 / 3.35) * (2.37 / 3.35);
    return std::abs(h);
}

using Signal = double (*)(double t_s);

template <typename S>
std::unique_ptr<WholeBodyVibration<S, 1000>> measure(Signal signal, double duration_s) {
    auto m = std::make_unique<WholeBodyVibration<S, 1000>>();
    EXPECT_EQ(m->initialize(kWeightingWk, 0.001, 1000), WeightingStatus::ok);
    using G = typename Quantities<S>::accel;
    const long n = std::lround(duration_s / 0.001);
    for (long i = 0; i < n; ++i) m->push(lit<G>(signal(static_cast<double>(i) * 0.001)));
    return m;
}

// A 4 Hz sine faded in over 10 s (sin^2 envelope), so that the weighting's
// start-up does not ring: a sine switched on at once overshoots by 3 %.
double envelope(double t) {
    return t < 10.0 ? std::pow(std::sin(M_PI * t / 20.0), 2) : 1.0;
}
double steady_sine(double t) {
    return 0.9 * envelope(t) * std::sin(2.0 * M_PI * 4.0 * t);
}
// 1 s of a 6.3 Hz sine from 30 s, in a quiet minute.
double burst(double t) {
    return t >= 30.0 && t < 31.0 ? 2.0 * std::sin(2.0 * M_PI * 6.3 * (t - 30.0)) : 0.0;
}

template <typename S>
class WholeBodyVibrationTyped : public ::testing::Test {};
using Scalars = ::testing::Types<double, float, FixedScalar<>>;
TYPED_TEST_SUITE(WholeBodyVibrationTyped, Scalars);

TYPED_TEST(WholeBodyVibrationTyped, SteadySineHasItsClosedForms) {
    const double duration = 120.0, peak = 0.9 * wk_magnitude(4.0);
    const auto m = measure<TypeParam>(steady_sine, duration);
    // The fade-in's envelope e: the integrals of e^2 and e^4 over its 10 s are
    // 10 x 3/8 and 10 x 35/128 (of sin^4 and sin^8), the sine's own mean square and
    // mean fourth power 1/2 and 3/8.
    const double aw = peak * std::sqrt((duration - 10.0 + 3.75) / (2.0 * duration));
    const double vdv = peak * std::pow(3.0 / 8.0 * (duration - 10.0 + 10.0 * 35.0 / 128.0), 0.25);
    // 0.3 %: the digital weighting's deviation from the analog at 4 Hz (0.01 dB,
    // frequency_weighting_test) and the slow envelope's own spectrum.
    EXPECT_NEAR(m->aw_mps2() / aw, 1.0, 3e-3);
    EXPECT_NEAR(m->mtvv_mps2() / (peak / std::sqrt(2.0)), 1.0, 3e-3);  // 4 whole periods a window
    EXPECT_NEAR(m->vdv_mps175() / vdv, 1.0, 3e-3);
    // The peak of a sine sampled at 1 ms of its 250 ms period is its amplitude
    // within 8e-5.
    EXPECT_NEAR(m->crest_factor() / (peak / aw), 1.0, 3e-3);
    EXPECT_EQ(m->comfort_reaction(), comfort_reaction_of(aw));
}

TYPED_TEST(WholeBodyVibrationTyped, OneSecondBurstIsTheMtvvAndIsDilutedInTheOverallRms) {
    const double peak = 2.0 * wk_magnitude(6.3), burst_rms = peak / std::sqrt(2.0);
    const auto m = measure<TypeParam>(burst, 60.0);
    // The weighting spreads the burst's edges over tens of milliseconds, a few per
    // cent of its second: the window that holds the burst sees it within 2 %, the
    // dose within 3 %.
    EXPECT_NEAR(m->mtvv_mps2() / burst_rms, 1.0, 0.02);
    EXPECT_NEAR(m->aw_mps2() / (burst_rms * std::sqrt(1.0 / 60.0)), 1.0, 0.02);
    EXPECT_NEAR(m->vdv_mps175() / (peak * std::pow(3.0 / 8.0, 0.25)), 1.0, 0.03);
    // The MTVV stands far above the overall aw (ISO 2631-1 6.3.3: the ratio 1.5 is
    // where the basic method underestimates): here sqrt(60) = 7.7.
    EXPECT_GT(m->mtvv_mps2() / m->aw_mps2(), 7.0);
    EXPECT_GT(m->crest_factor(), 9.0);  // sqrt 2 sqrt 60 = 11: the standard's 'above 9'
}

TEST(WholeBodyVibration, ComfortReactionsStartAtEachBandsLowerBound) {
    EXPECT_EQ(comfort_reaction_of(0.0), ComfortReaction::not_uncomfortable);
    EXPECT_EQ(comfort_reaction_of(0.3149), ComfortReaction::not_uncomfortable);
    EXPECT_EQ(comfort_reaction_of(0.315), ComfortReaction::a_little_uncomfortable);
    EXPECT_EQ(comfort_reaction_of(0.55), ComfortReaction::fairly_uncomfortable);  // both bands: the worse
    EXPECT_EQ(comfort_reaction_of(0.8), ComfortReaction::uncomfortable);
    EXPECT_EQ(comfort_reaction_of(1.3), ComfortReaction::very_uncomfortable);
    EXPECT_EQ(comfort_reaction_of(2.0), ComfortReaction::extremely_uncomfortable);
    EXPECT_STREQ(comfort_reaction_name(comfort_reaction_of(1.0)), "uncomfortable");
}

double road_like(double t) {
    // Body modes near 1.5 and 2 Hz, wheel hop near 10 Hz, and a bump at 20 s.
    return 0.4 * std::sin(2.0 * M_PI * 1.5 * t) + 0.25 * std::sin(2.0 * M_PI * 2.1 * t + 1.0) +
           0.1 * std::sin(2.0 * M_PI * 10.3 * t) +
           (t > 20.0 && t < 20.2 ? 3.0 * std::sin(M_PI * (t - 20.0) / 0.2) : 0.0);
}

TYPED_TEST(WholeBodyVibrationTyped, FloatAndFixedAgreeWithDoubleWithinATenthOfAPercent) {
    const auto reference = measure<double>(road_like, 40.0);
    const auto m = measure<TypeParam>(road_like, 40.0);
    EXPECT_NEAR(m->aw_mps2() / reference->aw_mps2(), 1.0, 1e-3);
    EXPECT_NEAR(m->mtvv_mps2() / reference->mtvv_mps2(), 1.0, 1e-3);
    EXPECT_NEAR(m->vdv_mps175() / reference->vdv_mps175(), 1.0, 1e-3);
    EXPECT_NEAR(m->crest_factor() / reference->crest_factor(), 1.0, 1e-3);
}

TEST(WholeBodyVibration, RefusesAWindowItCannotHold) {
    WholeBodyVibration<double, 100> m;
    EXPECT_EQ(m.initialize(kWeightingWk, 0.001, 1000), WeightingStatus::bad_step);
    EXPECT_FALSE(m.ready());
    EXPECT_EQ(m.push(1.0), 0.0);
    EXPECT_EQ(m.initialize(kWeightingWk, 0.001, 100, 10), WeightingStatus::ok);  // 10 ms blocks
}

}  // namespace
}  // namespace halftruck
