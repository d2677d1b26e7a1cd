// The overall RCL of a very long float run: tens of millions of squares summed
// in float once lost a tenth of their sum (103.91 against 104.37 dB over 60 km
// at 5 km/h). The run's overall level must be that of its own samples summed in
// double; the running RMS over the same run must stay that of its last window.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "halftruck/comfort/comfort_run.hpp"
#include "halftruck/comfort/ride_comfort.hpp"
#include "halftruck/scalar/run_sum.hpp"

namespace halftruck {
namespace {

// A rough, endless-looking road: a few incommensurate waves of millimetres,
// sampled every 0.1 m, for length_m.
struct WavyRoad {
    std::vector<double> x_m;
    std::vector<float> z_m;
    explicit WavyRoad(double length_m) {
        const std::size_t n = static_cast<std::size_t>(length_m / 0.1) + 1;
        for (std::size_t i = 0; i < n; ++i) {
            const double x = 0.1 * static_cast<double>(i);
            x_m.push_back(x);
            z_m.push_back(static_cast<float>(0.004 * std::sin(0.9 * x) + 0.003 * std::sin(2.3 * x + 1.0) +
                                             0.002 * std::sin(5.1 * x + 2.0) + 0.001 * std::sin(11.7 * x)));
        }
    }
    RoadSource<float> source() const {
        return RoadSource<float>::profile(Span<const double>(x_m.data(), x_m.size()),
                                          Span<const float>(z_m.data(), z_m.size()));
    }
};

constexpr std::size_t kCapacity = 1000;

TEST(LongRunSum, FloatRunSumOfTwentyMillionSquaresAgreesWithDouble) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> acc(-0.8f, 0.8f);
    RunSum<float> sum;
    float plain = 0.0f;
    double exact = 0.0;
    for (int i = 0; i < 20000000; ++i) {
        const float a = acc(rng);
        sum.add(a * a);
        plain += a * a;
        exact += static_cast<double>(a * a);
    }
    // Compensated: within a few float ulps of the double sum; plain: percents off.
    EXPECT_NEAR(sum.value() / exact, 1.0, 1e-6);
    EXPECT_GT(std::fabs(plain / exact - 1.0), 1e-3);
}

TEST(LongRunSum, DoubleRunSumIsThePlainSumBitForBit) {
    std::mt19937 rng(18);
    std::uniform_real_distribution<double> acc(-0.8, 0.8);
    RunSum<double> sum;
    double plain = 0.0;
    for (int i = 0; i < 100000; ++i) {
        const double a = acc(rng);
        sum.add(a * a);
        plain += a * a;
    }
    EXPECT_EQ(sum.value(), plain);
}

TEST(LongRunSum, FloatOverallRclIsThatOfItsSamplesSummedInDoubleAfterTenMillionSamples) {
    // 2 h 47 min at 5 km/h: 10^7 samples over 13.9 km.
    const double duration_s = 1e4;
    const double speed_kmh = 5.0;
    const WavyRoad road(speed_kmh / 3.6 * duration_s + 20.0);
    ComfortRunConfig config;
    config.duration_s = duration_s;
    auto run = std::make_unique<ComfortRun<float, kCapacity>>();
    ASSERT_EQ(run->start(VehicleParams{}, ModelFeatures{}, road.source(), speed_kmh, config),
              ComfortRunStatus::ok);

    // The same samples, summed in double here; and the last window's squares.
    double sum_sq = 0.0;
    std::uint64_t samples = 0;
    std::deque<double> window;
    const auto take = [&] {
        const double a = run->simulation().current().comfort_acc_mps2;
        sum_sq += a * a;
        ++samples;
        window.push_back(a * a);
        if (window.size() > run->running_rms().window_entries()) window.pop_front();
    };
    take();  // t = 0
    while (!run->finished()) {
        run->advance(1);
        take();
    }
    ASSERT_GE(samples, 10000000u);
    const double overall_db = rcl_db_of_mean_square(sum_sq / static_cast<double>(samples));
    ASSERT_GT(overall_db, 90.0);  // the road shakes the truck all along
    // 0.0001 dB is 0.0023 % of the mean square: far below what a plain float sum
    // loses over 10^7 terms (0.058 dB here), far above what a blocked one does.
    EXPECT_NEAR(run->overall_rcl_db(), overall_db, 1e-4);
    ::testing::Test::RecordProperty("overall_rcl_error_db",
                                    std::to_string(run->overall_rcl_db() - overall_db));

    double last_window = 0.0;
    for (const double sq : window) last_window += sq;
    const double running_db = rcl_db_of_mean_square(last_window / static_cast<double>(window.size()));
    EXPECT_NEAR(run->running_rcl_db(), running_db, 1e-3);
}

}  // namespace
}  // namespace halftruck
