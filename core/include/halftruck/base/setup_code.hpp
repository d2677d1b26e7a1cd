// Set-up code compiled for size, whatever the rest of its translation unit is
// compiled for: the ECU firmware's tick stays at its build's level (the
// Cortex-M3's -O2, where the fixed-point operations are inlined) while what
// runs once before the first tick costs little flash (docs/ecu.md, "The
// budget").
//
// HALFTRUCK_SETUP, for the checks of a calibration or a truck's parameters
// (long chains of comparisons in double, calling nothing of the tick's):
// cold, and with GCC optimising, -Os for the function itself (the M3's
// calibration check: 3.5 KiB at -O2, 1.2 at -Os; cold alone keeps it at 3.5).
// Clang (the fuzzers) has no optimize attribute: cold alone; an unoptimised
// build stays unoptimised.
//
// The set-up that calls the tick's own inline functions (the monitor's and
// the look-ahead's initialize(), a map's opening, the model's coefficients)
// is [[gnu::cold]] alone: an -Os function takes no -O2 function inline but the
// cheapest, so each of those would need a copy out of line (at -Os for all of
// them the M3's image is 240 bytes larger than so).
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__)
#define HALFTRUCK_SETUP [[gnu::cold, gnu::optimize("Os")]]
#else
#define HALFTRUCK_SETUP [[gnu::cold]]
#endif
