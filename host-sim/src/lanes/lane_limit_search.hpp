// A comfort-limit search with ComfortLimitSearch's interface whose runs go in
// SIMD lanes (batched_limit.hpp), for code written against the core's search
// (LookaheadLimits::search_alone, the map builder's window searches). The
// search is run whole at start(); run(max_steps) then hands its model steps
// out at most max_steps a call, so steps() and status() move as the core's
// do for the same slices, and the answer is the core's. Where the lanes do not
// take the runs (lanes_run() false), the core's own search runs instead.
#pragma once

#include <cstdint>
#include <memory>

#include "halftruck/limit/comfort_limit_search.hpp"
#include "lanes/batched_limit.hpp"
#include "ride/ride_run.hpp"

namespace halftruck::host {

template <typename S>
class LaneLimitSearch {
public:
    explicit LaneLimitSearch(unsigned threads = 1) : threads_(threads) {}

    LimitStatus start(const VehicleParams& params, const ModelFeatures& features, const RoadSource<S>& road,
                      const LimitSearchConfig& config, const SpeedBand& band = SpeedBand{}) {
        handed_out_ = 0;
        lanes_ = batched_limit_search<S>(params, features, road, config, band, threads_, result_);
        if (lanes_) return status();
        if (!core_) core_ = std::make_unique<ComfortLimitSearch<S, kHostRmsCapacity>>();
        return core_->start(params, features, road, config, band);
    }

    LimitStatus run(std::uint64_t max_steps) {
        if (!lanes_) return core_->run(max_steps);
        const std::uint64_t left = result_.steps - handed_out_;
        handed_out_ += left < max_steps ? left : max_steps;
        return status();
    }

    LimitStatus status() const {
        if (!lanes_) return core_->status();
        return handed_out_ < result_.steps ? LimitStatus::running : result_.status;
    }
    std::uint64_t steps() const { return lanes_ ? handed_out_ : core_->steps(); }
    // The steps and the runs' start charges (LimitSearchConfig::run_start_steps):
    // the lanes are the host's, whose starts cost nothing.
    std::uint64_t spent() const { return lanes_ ? handed_out_ : core_->spent(); }
    std::uint64_t runs() const { return lanes_ ? result_.runs : core_->runs(); }
    double limit_kmh() const { return lanes_ ? result_.limit_kmh : core_->limit_kmh(); }
    double rcl_at_limit_db() const { return lanes_ ? result_.rcl_at_limit_db : core_->rcl_at_limit_db(); }
    double first_over_kmh() const { return lanes_ ? result_.first_over_kmh : core_->first_over_kmh(); }
    double checked_from_kmh() const { return lanes_ ? result_.checked_from_kmh : core_->checked_from_kmh(); }
    bool reached_top() const { return lanes_ ? result_.reached_top : core_->reached_top(); }
    Position<S> over_front_x_m() const {
        return lanes_ ? Position<S>(result_.over_front_x_m) : core_->over_front_x_m();
    }
    // The steps run in lanes, those run ahead included (0 where the core searched).
    std::uint64_t lane_steps() const { return lanes_ ? result_.lane_steps : 0; }

private:
    unsigned threads_ = 1;
    bool lanes_ = false;
    BatchedLimit result_{};
    std::uint64_t handed_out_ = 0;
    std::unique_ptr<ComfortLimitSearch<S, kHostRmsCapacity>> core_;
};

}  // namespace halftruck::host
