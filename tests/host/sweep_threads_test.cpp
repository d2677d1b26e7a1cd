// run_sweep on threads (speed_sweep.hpp): the points of 2 and 3 threads are
// those of one, bit for bit and in speed order; the progress callback counts
// every speed once, 1 to n, one call at a time; an error thrown in a worker
// reaches the caller with its message.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "cli/input_error.hpp"
#include "ride/speed_sweep.hpp"
#include "road/road_spec.hpp"

namespace halftruck::host {
namespace {

RideRunConfig sweep_threads_config(Scalar scalar) {
    RideRunConfig config;
    config.params = damped_example_truck();
    config.scalar = scalar;
    return config;
}

HostRoad sweep_threads_hump() {
    return HostRoad::from_spec(parse_road_spec("half-sine:height=0.06,length=10"));
}

// Bit for bit: a NaN (the ISO measures a step cannot carry) equals itself too.
bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same_points(const std::vector<SweepPoint>& a, const std::vector<SweepPoint>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        SCOPED_TRACE("speed " + std::to_string(a[i].speed_kmh) + " km/h");
        EXPECT_TRUE(same_bits(a[i].speed_kmh, b[i].speed_kmh));
        EXPECT_TRUE(same_bits(a[i].peak_rcl_db, b[i].peak_rcl_db));
        EXPECT_TRUE(same_bits(a[i].overall_rcl_db, b[i].overall_rcl_db));
        EXPECT_TRUE(same_bits(a[i].peak_acc_mps2, b[i].peak_acc_mps2));
        EXPECT_TRUE(same_bits(a[i].iso.mtvv_mps2, b[i].iso.mtvv_mps2));
        EXPECT_TRUE(same_bits(a[i].iso.aw_mps2, b[i].iso.aw_mps2));
        EXPECT_TRUE(same_bits(a[i].iso.vdv_mps175, b[i].iso.vdv_mps175));
        EXPECT_EQ(a[i].steps, b[i].steps);
        EXPECT_EQ(a[i].saturations, b[i].saturations);
    }
}

TEST(SweepThreads, PointsAreTheOneThreadPointsInSpeedOrder) {
    const HostRoad road = sweep_threads_hump();
    const std::vector<double> speeds = sweep_speeds(20.0, 40.0, 5.0);
    for (Scalar scalar : {Scalar::double_precision, Scalar::single_precision, Scalar::fixed_point}) {
        SCOPED_TRACE(scalar_name(scalar));
        const RideRunConfig config = sweep_threads_config(scalar);
        const auto one = run_sweep(road, config, speeds, {}, 1);
        ASSERT_EQ(one.size(), speeds.size());
        for (std::size_t i = 0; i < speeds.size(); ++i) EXPECT_EQ(one[i].speed_kmh, speeds[i]);
        // Different speeds give different runs: a mixed-up order would show.
        EXPECT_NE(one.front().peak_rcl_db, one.back().peak_rcl_db);
        for (unsigned threads : {2u, 3u}) {
            SCOPED_TRACE(std::to_string(threads) + " threads");
            expect_same_points(one, run_sweep(road, config, speeds, {}, threads));
        }
    }
}

TEST(SweepThreads, ProgressCountsEverySpeedOnceInOrder) {
    const std::vector<double> speeds = sweep_speeds(20.0, 40.0, 5.0);
    std::vector<std::pair<std::size_t, std::size_t>> calls;
    // Called under run_sweep's lock: a plain vector must do.
    const SweepProgress record = [&](std::size_t done, std::size_t total) {
        calls.emplace_back(done, total);
    };
    run_sweep(sweep_threads_hump(), sweep_threads_config(Scalar::double_precision), speeds, record, 3);
    ASSERT_EQ(calls.size(), speeds.size());
    for (std::size_t i = 0; i < calls.size(); ++i) {
        EXPECT_EQ(calls[i].first, i + 1);
        EXPECT_EQ(calls[i].second, speeds.size());
    }
}

TEST(SweepThreads, AnErrorInAWorkerReachesTheCaller) {
    const std::vector<double> speeds = sweep_speeds(20.0, 40.0, 5.0);
    const SweepProgress fail = [](std::size_t, std::size_t) {
        throw InputError("sweep: stopped by the test");
    };
    for (unsigned threads : {1u, 3u}) {
        SCOPED_TRACE(std::to_string(threads) + " threads");
        try {
            run_sweep(sweep_threads_hump(), sweep_threads_config(Scalar::double_precision), speeds, fail,
                      threads);
            ADD_FAILURE() << "no error reached the caller";
        } catch (const InputError& e) {
            EXPECT_STREQ(e.what(), "sweep: stopped by the test");
        }
    }
}

}  // namespace
}  // namespace halftruck::host
