// What a road costs to make and to measure, host: an ISO 8608 road of 1, 10
// and 100 km at 0.05 m by the inverse FFT (issue 15: the sum of one sinusoid
// per line over every sample took 0.14 s, 15 s and about 25 min), the same
// sum for 1 km beside it, and the IRI of a 10 km profile.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "road/iri.hpp"
#include "road/iso8608_road.hpp"

namespace {

using halftruck::host::iso8608_profile;

void BM_Iso8608Fft(benchmark::State& state) {
    const double length_m = static_cast<double>(state.range(0));
    std::size_t samples = 0;
    for (auto _ : state) {
        const auto p = iso8608_profile('C', length_m, 0.05, 1);
        samples = p.elevation_m.size();
        benchmark::DoNotOptimize(p.elevation_m.data());
    }
    state.counters["length_km"] = length_m / 1000.0;
    state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_Iso8608Fft)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// The way it was: every line's cosine over every sample (with the phasor
// rotation the old generator used), for the comparison on this machine.
void BM_Iso8608SumOfSinusoids(benchmark::State& state) {
    const double length_m = static_cast<double>(state.range(0)), dx = 0.05;
    const auto count = static_cast<std::size_t>(std::llround(length_m / dx)) + 1;
    std::vector<double> z(count);
    for (auto _ : state) {
        std::fill(z.begin(), z.end(), 0.0);
        for (long k = static_cast<long>(std::ceil(0.011 * length_m)); k <= static_cast<long>(2.83 * length_m);
             ++k) {
            const double n = static_cast<double>(k) / length_m;
            const double a = std::sqrt(2.0 * halftruck::host::iso8608_psd('C', n) / length_m);
            const double c = std::cos(2.0 * M_PI * n * dx), s = std::sin(2.0 * M_PI * n * dx);
            double re = 1.0, im = 0.0;
            for (std::size_t i = 0; i < count; ++i) {
                z[i] += a * re;
                const double next = re * c - im * s;
                im = re * s + im * c;
                re = next;
            }
        }
        benchmark::DoNotOptimize(z.data());
    }
    state.counters["length_km"] = length_m / 1000.0;
}
BENCHMARK(BM_Iso8608SumOfSinusoids)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_Iri(benchmark::State& state) {
    const auto p = iso8608_profile('C', static_cast<double>(state.range(0)), 0.05, 1);
    double iri = 0.0;
    for (auto _ : state) {
        iri = halftruck::host::road_iri(p, "bench", 100.0).iri_m_per_km;
        benchmark::DoNotOptimize(iri);
    }
    state.counters["length_km"] = static_cast<double>(state.range(0)) / 1000.0;
    state.counters["iri_m_per_km"] = iri;
}
BENCHMARK(BM_Iri)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
