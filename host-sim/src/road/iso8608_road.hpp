// ISO 8608 random roads (spec section 8): a sum of sinusoids with seeded random
// phases whose displacement PSD is G_d(n) = G_d(n0) (n / n0)^-2, n0 = 0.1 cycle/m,
// over 0.011 to 2.83 cycle/m, band-limited to what the spacing can carry.
#pragma once

#include <cstdint>

#include "road/road_csv.hpp"

namespace halftruck::host {

// G_d(n0) of a class 'A'..'H' in m^3 (geometric means 16e-6 ... 262144e-6).
// InputError for any other letter.
double iso8608_gd_n0(char road_class);

// The road's PSD at spatial frequency n (cycle/m), m^3.
double iso8608_psd(char road_class, double n_cycles_per_m);

// A profile of `length_m` at `spacing_m`, starting at distance 0 and elevation 0
// (the elevations are relative to the first sample, as every profile's). The
// sinusoids sit on the grid k / length_m, one per frequency line in the band
// that the spacing can carry: from 0.011 cycle/m to below the spacing's Nyquist
// frequency 1 / (2 spacing_m) or 2.83 cycle/m, whichever is lower. On that grid
// and in that band the profile has exactly the class's PSD; above it, none
// (a coarse spacing is a band-limited road, not an aliased one). The same seed gives the
// same profile on every machine (the generator and the phases are our own).
// InputError for a length, spacing or sample count out of range.
RoadProfile iso8608_profile(char road_class, double length_m, double spacing_m, std::uint64_t seed);

// A second wheel track correlated with the first by `correlation` (0 to 1):
// rho * first + sqrt(1 - rho^2) * an independent profile of the same class, so
// it has the same PSD and, at every frequency, the coherence rho^2. The
// independent part comes from a seed derived from `seed`.
RoadProfile iso8608_second_track(const RoadProfile& first, char road_class, double length_m, double spacing_m,
                                 std::uint64_t seed, double correlation);

}  // namespace halftruck::host
