// Spec section 2: an invalid parameter set is rejected, naming the offending key,
// and RideSimulation::initialize refuses to simulate it (nor a bad step, speed or road).
#include "halftruck/model/param_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <string>

#include "halftruck/model/half_truck_model.hpp"
#include "halftruck/model/ride_simulation.hpp"

namespace halftruck {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

VehicleParams with(const ParamField& f, double value) {
    VehicleParams p = paper_truck();
    p.*(f.member) = value;
    if (f.given != nullptr) p.*(f.given) = true;
    return p;
}

void expect_rejected(const VehicleParams& p, ParamStatus status, const char* key, const char* what) {
    SCOPED_TRACE(std::string(key) + " = " + what);
    const ParamCheck check = check_params(p);
    EXPECT_EQ(check.status, status);
    ASSERT_NE(check.key, nullptr);
    EXPECT_STREQ(check.key, key);

    // The simulation refuses the same set with the same diagnosis.
    RideSimulation<double> sim;
    const SimSetup setup =
        sim.initialize(p, ModelFeatures::nonlinear(), RoadSource<double>::flat(), 10.0, 1e-3, 0.0);
    EXPECT_EQ(setup.status, SimStatus::invalid_params);
    EXPECT_EQ(setup.params.status, status);
    EXPECT_FALSE(sim.ready());
    ASSERT_NE(setup.params.key, nullptr);
    EXPECT_STREQ(setup.params.key, key);
}

TEST(ParamCheck, DefaultTrucksAreValid) {
    EXPECT_TRUE(check_params(paper_truck()).ok());
    EXPECT_TRUE(check_params(damped_example_truck()).ok());
}

TEST(ParamCheck, EveryKeyRejectsNonFiniteValues) {
    EXPECT_EQ(kParamFieldCount, 25);  // the keys of spec section 2 (a new key needs a rule)
    for (const ParamField& f : kParamFields) {
        for (double bad : {kNaN, kInf, -kInf})
            expect_rejected(with(f, bad), ParamStatus::not_finite, f.key, "non-finite");
    }
}

TEST(ParamCheck, PositiveKeysRejectZeroAndNegative) {
    int count = 0;
    for (const ParamField& f : kParamFields) {
        if (f.rule != ParamRule::positive) continue;
        ++count;
        expect_rejected(with(f, 0.0), ParamStatus::not_positive, f.key, "0");
        expect_rejected(with(f, -1.0), ParamStatus::not_positive, f.key, "-1");
        EXPECT_TRUE(check_params(with(f, 1e-3)).ok()) << f.key;
    }
    EXPECT_EQ(count, 8);  // 4 masses/inertia, 4 stiffnesses
}

TEST(ParamCheck, NonNegativeKeysRejectNegativeAndAcceptZero) {
    int count = 0;
    for (const ParamField& f : kParamFields) {
        if (f.rule != ParamRule::non_negative) continue;
        ++count;
        expect_rejected(with(f, -1e-9), ParamStatus::negative, f.key, "-1e-9");
        EXPECT_TRUE(check_params(with(f, 0.0)).ok()) << f.key;
    }
    // 4 dampings, beta, alpha, 2 clearances, 2 bump-stop stiffnesses, gravity.
    EXPECT_EQ(count, 11);
}

TEST(ParamCheck, CgMustLieStrictlyBetweenTheAxles) {
    VehicleParams p = paper_truck();
    for (double x : {0.0, 0.5, 3.0}) {
        p.rear_axle_x_m = x;
        expect_rejected(p, ParamStatus::cg_not_between_axles, "rear_axle_x_m", "rear not behind CG");
    }
    p = paper_truck();
    for (double x : {0.0, -0.5, -3.0}) {
        p.front_axle_x_m = x;
        expect_rejected(p, ParamStatus::cg_not_between_axles, "front_axle_x_m", "front not ahead of CG");
    }
}

// A derived bump-stop stiffness (10 k) overflowed for a finite k above
// DBL_MAX / 10; such a k is now refused itself, beyond its plausible range.
TEST(ParamCheck, ASpringWhoseDerivedBumpStiffnessWouldOverflowIsRejected) {
    VehicleParams p = paper_truck();
    p.rear_stiffness_npm = 1e308;
    expect_rejected(p, ParamStatus::implausible, "rear_stiffness_npm", "1e308");
}

// Every key's plausible range: its bounds accepted, just beyond refused with
// the key's row (its range and unit), and within them every coefficient the
// model folds is a finite double: the range's corners initialise the model.
TEST(ParamCheck, EveryKeyRefusesValuesBeyondItsPlausibleRange) {
    for (const ParamField& f : kParamFields) {
        SCOPED_TRACE(f.key);
        ASSERT_LT(f.min, f.max);
        ASSERT_NE(f.unit, nullptr);
        for (const double edge : {f.min, f.max}) {
            VehicleParams p = with(f, edge);
            if (f.member == &VehicleParams::front_axle_x_m || f.member == &VehicleParams::rear_axle_x_m)
                continue;  // the axles' far bounds break the CG's rule: below
            EXPECT_TRUE(check_params(p).ok()) << edge;
        }
        const double above = f.max * (1.0 + 1e-12) + 1e-300;
        const double below = f.min - (f.min == 0.0 ? 1e-300 : std::abs(f.min) * 1e-12);
        const ParamCheck high = check_params(with(f, above));
        EXPECT_EQ(high.status, ParamStatus::implausible);
        EXPECT_STREQ(high.key, f.key);
        EXPECT_EQ(high.field, &f);
        const ParamCheck low = check_params(with(f, below));
        if (f.rule == ParamRule::finite || f.min > 0.0) {
            EXPECT_EQ(low.status, ParamStatus::implausible);
            EXPECT_EQ(low.field, &f);
        } else {
            EXPECT_EQ(low.status, ParamStatus::negative);  // the rule speaks first
        }
    }
    VehicleParams p = paper_truck();
    p.front_axle_x_m = 100.0;
    p.rear_axle_x_m = -100.0;
    EXPECT_TRUE(check_params(p).ok());
    p.front_axle_x_m = 100.0001;
    EXPECT_EQ(check_params(p).status, ParamStatus::implausible);
}

TEST(ParamCheck, TheRangesCornersFoldIntoFiniteCoefficients) {
    // The lightest masses with the stiffest springs and dampers, and the
    // reverse: every ratio the model folds stays a finite double.
    for (const bool light : {true, false}) {
        VehicleParams p = paper_truck();
        for (const ParamField& f : kParamFields) {
            const bool is_mass = f.member == &VehicleParams::sprung_mass_kg ||
                                 f.member == &VehicleParams::pitch_inertia_kgm2 ||
                                 f.member == &VehicleParams::front_unsprung_mass_kg ||
                                 f.member == &VehicleParams::rear_unsprung_mass_kg;
            if (f.rule == ParamRule::finite) continue;
            p.*(f.member) = is_mass == light ? f.min : f.max;
            if (f.given != nullptr) p.*(f.given) = true;
        }
        p.gravity_mps2 = 100.0;
        SCOPED_TRACE(light ? "light and stiff" : "heavy and soft");
        ASSERT_TRUE(check_params(p).ok());
        HalfTruckModel<double> model;
        EXPECT_TRUE(model.initialize(p, ModelFeatures::nonlinear()).ok());
    }
}

SimStatus initialize(const RoadSource<double>& road, double speed, double dt,
                     RoadStatus* road_status = nullptr) {
    RideSimulation<double> sim;
    const SimSetup s = sim.initialize(paper_truck(), ModelFeatures::nonlinear(), road, speed, dt, 0.0);
    if (road_status != nullptr) *road_status = s.road;
    EXPECT_EQ(sim.ready(), s.ok());
    return s.status;
}

TEST(SimSetup, RejectsBadStepAndSpeed) {
    const auto flat = RoadSource<double>::flat();
    EXPECT_EQ(initialize(flat, 10.0, 1e-3), SimStatus::ok);
    EXPECT_EQ(initialize(flat, 0.0, 1e-3), SimStatus::ok);  // standing still is allowed
    for (double dt : {0.0, -1e-3, kNaN, kInf})
        EXPECT_EQ(initialize(flat, 10.0, dt), SimStatus::step_not_positive);
    for (double v : {-1.0, kNaN, kInf, -kInf})
        EXPECT_EQ(initialize(flat, v, 1e-3), SimStatus::speed_not_valid);
}

TEST(SimSetup, RejectsBadRoads) {
    static const double increasing[] = {0.0, 1.0, 2.0};
    static const double not_increasing[] = {0.0, 1.0, 1.0};
    static const double heights[] = {0.0, 0.1, 0.0};
    static const double with_nan[] = {0.0, kNaN, 0.0};
    static const double one[] = {0.0};
    struct Case {
        const char* name;
        RoadSource<double> road;
        RoadStatus expected;
    };
    const Case cases[] = {
        {"half-sine L = 0", RoadSource<double>::half_sine(0.1, 0.0, 1.0), RoadStatus::length_not_positive},
        {"half-sine L < 0", RoadSource<double>::half_sine(0.1, -1.0, 1.0), RoadStatus::length_not_positive},
        {"half-sine H NaN", RoadSource<double>::half_sine(kNaN, 1.0, 1.0), RoadStatus::height_not_finite},
        {"trapezoid R > L/2", RoadSource<double>::trapezoid(0.1, 1.0, 0.51, 1.0),
         RoadStatus::ramp_out_of_range},
        {"trapezoid R < 0", RoadSource<double>::trapezoid(0.1, 1.0, -0.1, 1.0),
         RoadStatus::ramp_out_of_range},
        {"profile not increasing", RoadSource<double>::profile(not_increasing, heights),
         RoadStatus::profile_not_increasing},
        {"profile NaN elevation", RoadSource<double>::profile(increasing, with_nan),
         RoadStatus::profile_not_finite},
        {"profile NaN distance", RoadSource<double>::profile(with_nan, heights),
         RoadStatus::profile_not_finite},
        {"profile of 1 sample", RoadSource<double>::profile(Span<const double>(one), Span<const double>(one)),
         RoadStatus::profile_too_short},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        EXPECT_EQ(c.road.check(), c.expected);
        RoadStatus status = RoadStatus::ok;
        EXPECT_EQ(initialize(c.road, 10.0, 1e-3, &status), SimStatus::invalid_road);
        EXPECT_EQ(status, c.expected);
    }
    // The limits themselves are valid: R = L/2 (a triangle) and R = 0 (a step).
    EXPECT_EQ(RoadSource<double>::trapezoid(0.1, 1.0, 0.5, 1.0).check(), RoadStatus::ok);
    EXPECT_EQ(RoadSource<double>::trapezoid(0.1, 1.0, 0.0, 1.0).check(), RoadStatus::ok);
    EXPECT_EQ(RoadSource<double>::profile(increasing, heights).check(), RoadStatus::ok);
}

}  // namespace
}  // namespace halftruck
