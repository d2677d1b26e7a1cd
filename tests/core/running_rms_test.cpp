// RunningRms against a brute-force RMS over the same window (spec section 10).
#include "halftruck/comfort/running_rms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace halftruck {
namespace {

// RMS of the last `window` samples of `xs` up to index `end` (exclusive),
// the samples before the start counting as zero.
double brute_rms(const std::vector<double>& xs, std::size_t end, std::size_t window) {
    double sum = 0.0;
    for (std::size_t k = 0; k < window; ++k)
        if (end >= k + 1) sum += xs[end - k - 1] * xs[end - k - 1];
    return std::sqrt(sum / static_cast<double>(window));
}

TEST(RunningRms, MatchesBruteForceOnRandomSignalAtEverySample) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 3.0);
    std::vector<double> xs(5000);
    for (double& x : xs) x = noise(rng);
    auto rms = std::make_unique<RunningRms<double, 1024>>();
    ASSERT_TRUE(rms->initialize(1000));
    for (std::size_t i = 0; i < xs.size(); ++i) {
        rms->push(xs[i]);
        // Both are sums of 1000 squares of order 10: they agree to ~1e-13 relative;
        // 1e-12 leaves room for the different order of summation.
        ASSERT_NEAR(rms->rms(), brute_rms(xs, i + 1, 1000), 1e-12 * brute_rms(xs, i + 1, 1000) + 1e-15) << i;
    }
}

TEST(RunningRms, ZeroPaddedStartCountsMissingSamplesAsZero) {
    RunningRms<double, 16> rms;
    ASSERT_TRUE(rms.initialize(10));
    rms.push(2.0);
    // One sample of 2 in a window of 10: mean square 4/10.
    EXPECT_DOUBLE_EQ(rms.mean_square(), 0.4);
    for (int i = 0; i < 9; ++i) rms.push(2.0);
    EXPECT_DOUBLE_EQ(rms.rms(), 2.0);  // window now full of 2s
    rms.push(0.0);
    EXPECT_DOUBLE_EQ(rms.mean_square(), 3.6);  // the first 2 has left the window
}

TEST(RunningRms, SineOfAmplitudeAReadsAOverRootTwoWhenFull) {
    // 1 s window at 1 kHz, 5 Hz sine: the window holds exactly 5 periods.
    RunningRms<double, 1000> rms;
    ASSERT_TRUE(rms.initialize(1000));
    const double amplitude = 1.7;
    for (int i = 0; i < 3000; ++i) rms.push(amplitude * std::sin(2.0 * M_PI * 5.0 * i / 1000.0));
    // Whole periods of sin^2 average to exactly 1/2 (the discrete sum too): only rounding remains.
    EXPECT_NEAR(rms.rms(), amplitude / std::sqrt(2.0), 1e-12);
}

TEST(RunningRms, WindowBoundariesOfOneAndCapacity) {
    RunningRms<double, 8> rms;
    EXPECT_FALSE(rms.initialize(0));
    EXPECT_FALSE(rms.initialize(9));  // over the capacity: refused, not overrun
    rms.push(5.0);                    // an unusable estimator ignores samples
    EXPECT_EQ(rms.samples_seen(), 0u);
    ASSERT_TRUE(rms.initialize(1));
    rms.push(3.0);
    rms.push(-4.0);
    EXPECT_DOUBLE_EQ(rms.rms(), 4.0);  // a window of one sample is the last |a|
    ASSERT_TRUE(rms.initialize(8));
    for (int i = 1; i <= 8; ++i) rms.push(static_cast<double>(i));
    EXPECT_DOUBLE_EQ(rms.sum_of_squares(), 204.0);  // 1 + 4 + ... + 64
    rms.push(0.0);
    EXPECT_DOUBLE_EQ(rms.sum_of_squares(), 203.0);  // the 1 has left
}

TEST(RunningRms, DoesNotDriftOverTenMillionSamples) {
    // A loud stretch then a quiet one, repeated: the worst case for a sum kept by
    // adding and subtracting (the loud squares' rounding would stay behind).
    auto rms = std::make_unique<RunningRms<double, 1000>>();
    ASSERT_TRUE(rms->initialize(1000));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> loud(-100.0, 100.0), quiet(-1e-3, 1e-3);
    std::vector<double> last(1000);
    for (std::size_t i = 0; i < 10'000'000; ++i) {
        const bool is_loud = (i / 50'000) % 2 == 0;
        const double x = is_loud ? loud(rng) : quiet(rng);
        rms->push(x);
        last[i % 1000] = x;
    }
    // The run ends in a quiet stretch: a fresh sum over the same 1000 samples.
    double fresh = 0.0;
    for (double x : last) fresh += x * x;
    const double fresh_rms = std::sqrt(fresh / 1000.0);
    // The re-summation at every wrap keeps the error to one window's rounding of
    // the quiet squares: relative 1e-12 is far below what drift would give (the
    // loud squares are 1e10 times larger, so any leftover would show at 1e-6).
    EXPECT_NEAR(rms->rms(), fresh_rms, 1e-12 * fresh_rms);
}

TEST(RunningRms, DecimatedBlocksFeedBlockMeanSquares) {
    RunningRms<double, 16> rms;
    ASSERT_TRUE(rms.initialize(4, 10));  // 4 blocks of 10 samples
    for (int i = 0; i < 9; ++i) EXPECT_FALSE(rms.push(1.0));
    EXPECT_TRUE(rms.push(1.0));                 // the 10th sample closes a block
    EXPECT_DOUBLE_EQ(rms.mean_square(), 0.25);  // one block of mean square 1 in a window of 4
    for (int i = 0; i < 30; ++i) rms.push(3.0);
    EXPECT_DOUBLE_EQ(rms.mean_square(), (1.0 + 9.0 * 3) / 4.0);
}

}  // namespace
}  // namespace halftruck
