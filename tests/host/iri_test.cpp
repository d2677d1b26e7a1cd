// The International Roughness Index against computations written independently
// of the product's state-transition matrix: the golden car's closed-form
// frequency response to sinusoids, and a Runge-Kutta integration of its
// equations over a random road.
#include "road/iri.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "input_error_message.hpp"
#include "road/iso8608_road.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;

constexpr double kK1 = 653.0, kK2 = 63.3, kC = 6.0, kMu = 0.15, kV = 80.0 / 3.6;

RoadProfile sinusoid(double amplitude_m, double wavelength_m, double length_m, double spacing_m) {
    RoadProfile p;
    const auto n = static_cast<std::size_t>(std::llround(length_m / spacing_m)) + 1;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = static_cast<double>(i) * spacing_m;
        p.distance_m.push_back(x);
        p.elevation_m.push_back(amplitude_m * std::sin(2.0 * M_PI * x / wavelength_m));
    }
    return p;
}

// The steady response of the golden car to y = A sin(2 pi x / L) at 80 km/h:
// with s = i omega, G = k2 + c s, the unsprung mass follows
// Zu = k1 Y / (mu s^2 + k1 + G s^2 / (s^2 + G)) and the stroke D = -Zu s^2 / (s^2 + G).
// The mean of |stroke rate| over a period is (2 / pi) |s D|; per metre travelled,
// divided by V. The 250 mm moving average scales the slope by sin(pi b / L) / (pi b / L).
double closed_form_iri(double amplitude_m, double wavelength_m) {
    const double omega = 2.0 * M_PI * kV / wavelength_m;
    const std::complex<double> s(0.0, omega);
    const std::complex<double> g = kK2 + kC * s;
    const std::complex<double> zu = kK1 * amplitude_m / (kMu * s * s + kK1 + g * s * s / (s * s + g));
    const std::complex<double> stroke = -zu * s * s / (s * s + g);
    const double b = 0.25;
    const double smoothing = std::sin(M_PI * b / wavelength_m) / (M_PI * b / wavelength_m);
    return 1000.0 * (2.0 / M_PI) * std::abs(s * stroke) / kV * smoothing;
}

TEST(Iri, SinusoidsMatchTheGoldenCarsClosedFormResponse) {
    // Across the band the IRI weighs: the wheel-hop resonance near 2 m, the body's near 15 m.
    for (double wavelength : {1.25, 2.0, 2.5, 5.0, 10.0, 15.0, 30.0}) {
        const double amplitude = 0.002;
        const RoadProfile p = sinusoid(amplitude, wavelength, 200.0 * wavelength, 0.025);
        const IriResult r = road_iri(p, "sine");
        const double expected = closed_form_iri(amplitude, wavelength);
        // 1 %: the start from rest on the initial slope decays within ~25 m of 200
        // wavelengths (<= 0.5 %), and the linear interpolation between samples
        // 25 mm apart changes the amplitude by (pi dx / L)^2 / 3 <= 0.14 %.
        EXPECT_NEAR(r.iri_m_per_km / expected, 1.0, 0.01) << "wavelength " << wavelength << " m";
        EXPECT_EQ(r.base_samples, 10u);
        EXPECT_FALSE(r.resampled);
    }
}

// The golden car integrated by classical Runge-Kutta in time, 16 sub-steps per
// sample, with the smoothed slope held over each sample as ASTM E1926 holds it.
double rk4_iri(const RoadProfile& p) {
    const double dx = p.distance_m[1] - p.distance_m[0];
    const auto base = static_cast<std::size_t>(std::lround(0.25 / dx));
    const auto& y = p.elevation_m;
    const std::size_t lead = static_cast<std::size_t>(std::lround(11.0 / dx));
    const double s0 = (y[lead] - y[0]) / 11.0;
    double x[4] = {s0, 0.0, s0, 0.0};  // sprung slope, its rate, unsprung slope, its rate
    const auto f = [](const double* st, double input, double* d) {
        const double spring = kK2 * (st[2] - st[0]) + kC * (st[3] - st[1]);
        d[0] = st[1];
        d[1] = spring;
        d[2] = st[3];
        d[3] = (-spring + kK1 * (input - st[2])) / kMu;
    };
    const int sub = 16;
    const double h = dx / kV / sub;
    double sum = 0.0;
    const std::size_t steps = y.size() - base;
    for (std::size_t i = 0; i < steps; ++i) {
        const double slope = (y[i + base] - y[i]) / (static_cast<double>(base) * dx);
        for (int k = 0; k < sub; ++k) {
            double k1[4], k2[4], k3[4], k4[4], t[4];
            f(x, slope, k1);
            for (int j = 0; j < 4; ++j) t[j] = x[j] + 0.5 * h * k1[j];
            f(t, slope, k2);
            for (int j = 0; j < 4; ++j) t[j] = x[j] + 0.5 * h * k2[j];
            f(t, slope, k3);
            for (int j = 0; j < 4; ++j) t[j] = x[j] + h * k3[j];
            f(t, slope, k4);
            for (int j = 0; j < 4; ++j) x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        sum += std::fabs(x[0] - x[2]);
    }
    return 1000.0 * sum / static_cast<double>(steps);
}

TEST(Iri, ARandomRoadMatchesARungeKuttaIntegrationOfTheGoldenCar) {
    for (char road_class : {'A', 'C'}) {
        const RoadProfile p = iso8608_profile(road_class, 400.0, 0.05, 11);
        const double ours = road_iri(p, "iso").iri_m_per_km;
        // RK4 with h = 140 us against the wheel's 60 rad/s: a local error of
        // (h omega)^5 / 120 per sub-step, far below the 1e-4 asked.
        EXPECT_NEAR(ours / rk4_iri(p), 1.0, 1e-4) << road_class;
    }
    // The classes' IRI as road agencies see them: class A is a new motorway
    // (about 1 m/km), class C a poor road (several m/km); each class doubles the amplitude.
    const double a = road_iri(iso8608_profile('A', 1000.0, 0.05, 3), "a").iri_m_per_km;
    const double c = road_iri(iso8608_profile('C', 1000.0, 0.05, 3), "c").iri_m_per_km;
    EXPECT_GT(a, 0.5);
    EXPECT_LT(a, 2.5);
    EXPECT_NEAR(c / a, 4.0, 1e-9);  // the same phases, amplitudes x 2 per class: IRI is linear
}

TEST(Iri, AConstantGradeHasNoRoughnessAndTheIndexIsLinearInHeight) {
    RoadProfile ramp;
    for (int i = 0; i <= 4000; ++i) {
        ramp.distance_m.push_back(0.05 * i);
        ramp.elevation_m.push_back(0.03 * 0.05 * i + 12.0);
    }
    EXPECT_NEAR(road_iri(ramp, "ramp").iri_m_per_km, 0.0, 1e-9);  // the car starts on the grade
    RoadProfile bump = sinusoid(0.001, 8.0, 400.0, 0.05), twice = bump;
    for (double& z : twice.elevation_m) z *= 2.0;
    EXPECT_NEAR(road_iri(twice, "2").iri_m_per_km, 2.0 * road_iri(bump, "1").iri_m_per_km, 1e-12);
}

TEST(Iri, SegmentsSeeWhereTheRoadIsRough) {
    RoadProfile p = iso8608_profile('A', 600.0, 0.05, 5);
    const RoadProfile rough = iso8608_profile('D', 600.0, 0.05, 6);
    for (std::size_t i = 0; i < p.elevation_m.size(); ++i)
        if (p.distance_m[i] >= 400.0) p.elevation_m[i] += rough.elevation_m[i] - rough.elevation_m[8000];
    const IriResult r = road_iri(p, "p", 100.0);
    ASSERT_EQ(r.segments.size(), 6u);
    EXPECT_EQ(r.segments[0].from_m, 0.0);
    EXPECT_EQ(r.segments[5].to_m, 600.0);
    EXPECT_GT(r.segments[4].iri_m_per_km, 4.0 * r.segments[2].iri_m_per_km);
    // The steps' mean over segments of equal counts is the whole's mean.
    double sum = 0.0;
    for (const IriSegment& s : r.segments) sum += s.iri_m_per_km;
    EXPECT_NEAR(sum / 6.0, r.iri_m_per_km,
                0.002 * r.iri_m_per_km);  // the first and last hold 2 steps fewer of 2000
    // A remainder shorter than a step joins the segment before it.
    const IriResult odd = road_iri(p, "p", 599.99);
    ASSERT_EQ(odd.segments.size(), 1u);
    EXPECT_EQ(odd.segments[0].to_m, 600.0);
}

TEST(Iri, AnUnevenSpacingIsMadeUniformAndTooCoarseOrShortProfilesAreRefused) {
    RoadProfile even = sinusoid(0.002, 6.0, 300.0, 0.02), uneven;
    for (std::size_t i = 0; i < even.distance_m.size(); ++i) {
        if (i % 4 == 1) continue;  // one sample in four dropped: steps of 0.02 m and some of 0.04 m
        uneven.distance_m.push_back(even.distance_m[i]);
        uneven.elevation_m.push_back(even.elevation_m[i]);
    }
    const IriResult r = road_iri(uneven, "u");
    EXPECT_TRUE(r.resampled);
    EXPECT_NEAR(r.spacing_m, 0.02, 1e-12);  // the median of the steps, as computed from the distances
    // Linear interpolation over 40 mm of a 6 m wave: amplitude within 0.2 %.
    EXPECT_NEAR(r.iri_m_per_km / road_iri(even, "e").iri_m_per_km, 1.0, 0.005);
    EXPECT_THAT(input_error_message([] { road_iri(sinusoid(0.01, 10.0, 100.0, 0.5), "coarse.csv"); }),
                HasSubstr("coarse.csv: spacing 0.5 m is coarser than the 0.3 m the IRI needs"));
    EXPECT_THAT(input_error_message([] { road_iri(sinusoid(0.01, 10.0, 0.2, 0.05), "short.csv"); }),
                HasSubstr("short.csv: 5 samples at 0.05 m are too few"));
    EXPECT_THAT(input_error_message([] { road_iri(sinusoid(0.01, 10.0, 100.0, 0.05), "s.csv", 0.01); }),
                HasSubstr("s.csv: IRI segment 0 to 0.01 m holds no smoothed slope"));
}

}  // namespace
}  // namespace halftruck::host
