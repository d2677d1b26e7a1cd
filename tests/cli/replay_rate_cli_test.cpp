// `replay --rate-hz`: the measured RCL is the RMS over 1 s at every rate the
// tool accepts, so a 1 s pulse of 1 m/s^2 reads 120 dB (20 log10(1 / 1e-6)) at
// every rate; rates where 1 s is not a whole number of ticks are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "cli_runner.hpp"

namespace halftruck::test {
namespace {

// A pulse of 1 m/s^2 from 2 s, pulse_s long, in a drive of 8 s.
std::string write_pulse_inputs(double pulse_s) {
    const std::string dir = scratch_dir() + "/replay_rate_" + std::to_string(pulse_s);
    std::system(("mkdir -p " + dir).c_str());
    std::string route = "distance_m,elevation_m\n";
    for (int i = 0; i <= 4000; ++i) route += std::to_string(0.05 * i) + ",0\n";
    write_text(dir + "/route.csv", route);
    // A row every 0.5 s (the bus is not stale); 1 m/s^2 held from 2 s.
    std::string drive = "time_s,speed_kmh,acc_mps2\n";
    for (int i = 0; i <= 16; ++i) {
        const double t = 0.5 * i;
        drive += std::to_string(t) + ",30," + (t >= 2.0 && t < 2.0 + pulse_s ? "1" : "0") + "\n";
    }
    write_text(dir + "/drive.csv", drive);
    return dir;
}

TEST(ReplayRate, AOneSecondPulseOfOneMps2ReadsOneHundredTwentyDbAtEveryRate) {
    const std::string dir = write_pulse_inputs(1.0);
    for (const char* rate : {"1", "2", "4", "7", "8", "15", "40", "100", "333", "1000"}) {
        const CliResult r = run_halftruck("replay --road-file " + dir + "/route.csv --drive " + dir +
                                          "/drive.csv --rate-hz " + rate + " --json");
        ASSERT_EQ(r.exit_code, 0) << rate << " Hz: " << r.err;
        // 0.01 dB: the window holds exactly the pulse's samples, each exactly
        // 1 m/s^2; only rounding in the running sums remains (far below).
        EXPECT_NEAR(json_number(r.out, "worst_measured_rcl_db"), 120.0, 0.01) << rate << " Hz";
        EXPECT_NEAR(json_number(r.out, "rate_hz"), std::atof(rate), 1e-9);
    }
}

TEST(ReplayRate, AHalfSecondPulseReadsHalfTheMeanSquareAtEveryRate) {
    // A window longer or shorter than 1 s would read a 1 s pulse right only
    // by luck of its shape; half a second must read 120 + 10 log10(0.5) dB.
    // At rates whose tick is a whole number of microseconds and whose half
    // second is a whole number of ticks.
    const std::string dir = write_pulse_inputs(0.5);
    for (const char* rate : {"2", "4", "8", "40", "100", "1000"}) {
        const CliResult r = run_halftruck("replay --road-file " + dir + "/route.csv --drive " + dir +
                                          "/drive.csv --rate-hz " + rate + " --json");
        ASSERT_EQ(r.exit_code, 0) << rate << " Hz: " << r.err;
        EXPECT_NEAR(json_number(r.out, "worst_measured_rcl_db"), 120.0 + 10.0 * std::log10(0.5), 0.01)
            << rate << " Hz";
    }
}

TEST(ReplayRate, RatesWithoutAWholeNumberOfTicksASecondAreRefused) {
    const std::string dir = write_pulse_inputs(1.0);
    for (const char* rate : {"0.5", "2.5", "333.3", "1000.5", "1001", "0", "-4"}) {
        const CliResult r = run_halftruck("replay --road-file " + dir + "/route.csv --drive " + dir +
                                          "/drive.csv --rate-hz " + rate);
        EXPECT_EQ(r.exit_code, 2) << rate << ": " << r.out;
        EXPECT_NE(r.err.find("--rate-hz"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("expected 1 to 1000 ticks a second, a whole number"), std::string::npos)
            << r.err;
    }
}

}  // namespace
}  // namespace halftruck::test
