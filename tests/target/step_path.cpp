// The model's step over the ECU's road, a route in flash, compiled on its own so
// that check_step_path.cmake can read what its object file needs from outside:
// no double-precision routine (__aeabi_d*, __aeabi_*2d, __*df*) and no libm call
// (sin, cos, sqrt, ...), nor does the Wk weighting's sample into its running RMS.
// Every template the step uses is instantiated here, so
// anything it calls that is not in this object is a library routine.
//
// Out of the checked path, by an explicit instantiation declaration: the lookup
// of the roads an ECU does not drive (obstacles and profiles, RoadSource::
// feature_at), whose long spans and unevenly spaced samples are still worked out
// in double. A flat road and a route never reach it.
#include "halftruck/comfort/frequency_weighting.hpp"
#include "halftruck/comfort/running_rms.hpp"
#include "halftruck/model/ride_simulation.hpp"
#include "target_config.hpp"

namespace halftruck {
extern template RoadPoint<selftest::TargetScalar> RoadSource<selftest::TargetScalar>::feature_at(
    Position<selftest::TargetScalar>) const;
}  // namespace halftruck

using halftruck::selftest::TargetScalar;

// One step of the model (four evaluations, eight road lookups).
void step_path_step(halftruck::RideSimulation<TargetScalar>& sim) {
    sim.step();
}

// A new speed between steps (the monitor's twin sets one every tick).
void step_path_set_speed(halftruck::RideSimulation<TargetScalar>& sim,
                         halftruck::Quantities<TargetScalar>::velocity speed_mps) {
    sim.set_speed_mps(speed_mps);
}

// The road under a wheel.
halftruck::RoadPoint<TargetScalar> step_path_road_at(const halftruck::RoadSource<TargetScalar>& road,
                                                     halftruck::Position<TargetScalar> x) {
    return road.at(x);
}

// ISO 2631-1 in the tick: one sample through the Wk weighting (four sections,
// the coefficients designed at set-up) into the 1 s running RMS, and the
// threshold's comparison as the monitor makes it, on sums of squares.
bool step_path_weighted_sample(halftruck::WeightingHistory<TargetScalar>& history,
                               const halftruck::WeightingCoefficients<TargetScalar>& wk,
                               halftruck::RunningRms<TargetScalar, 100>& ring,
                               halftruck::Quantities<TargetScalar>::accel acc,
                               halftruck::Quantities<TargetScalar>::square on_sum) {
    ring.push(history.step(wk, acc));
    return ring.sum_of_squares() > on_sum;
}
