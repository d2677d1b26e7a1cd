// RK4 at the default 1 ms against a 50 times finer run of the same model (a
// stand-in for an independent high-accuracy solution): the bars the model is
// judged by are the peak comfort-point acceleration within 1 % and every sample
// within 5 % of the peak. The cases include wheels leaving the road and bump
// stops striking, where the kinks are stepped through, not located.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "halftruck/model/ride_simulation.hpp"
#include "halftruck/model/run_length.hpp"

namespace halftruck {
namespace {

std::vector<double> acceleration(const VehicleParams& p, const RoadSource<double>& road, double speed_kmh,
                                 double dt_s, int every) {
    auto sim = std::make_unique<RideSimulation<double>>();
    const double duration = default_duration_s(road, p.wheelbase_m(), speed_kmh / 3.6, 0.0);
    EXPECT_TRUE(sim->initialize(p, ModelFeatures::nonlinear(), road, speed_kmh / 3.6, dt_s, 0.0).ok());
    const auto steps = static_cast<long>(std::llround(duration / dt_s));
    std::vector<double> acc{sim->current().comfort_acc_mps2};
    for (long n = 1; n <= steps; ++n) {
        sim->step();
        if (n % every == 0) acc.push_back(sim->current().comfort_acc_mps2);
    }
    return acc;
}

struct Case {
    const char* name;
    VehicleParams truck;
    RoadSource<double> road;
    double speed_kmh;
};

TEST(StepAccuracy, OneMillisecondMeetsThePeakAndSampleBars) {
    const Case cases[] = {
        {"half-sine 0.1 x 1 at 60 km/h (wheels off, bump stops)", paper_truck(),
         RoadSource<double>::half_sine(0.1, 1.0, 1.0), 60.0},
        {"trapezoid 0.1 x 0.3 at 40 km/h", paper_truck(), RoadSource<double>::trapezoid(0.1, 0.3, 0.1, 1.0),
         40.0},
        {"half-sine 0.5 x 6 at 80 km/h", paper_truck(), RoadSource<double>::half_sine(0.5, 6.0, 1.0), 80.0},
        {"damped truck, half-sine 0.06 x 10 at 30 km/h", damped_example_truck(),
         RoadSource<double>::half_sine(0.06, 10.0, 1.0), 30.0},
        {"damped truck, trapezoid 0.25 x 2.25 at 15 km/h", damped_example_truck(),
         RoadSource<double>::trapezoid(0.25, 2.25, 0.75, 1.0), 15.0},
    };
    for (const Case& c : cases) {
        const std::vector<double> coarse = acceleration(c.truck, c.road, c.speed_kmh, 1e-3, 1);
        const std::vector<double> fine = acceleration(c.truck, c.road, c.speed_kmh, 2e-5, 50);
        ASSERT_EQ(coarse.size(), fine.size()) << c.name;
        double peak_coarse = 0.0, peak_fine = 0.0, worst = 0.0;
        for (std::size_t i = 0; i < fine.size(); ++i) {
            peak_coarse = std::max(peak_coarse, std::fabs(coarse[i]));
            peak_fine = std::max(peak_fine, std::fabs(fine[i]));
        }
        for (std::size_t i = 0; i < fine.size(); ++i)
            worst = std::max(worst, std::fabs(coarse[i] - fine[i]) / peak_fine);
        const double peak_error = std::fabs(peak_coarse - peak_fine) / peak_fine;
        EXPECT_LE(peak_error, 0.01) << c.name;
        EXPECT_LE(worst, 0.05) << c.name;
        std::printf("%-52s peak %.3f%%, worst sample %.2f%% of the peak\n", c.name, 100 * peak_error,
                    100 * worst);
    }
}

}  // namespace
}  // namespace halftruck
