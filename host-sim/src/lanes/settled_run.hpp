// A core run (ComfortRun) taken to its end, or to where it has settled
// (settled_tail.hpp): then its verdict and peak are those of the whole run,
// and its remaining steps are not run. Host only: the limit search's core
// runs (batched_limit.cpp, comfort_limit.cpp).
#pragma once

#include <cstdint>
#include <limits>

#include "halftruck/comfort/comfort_run.hpp"
#include "halftruck/model/run_length.hpp"
#include "lanes/settled_tail.hpp"

namespace halftruck::host {

template <typename S>
class SettledRun {
public:
    // `settle` false, a run judged by ISO 2631-1 (its ring holds Wk(acc),
    // which the bound does not cover), a truck or road it does not hold for:
    // every run goes to its end.
    SettledRun(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
               double dt_s, bool weighted, bool settle)
        : wheelbase_m_(params.wheelbase_m()), start_m_(default_start_m(road)), dt_s_(dt_s) {
        settle_ = settle && !weighted && tail_.setup(params, features) &&
                  SettledTail::level_from(road, level_from_m_, level_m_);
    }

    // Advances a started run to its end or until it has settled; the steps
    // it did not run (0: it ran to its end).
    template <std::size_t Capacity, std::size_t IsoCapacity>
    std::uint64_t finish(ComfortRun<S, Capacity, IsoCapacity>& run) const {
        const std::uint64_t level_from =
            settle_ ? SettledTail::level_from_steps(level_from_m_, wheelbase_m_, start_m_, dt_s_,
                                                    run.speed_kmh() / 3.6, kMaxRunSteps)
                    : UINT64_MAX;
        while (!run.finished()) {
            const std::uint64_t done = run.steps_done();
            run.advance(done < level_from ? level_from - done : SettledTail::kLookEvery);
            if (!run.finished() && run.steps_done() >= level_from && settled(run))
                return run.total_steps() - run.steps_done();
        }
        return 0;
    }

private:
    template <std::size_t Capacity, std::size_t IsoCapacity>
    bool settled(const ComfortRun<S, Capacity, IsoCapacity>& run) const {
        return tail_.settled(as_double(run.running_rms().sum_of_squares()),
                             as_double(run.peak_sum_of_squares()),
                             tail_.energy_j(tail_state(run.simulation().state()), level_m_),
                             run.total_steps() - run.steps_done(), run.running_rms().window_entries(),
                             static_cast<double>(std::numeric_limits<S>::epsilon()));
    }

    SettledTail tail_{};
    bool settle_ = false;
    double wheelbase_m_ = 0.0, start_m_ = 0.0, dt_s_ = 0.0;
    double level_from_m_ = 0.0, level_m_ = 0.0;
};

}  // namespace halftruck::host
