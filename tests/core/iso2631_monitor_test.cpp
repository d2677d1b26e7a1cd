// ISO 2631-1 as the metric of the limit search without the measures (the ECU's
// look-ahead, the map's windows), of the comfort-limit map and of the monitor:
//  * a search whose runs feed the RCL's one ring the Wk-weighted acceleration
//    gives the answer, runs, steps, MTVV at the limit and where it went over
//    of the search with the full measures (what `limit --metric iso2631`
//    runs) exactly, in every scalar: the same filter, ring and comparison;
//  * the calibration's new fields are checked like the others;
//  * the map's version 2 records its metric and threshold, version 1 still
//    opens (the RCL at 113 dB), and a monitor refuses a map of another metric
//    or threshold with the map_refused fault, searching on board;
//  * the monitor warns on the accelerometer's weighted RMS in every scalar,
//    not on gravity alone, and not on a slow heave that Wk leaves out while
//    the RCL warns on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "halftruck/limit/comfort_limit_search.hpp"
#include "halftruck/monitor/comfort_monitor.hpp"
#include "monitor_test_support.hpp"

namespace halftruck {
namespace {

using test_support::TestRoute;

const VehicleParams kTruck = damped_example_truck();

template <typename S>
RoadSource<S> hump_road() {
    return RoadSource<S>::half_sine(lit<typename Quantities<S>::length>(0.06), 10.0, 1.0);
}

struct Answer {
    LimitStatus status;
    double limit_kmh, level_at_limit, first_over_kmh;
    std::uint64_t runs, steps;
    double over_x_m;
};

template <typename Search, typename S>
Answer search_to_end(Search& search, const LimitSearchConfig& config) {
    search.start(kTruck, ModelFeatures::nonlinear(), hump_road<S>(), config);
    while (search.run(777) == LimitStatus::running) {
    }
    return {search.status(),
            search.limit_kmh(),
            search.rcl_at_limit_db(),
            search.first_over_kmh(),
            search.runs(),
            search.steps(),
            static_cast<double>(search.over_front_x_m())};
}

template <typename S>
class WeightedSearch : public ::testing::Test {};
using Scalars = ::testing::Types<double, float, FixedScalar<>>;
TYPED_TEST_SUITE(WeightedSearch, Scalars);

// Exactly, not within a tolerance: both feed one ring of the same window the
// same weighted samples and compare the same sums; any difference is a bug.
TYPED_TEST(WeightedSearch, IsTheSearchWithTheMeasuresToTheBit) {
    using S = TypeParam;
    LimitSearchConfig config;
    config.sweep = {5.0, 60.0, 1.0, 0.1};
    config.metric = {ComfortMetric::iso2631, 0.315};
    auto light = std::make_unique<ComfortLimitSearch<S, 1000>>();
    auto full = std::make_unique<ComfortLimitSearch<S, 1000, 1000>>();
    const Answer a = search_to_end<ComfortLimitSearch<S, 1000>, S>(*light, config);
    const Answer b = search_to_end<ComfortLimitSearch<S, 1000, 1000>, S>(*full, config);
    ASSERT_EQ(a.status, LimitStatus::found);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.limit_kmh, b.limit_kmh);
    EXPECT_EQ(a.level_at_limit, b.level_at_limit);  // the MTVV at the limit, m/s^2
    EXPECT_EQ(a.first_over_kmh, b.first_over_kmh);
    EXPECT_EQ(a.runs, b.runs);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.over_x_m, b.over_x_m);
    EXPECT_LE(a.level_at_limit, 0.315);
    // And not the RCL's answer (25.3 km/h here): the metric reached the runs.
    LimitSearchConfig rcl = config;
    rcl.metric = MetricConfig{};
    const Answer c = search_to_end<ComfortLimitSearch<S, 1000>, S>(*light, rcl);
    EXPECT_GT(a.limit_kmh, c.limit_kmh + 1.0);
    EXPECT_TRUE(light->weighting().ready());
}

TEST(WeightedSearch, RefusesAStepTheWeightingCannotTake) {
    LimitSearchConfig config;
    config.run.dt_s = 0.005;  // 100 Hz band limit at half the sampling rate
    config.metric = {ComfortMetric::iso2631, 0.315};
    auto search = std::make_unique<ComfortLimitSearch<double, 1000>>();
    EXPECT_EQ(search->start(kTruck, ModelFeatures::nonlinear(), hump_road<double>(), config),
              LimitStatus::invalid);
    EXPECT_EQ(search->run_status(), ComfortRunStatus::no_iso2631);
}

TEST(Iso2631Calibration, NewFieldsAreCheckedByName) {
    const auto field = [](MonitorCalibration c) {
        const char* f = check_calibration(c).field;
        return std::string(f ? f : "");
    };
    MonitorCalibration c;
    c.metric = ComfortMetric::iso2631;
    EXPECT_EQ(field(c), "");
    MonitorCalibration slow_tick = c;
    slow_tick.tick_period_s = 0.01;  // the accelerometer's weighting would run at another step
    EXPECT_EQ(field(slow_tick), "metric");
    MonitorCalibration long_step = c;
    long_step.tick_period_s = long_step.model_dt_s = 0.005;
    EXPECT_EQ(field(long_step), "metric");
    MonitorCalibration rcl_slow = slow_tick;
    rcl_slow.metric = ComfortMetric::rcl;  // the RCL has no such need
    EXPECT_EQ(field(rcl_slow), "");
    for (double bad : {0.0, -0.3, std::nan(""), 101.0}) {
        MonitorCalibration l = c;
        l.limit_mps2 = bad;
        EXPECT_EQ(field(l), "limit_mps2") << bad;
        MonitorCalibration on = c;
        on.measured_iso_on_mps2 = bad;
        EXPECT_EQ(field(on), "measured_iso_on_mps2") << bad;
    }
    MonitorCalibration hyst = c;
    hyst.measured_iso_hysteresis_mps2 = hyst.measured_iso_on_mps2;  // off below zero: never
    EXPECT_EQ(field(hyst), "measured_iso_hysteresis_mps2");
    MonitorCalibration unknown = c;
    unknown.metric = static_cast<ComfortMetric>(7);
    EXPECT_EQ(field(unknown), "metric");
}

// A map image of one payload whose every cell says 20 km/h, by hand.
std::vector<std::uint8_t> map_image(const CompactRoute& route, std::uint16_t version, std::uint16_t metric,
                                    float threshold) {
    const std::uint32_t cell_mm = 5000;
    const std::size_t cells = map_cell_count(route.end_m() - route.begin_m, cell_mm);
    std::vector<std::uint8_t> b(kMapFixedHeaderBytes + kMapPayloadBytes + 2 * cells + kMapCrcBytes, 0);
    const auto u16 = [&](std::size_t at, std::uint16_t v) {
        b[at] = static_cast<std::uint8_t>(v);
        b[at + 1] = static_cast<std::uint8_t>(v >> 8);
    };
    const auto u32 = [&](std::size_t at, std::uint32_t v) {
        u16(at, static_cast<std::uint16_t>(v));
        u16(at + 2, static_cast<std::uint16_t>(v >> 16));
    };
    const auto f64 = [&](std::size_t at, double v) {
        std::uint64_t u = 0;
        std::memcpy(&u, &v, 8);
        u32(at, static_cast<std::uint32_t>(u));
        u32(at + 4, static_cast<std::uint32_t>(u >> 32));
    };
    const auto f32 = [&](std::size_t at, float v) {
        std::uint32_t u = 0;
        std::memcpy(&u, &v, 4);
        u32(at, u);
    };
    for (std::size_t i = 0; i < 4; ++i) b[i] = kMapMagic[i];
    namespace o = map_offset;
    u16(o::version, version);
    u16(o::header_bytes, static_cast<std::uint16_t>(kMapFixedHeaderBytes + kMapPayloadBytes));
    u16(o::payloads, 1);
    u16(o::metric, metric);
    u32(o::route_checksum, route_checksum(route));
    u32(o::route_samples, static_cast<std::uint32_t>(route.count));
    u32(o::cell_mm, cell_mm);
    u32(o::cells, static_cast<std::uint32_t>(cells));
    u32(o::window_length_mm, 60000);
    f64(o::route_begin_m, route.begin_m);
    f64(o::route_length_m, route.end_m() - route.begin_m);
    f64(o::route_spacing_m, route.spacing_m);
    u32(o::window_hop_mm, 30000);
    f32(o::threshold, threshold);
    f32(kMapFixedHeaderBytes, static_cast<float>(kTruck.sprung_mass_kg));
    f32(kMapFixedHeaderBytes + 4, static_cast<float>(kTruck.pitch_inertia_kgm2));
    for (std::size_t c = 0; c < cells; ++c)
        u16(kMapFixedHeaderBytes + kMapPayloadBytes + 2 * c, encode_cell(CellStatus::found, 200));
    u32(b.size() - kMapCrcBytes, crc32(b.data(), b.size() - kMapCrcBytes));
    return b;
}

TEST(Iso2631Map, VersionTwoRecordsItsMetricAndVersionOneIsTheRcl) {
    TestRoute r(200.0, test_support::hump(0.06, 10.0, 100.0));
    ComfortLimitMap map;
    const auto iso = map_image(r.route, 2, 1, 0.315f);
    ASSERT_EQ(map.open(iso.data(), iso.size(), r.route), MapStatus::ok);
    EXPECT_EQ(map.metric(), ComfortMetric::iso2631);
    EXPECT_EQ(map.threshold(), 0.315f);
    EXPECT_TRUE(map.judged_as(ComfortMetric::iso2631, 0.315));
    EXPECT_FALSE(map.judged_as(ComfortMetric::iso2631, 0.4));
    EXPECT_FALSE(map.judged_as(ComfortMetric::rcl, 113.0));
    const auto v1 = map_image(r.route, 1, 0, 0.0f);  // before the metric: zeros there
    ASSERT_EQ(map.open(v1.data(), v1.size(), r.route), MapStatus::ok);
    EXPECT_EQ(map.metric(), ComfortMetric::rcl);
    EXPECT_TRUE(map.judged_as(ComfortMetric::rcl, kComfortLimitDb));
    // A version 1 with something in its reserved fields, a metric code that
    // does not exist, a threshold that is none, a version to come: refused.
    const auto v1_dirty = map_image(r.route, 1, 1, 0.315f);
    EXPECT_EQ(map.open(v1_dirty.data(), v1_dirty.size(), r.route), MapStatus::bad_header);
    const auto bad_metric = map_image(r.route, 2, 2, 0.315f);
    EXPECT_EQ(map.open(bad_metric.data(), bad_metric.size(), r.route), MapStatus::bad_header);
    const auto no_threshold = map_image(r.route, 2, 1, 0.0f);
    EXPECT_EQ(map.open(no_threshold.data(), no_threshold.size(), r.route), MapStatus::bad_header);
    const auto nan_threshold = map_image(r.route, 2, 0, std::nanf(""));
    EXPECT_EQ(map.open(nan_threshold.data(), nan_threshold.size(), r.route), MapStatus::bad_header);
    const auto v3 = map_image(r.route, 3, 0, 113.0f);
    EXPECT_EQ(map.open(v3.data(), v3.size(), r.route), MapStatus::unsupported_version);
}

TEST(Iso2631Map, TheMonitorRefusesAMapOfAnotherMetricOrThreshold) {
    TestRoute r(200.0, test_support::hump(0.06, 10.0, 100.0));
    MonitorCalibration iso;
    iso.metric = ComfortMetric::iso2631;
    const MonitorCalibration rcl{};
    const auto rcl_map = map_image(r.route, 2, 0, 113.0f);
    const auto iso_map = map_image(r.route, 2, 1, 0.315f);
    const auto iso_other = map_image(r.route, 2, 1, 0.5f);
    const auto v1 = map_image(r.route, 1, 0, 0.0f);
    struct Case {
        const MonitorCalibration* cal;
        const std::vector<std::uint8_t>* image;
        MapStatus expected;
    };
    const Case cases[] = {{&iso, &rcl_map, MapStatus::metric_mismatch},
                          {&iso, &iso_other, MapStatus::metric_mismatch},
                          {&iso, &v1, MapStatus::metric_mismatch},
                          {&rcl, &iso_map, MapStatus::metric_mismatch},
                          {&iso, &iso_map, MapStatus::ok},
                          {&rcl, &rcl_map, MapStatus::ok},
                          {&rcl, &v1, MapStatus::ok}};
    for (const Case& c : cases) {
        auto m = std::make_unique<ComfortMonitor<double>>();
        ASSERT_TRUE(m->initialize(kTruck, ModelFeatures::nonlinear(), r.route, *c.cal).ok());
        EXPECT_EQ(m->attach_map(c.image->data(), c.image->size()), c.expected);
        MonitorInputs in;
        in.speed_valid = true;
        const MonitorOutputs& out = m->step(in);
        const bool refused = c.expected != MapStatus::ok;
        EXPECT_EQ(m->has_map(), !refused);
        EXPECT_EQ((out.fault_bits & fault_bit(FaultReason::map_refused)) != 0, refused);
        EXPECT_EQ(out.limit_from_map, !refused);
        EXPECT_EQ(out.metric, c.cal->metric);
    }
}

// The truck stands on level road; the accelerometer reads gravity and, from
// 2 to 5 s, a sine of amplitude a at f Hz. The monitor at 1 kHz for 9 s.
template <typename T>
std::vector<MonitorOutputs> standing_with_burst(const MonitorCalibration& cal, double a, double f_hz) {
    static TestRoute flat(100.0, [](double) { return 0.0; });
    auto m = std::make_unique<ComfortMonitor<T>>();
    EXPECT_TRUE(m->initialize(kTruck, ModelFeatures::nonlinear(), flat.route, cal).ok());
    return test_support::drive(*m, 9.0, [&](std::uint64_t tick, MonitorInputs& in) {
        const double t = static_cast<double>(tick) * 1e-3;
        in.speed_kmh = 0.0;
        in.acc_valid = true;
        in.acc_mps2 =
            9.81 + (t >= 2.0 && t < 5.0 ? a * std::sin(2.0 * 3.14159265358979323846 * f_hz * t) : 0.0);
    });
}

MonitorCalibration iso_calibration() {
    MonitorCalibration c;
    c.metric = ComfortMetric::iso2631;
    c.has_accelerometer = true;
    return c;
}

template <typename T>
class MeasuredIso : public ::testing::Test {};
TYPED_TEST_SUITE(MeasuredIso, Scalars);

// A 5 Hz sine of 1 m/s^2: Wk(5 Hz) is 1.04 (the standard's table: 1.036), so
// the weighted RMS is 0.73 m/s^2, far over 0.315: the warning must come on
// within the window's second of the burst's start and say why; the reported
// RMS is the analog's A |Wk| / sqrt(2) within 3 % (the digital filter's
// 0.01 dB, the 10 ms blocks' phase, the window's start: a few tenths of a
// per cent; 3 % leaves room for fixed point's and float's own few ppm).
TYPED_TEST(MeasuredIso, WarnsOnTheWeightedRmsAndSaysWhy) {
    const auto log = standing_with_burst<TypeParam>(iso_calibration(), 1.0, 5.0);
    std::size_t first_on = 0;
    double peak = 0.0;
    for (std::size_t t = 0; t < log.size(); ++t) {
        if (log[t].warning && first_on == 0) first_on = t;
        if (log[t].measured_rcl_valid) peak = std::max(peak, log[t].measured_wk_rms_mps2);
        EXPECT_EQ(log[t].predicted_rcl_db, 0.0);  // the RCL is not what this monitor measures
    }
    ASSERT_GT(first_on, 2000u);
    EXPECT_LT(first_on, 3000u);
    EXPECT_EQ(log[first_on].warning_reason, WarningReason::measured_iso2631);
    EXPECT_NEAR(peak, 1.036 / std::sqrt(2.0), 0.03 * 0.73);
    // Before the burst, gravity alone: valid, nearly zero (the filter started settled).
    EXPECT_TRUE(log[1900].measured_rcl_valid);
    EXPECT_LT(log[1900].measured_wk_rms_mps2, 1e-3);
    EXPECT_FALSE(log[1900].warning);
    // Off again after the burst (its window empties at 6 s, then the 2 s minimum on time at most).
    EXPECT_FALSE(log.back().warning);
}

// A heave of 0.4 m/s^2 at 0.3 Hz: an RMS of 0.28 m/s^2, 109 dB, which the RCL
// on 103 dB (a low threshold, for the test) warns on; Wk's 0.4 Hz band limit
// takes most of it away (|Wk(0.3 Hz)| about 0.15): the ISO monitor stays quiet.
TEST(MeasuredIso, ASlowHeaveIsTheRclsNotIsos) {
    MonitorCalibration rcl;
    rcl.has_accelerometer = true;
    rcl.measured_rcl_on_db = 103.0;
    MonitorCalibration iso = iso_calibration();
    const auto by_rcl = standing_with_burst<double>(rcl, 0.4, 0.3);
    const auto by_iso = standing_with_burst<double>(iso, 0.4, 0.3);
    bool rcl_warned = false, iso_warned = false;
    double iso_peak = 0.0;
    for (const auto& o : by_rcl) rcl_warned = rcl_warned || o.warning_reason == WarningReason::measured_rcl;
    for (const auto& o : by_iso) {
        iso_warned = iso_warned || o.warning;
        iso_peak = std::max(iso_peak, o.measured_wk_rms_mps2);
    }
    EXPECT_TRUE(rcl_warned);
    EXPECT_FALSE(iso_warned);
    EXPECT_LT(iso_peak, 0.1);
}

}  // namespace
}  // namespace halftruck
