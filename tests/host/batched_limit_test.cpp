// The comfort-limit search with its runs in SIMD lanes on threads
// (batched_limit.hpp) against the core's one-speed-at-a-time search, the
// reference, on every kind of test road: the same status, limit, first speed
// over it, runs, model steps and place it went over, on 1 to 3 threads.
//
// Tolerances: float lanes do the core's float operations in its order, so
// every figure is equal bit for bit. Double lanes take the pitch's and a
// half-sine road's sine and cosine from polynomials within about an ulp of
// libm's (lane_trig.hpp), so
// a run's trajectory may differ from the core's by a few 1e-16 of itself: the
// verdicts, and so every speed the search tries, its runs and steps, are
// equal; the level at the limit within 1e-9 dB (a relative 1e-16 on a mean
// square moves the level by 4e-16 dB; 1e-9 leaves room for the sums of squares
// over a run and still shows a wrong run, which differs by 0.01 dB and more).
// Judged by ISO 2631-1 the level is the MTVV, 0.1 to 0.3 m/s^2 at the limit:
// 1e-9 m/s^2 is as loose there, and a run not weighted by Wk fails even the
// verdicts.
#include "lanes/batched_limit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "halftruck/limit/comfort_limit_search.hpp"
#include "ride/ride_run.hpp"
#include "road/iso8608_road.hpp"
#include "road/route_table.hpp"

namespace halftruck::host {
namespace {

template <typename S>
struct Case {
    std::string name;
    VehicleParams truck;
    ModelFeatures features;
    RoadSource<S> road;
    SweepConfig sweep{};
};

template <typename S>
void expect_same_as_core(const Case<S>& c, std::initializer_list<unsigned> thread_counts,
                         const MetricConfig& metric = MetricConfig{}) {
    LimitSearchConfig config;
    config.sweep = c.sweep;
    config.metric = metric;
    auto core = std::make_unique<ComfortLimitSearch<S, kHostRmsCapacity>>();
    core->start(c.truck, c.features, c.road, config);
    while (core->run(UINT64_MAX) == LimitStatus::running) {
    }
    for (unsigned threads : thread_counts) {
        SCOPED_TRACE(c.name + ", " + ScalarTraits<S>::name + ", " + std::to_string(threads) + " threads" +
                     (metric.metric == ComfortMetric::iso2631 ? ", ISO 2631-1" : ""));
        BatchedLimit lanes;
        ASSERT_TRUE(
            batched_limit_search<S>(c.truck, c.features, c.road, config, SpeedBand{}, threads, lanes));
        EXPECT_EQ(lanes.status, core->status());
        EXPECT_EQ(lanes.limit_kmh, core->limit_kmh());
        EXPECT_EQ(lanes.first_over_kmh, core->first_over_kmh());
        EXPECT_EQ(lanes.checked_from_kmh, core->checked_from_kmh());
        EXPECT_EQ(lanes.reached_top, core->reached_top());
        EXPECT_EQ(lanes.runs, core->runs());
        EXPECT_EQ(lanes.steps, core->steps());
        EXPECT_EQ(lanes.over_front_x_m, static_cast<double>(core->over_front_x_m()));
        if (sizeof(S) == 4)
            EXPECT_EQ(lanes.rcl_at_limit_db, core->rcl_at_limit_db());
        else
            EXPECT_NEAR(lanes.rcl_at_limit_db, core->rcl_at_limit_db(), 1e-9);
        EXPECT_GE(lanes.lane_runs, lanes.runs);  // every run the search asked for, and those run ahead
        // Every step of the runs asked for was run, but those of runs that had
        // settled (settled_tail.hpp), which steps counts as the core ran them.
        EXPECT_GE(lanes.lane_steps + lanes.core_steps + lanes.settled_steps, lanes.steps);
        EXPECT_LE(lanes.settled_steps, lanes.steps);
        if (threads == 1) {
            EXPECT_EQ(lanes.core_steps, 0u);  // one thread: the lanes must run ahead
        }
    }
}

// A 60 m ISO 8608 class A road (sampled at 5 cm), the tests' short stand-in
// for the 200 m of the benchmark; and a route window over a hump.
const RoadProfile& iso_road() {
    static const RoadProfile p = iso8608_profile('A', 60.0, 0.05, 1);
    return p;
}
const RouteTable& hump_route() {
    static const RouteTable t = [] {
        RoadProfile p;
        for (int i = 0; i <= 1600; ++i) {
            const double x = 0.05 * i;
            p.distance_m.push_back(x);
            p.elevation_m.push_back(x >= 20.0 && x <= 30.0 ? 0.06 * std::sin(M_PI * (x - 20.0) / 10.0) : 0.0);
        }
        return RouteTable::from_profile(p, "hump route");
    }();
    return t;
}

template <typename S>
std::vector<Case<S>> cases(std::vector<typename Quantities<S>::length>& heights) {
    const RoadProfile& iso = iso_road();
    heights.assign(iso.elevation_m.begin(), iso.elevation_m.end());
    const auto h = [](double m) { return lit<typename Quantities<S>::length>(m); };
    const VehicleParams damped = damped_example_truck(), paper = paper_truck();
    const ModelFeatures nl = ModelFeatures::nonlinear(), linear = ModelFeatures::linear();
    return {
        {"damped truck, half-sine hump 0.06 x 10 m", damped, nl,
         RoadSource<S>::half_sine(h(0.06), 10.0, 1.0)},
        {"linear model, the same hump", damped, linear, RoadSource<S>::half_sine(h(0.06), 10.0, 1.0)},
        {"paper truck, trapezoid 0.1 x 0.3 m (below range)", paper, nl,
         RoadSource<S>::trapezoid(h(0.1), 0.3, 0.1, 1.0)},
        {"paper truck, half-sine 0.1 x 1 m, wheels off the road", paper, nl,
         RoadSource<S>::half_sine(h(0.1), 1.0, 1.0), SweepConfig{1.0, 40.0, 1.0, 0.1}},
        {"damped truck, 60 m ISO 8608 class A", damped, nl,
         RoadSource<S>::profile({iso.distance_m.data(), iso.distance_m.size()},
                                {heights.data(), heights.size()})},
        {"damped truck, a route window over a hump", damped, nl,
         RoadSource<S>::route(&hump_route().route(), Position<S>(10.0), Position<S>(60.0))},
        {"flat road (above range)", damped, nl, RoadSource<S>::flat(), SweepConfig{5.0, 12.0, 1.0, 0.1}},
        {"damped truck, hump, coarse sweep and a fine bisection", damped, nl,
         RoadSource<S>::half_sine(h(0.06), 10.0, 1.0), SweepConfig{5.0, 150.0, 7.0, 0.01}},
    };
}

TEST(BatchedLimit, DoubleLanesGiveTheCoresSearchOnEveryTestRoad) {
    std::vector<double> heights;
    for (const auto& c : cases<double>(heights)) expect_same_as_core(c, {1u, 2u, 3u});
}

TEST(BatchedLimit, FloatLanesGiveTheCoresSearchBitForBit) {
    std::vector<float> heights;
    for (const auto& c : cases<float>(heights)) expect_same_as_core(c, {1u, 3u});
}

// Judged by ISO 2631-1's MTVV (the map's and limit's --metric iso2631): each
// lane weights its samples by Wk in the core's WeightingHistory before its
// ring, as ComfortRun::start_weighted does; the same tolerances (above). The
// limit of 0.315 m/s^2 (the metric's default) and a stricter one, so that the
// searches stop at other speeds.
TEST(BatchedLimit, LanesJudgedByIso2631GiveTheCoresSearchOnEveryTestRoad) {
    for (const double limit_mps2 : {kIsoComfortLimitMps2, 0.1}) {
        const MetricConfig iso{ComfortMetric::iso2631, limit_mps2};
        std::vector<double> heights;
        for (const auto& c : cases<double>(heights)) expect_same_as_core(c, {1u, 2u}, iso);
        std::vector<float> float_heights;
        for (const auto& c : cases<float>(float_heights)) expect_same_as_core(c, {1u, 3u}, iso);
    }
}

TEST(BatchedLimit, AnIso2631LimitTheCoreRefusesIsLeftToTheCore) {
    for (const double limit_mps2 : {0.0, -1.0, __builtin_nan("")}) {
        LimitSearchConfig config;
        config.metric = {ComfortMetric::iso2631, limit_mps2};
        BatchedLimit out;
        EXPECT_FALSE(batched_limit_search<double>(damped_example_truck(), ModelFeatures::nonlinear(),
                                                  RoadSource<double>::half_sine(0.06, 10.0, 1.0), config,
                                                  SpeedBand{}, 2, out))
            << limit_mps2;
        EXPECT_EQ(out.lane_steps, 0u);
    }
}

TEST(BatchedLimit, ModelsTheLanesDoNotRunAreLeftToTheCore) {
    ModelFeatures mixed = ModelFeatures::nonlinear();
    mixed.bump_stop = false;
    BatchedLimit out;
    EXPECT_FALSE(batched_limit_search<double>(damped_example_truck(), mixed,
                                              RoadSource<double>::half_sine(0.06, 10.0, 1.0),
                                              LimitSearchConfig{}, SpeedBand{}, 2, out));
    EXPECT_EQ(out.lane_steps, 0u);  // nothing run
}

}  // namespace
}  // namespace halftruck::host
