// The map builder: how window limits fold into cells (the lowest that applies
// in a cell; over a connected rough stretch the lowest of the windows not yet
// passed, as the monitor's query joins them), and the image it writes read
// back by the core's ComfortLimitMap, cell for cell.
#include "map/map_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "halftruck/limit/comfort_limit_map.hpp"
#include "map/map_image.hpp"
#include "ride/ride_run.hpp"
#include "road/route_compose.hpp"
#include "road/route_table.hpp"

namespace halftruck::host {
namespace {

RouteTable flat_route(double length_m) {
    RoadProfile p;
    for (double x = 0.0; x <= length_m + 1e-9; x += 0.05) {
        p.distance_m.push_back(x);
        p.elevation_m.push_back(x >= 50.0 && x <= 60.0 ? 0.06 * std::sin(M_PI * (x - 50.0) / 10.0) : 0.0);
    }
    return RouteTable::from_profile(p, "test route");
}

WindowLimit rough(double from_m, double to_m, double kmh, LimitStatus s = LimitStatus::found) {
    WindowLimit w;
    w.status = s;
    w.level = false;
    w.limit_kmh = kmh;
    w.start_m = w.apply_from_m = from_m;
    w.apply_to_m = to_m;
    return w;
}

WindowLimit level(double from_m, double to_m) {
    WindowLimit w = rough(from_m, to_m, 150.0, LimitStatus::above_range);
    w.level = true;
    return w;
}

const SweepConfig kFull{5.0, 150.0, 1.0, 0.1};

TEST(MapCells, AWindowLimitsTheCellsItAppliesIn) {
    const RouteTable t = flat_route(100.0);
    const auto cells = cells_from_windows({level(0, 60), rough(50.1, 62.2, 25.3125), level(60, 100)},
                                          t.route(), 5000, kFull);
    ASSERT_EQ(cells.size(), 21u);
    for (std::size_t c = 0; c < cells.size(); ++c) {
        const bool on = c >= 10 && c <= 12;                    // 50-65 m
        EXPECT_EQ(cells[c].limit_dkmh, on ? 253 : 1500) << c;  // rounded down to 0.1 km/h
        EXPECT_EQ(cells[c].status, on ? CellStatus::found : CellStatus::above_range) << c;
    }
}

TEST(MapCells, ARoughStretchCarriesItsLowestOverTheCellsBeforeIt) {
    const RouteTable t = flat_route(300.0);
    // Three windows whose ranges join (within 0.5 m) and one apart.
    const auto cells = cells_from_windows({rough(100.0, 130.0, 40.0), rough(130.4, 159.0, 30.0),
                                           rough(150.0, 170.0, 60.0), rough(200.0, 210.0, 20.0)},
                                          t.route(), 5000, kFull);
    for (std::size_t c = 20; c <= 31; ++c)
        EXPECT_EQ(cells[c].limit_dkmh, 300) << c;  // 100-160 m: the 30 ahead
    EXPECT_EQ(cells[32].limit_dkmh, 600);          // 160-165 m: only the last window is ahead
    EXPECT_EQ(cells[34].limit_dkmh, 600);          // 170-175 m: its end
    EXPECT_EQ(cells[35].limit_dkmh, 1500);         // the gap: nothing
    EXPECT_EQ(cells[19].limit_dkmh, 1500);         // before the stretch
    EXPECT_EQ(cells[40].limit_dkmh, 200);          // the separate one
    EXPECT_EQ(cells[39].limit_dkmh, 1500);
}

TEST(MapCells, BelowRangeAndANonLevelWindowAboveRangeBridge) {
    const RouteTable t = flat_route(300.0);
    // A rough window with nothing over up to 150 km/h still joins the stretch
    // (as query() counts every non-level window), so 100-130 m takes the 5.
    const auto cells = cells_from_windows({rough(100.0, 130.0, 150.0, LimitStatus::above_range),
                                           rough(130.0, 140.0, 5.0, LimitStatus::below_range)},
                                          t.route(), 5000, kFull);
    EXPECT_EQ(cells[20].limit_dkmh, 50);
    EXPECT_EQ(cells[20].status, CellStatus::below_range);
    EXPECT_EQ(cells[28].status, CellStatus::below_range);
    EXPECT_EQ(cells[29].status, CellStatus::above_range);  // 145 m
}

// The warnings the on-board search gives: the map's lowest over the cells from
// the front axle to the end of the look-ahead against the monitor's own
// query() over the same windows searched the same way (the full sweep, every
// step into the RMS), on a road with a hump and a rough ISO stretch. The map
// is never above the query (it rounds down, and a cell counts a window that
// applies anywhere in it); it is below by more than its 0.1 km/h rounding only
// where a window's apply range begins or ends within a cell of the range.
TEST(MapCells, LowestAheadIsTheMonitorsQuery) {
    const ComposedRoute composed = compose_route(
        "spacing 0.05\nflat 50\nbump 0.06 10\nflat 90\niso8608 A 120 1\nflat 60\n", "test.spec");
    const RouteTable t = RouteTable::from_profile(composed.profile, "test.spec");
    MonitorCalibration cal;
    cal.sweep = kFull;
    cal.rms_block_samples = 1;
    cal.search_speed_band = false;  // the map holds every speed's limit: so does this query
    const VehicleParams truck = damped_example_truck();
    auto ahead = std::make_unique<LookaheadLimits<double, kHostRmsCapacity, 16>>();
    ASSERT_TRUE(ahead->initialize(truck, ModelFeatures{}, t.route(), cal));
    ASSERT_LE(ahead->window_count(), 16u);  // all in the ring at once
    while (ahead->next_window() < ahead->window_count()) ahead->work(100000000, t.route().begin_m);

    MapBuildConfig config;
    config.payloads = {truck};
    config.calibration = cal;
    config.threads = 2;
    const RouteMap map = build_route_map(t.route(), config);
    const std::vector<CellLimit>& cells = map.payloads.front().cells;
    const auto near_an_edge = [&](double from_m, double to_m) {
        for (const WindowLimit& w : map.payloads.front().windows)
            if (!w.level && ((w.apply_from_m > to_m && w.apply_from_m <= to_m + 5.0) ||
                             (w.apply_to_m < from_m && w.apply_to_m >= from_m - 5.0)))
                return true;
        return false;
    };
    int compared = 0, limited = 0, exact = 0;
    const double lookahead_m = 40.0;
    for (double x = t.route().begin_m; x + lookahead_m <= t.route().end_m(); x += 1.0) {
        const LimitAhead q = ahead->query(x, x + lookahead_m);
        ASSERT_EQ(q.state, LimitState::ready) << x;
        const std::size_t first = static_cast<std::size_t>(x / 5.0);
        const std::size_t last =
            std::min(cells.size() - 1, static_cast<std::size_t>((x + lookahead_m) / 5.0));
        double lowest = 1e9;
        for (std::size_t c = first; c <= last; ++c) lowest = std::min(lowest, cells[c].limit_kmh() + 0.0);
        EXPECT_LE(lowest, q.limit_kmh + 1e-4) << "at " << x;
        if (!near_an_edge(x, x + lookahead_m)) {
            EXPECT_NEAR(lowest, q.limit_kmh, 0.1) << "at " << x;
            ++exact;
        }
        ++compared;
        if (q.limit_kmh < 100.0) ++limited;
    }
    EXPECT_GT(compared, 200);
    EXPECT_GT(limited, 100);         // the hump and the ISO road are in it
    EXPECT_GT(exact, compared / 2);  // most positions are far from an edge
}

TEST(MapImage, RoundTripsThroughTheCoreReader) {
    const RouteTable t = flat_route(100.0);
    MapBuildConfig config;
    config.payloads = {damped_example_truck(), damped_example_truck()};
    config.payloads[1].sprung_mass_kg = 12000.0;
    config.threads = 2;
    const RouteMap map = build_route_map(t.route(), config);
    const std::vector<std::uint8_t> image = encode_map_image(map, t.route());
    EXPECT_EQ(image.size(), 64u + 2 * 8 + 2 * 2 * 21 + 4);
    ComfortLimitMap reader;
    ASSERT_EQ(reader.open(image.data(), image.size(), t.route()), MapStatus::ok);
    ASSERT_EQ(reader.payload_count(), 2u);
    EXPECT_EQ(reader.payload_mass_kg(1), 12000.0f);
    for (std::size_t p = 0; p < 2; ++p)
        for (std::size_t c = 0; c < reader.cell_count(); ++c) {
            EXPECT_EQ(reader.limit(p, c).limit_dkmh, map.payloads[p].cells[c].limit_dkmh) << p << " " << c;
            EXPECT_EQ(reader.limit(p, c).status, map.payloads[p].cells[c].status) << p << " " << c;
        }
    // The hump's cell is limited for both, the level road is not.
    EXPECT_EQ(reader.limit(0, 11).status, CellStatus::found);
    EXPECT_EQ(reader.limit(1, 11).status, CellStatus::found);
    EXPECT_EQ(reader.limit(0, 2).status, CellStatus::above_range);
    // Between the two, the lower.
    const float mid = reader.limit_for_mass(9000.0f, 11).limit.limit_kmh();
    EXPECT_FLOAT_EQ(mid, std::min(reader.limit(0, 11).limit_kmh(), reader.limit(1, 11).limit_kmh()));
}

TEST(MapBuild, SameMapOnOneThreadOrMany) {
    const RouteTable t = flat_route(100.0);
    MapBuildConfig config;
    config.payloads = {damped_example_truck()};
    config.threads = 1;
    const std::vector<std::uint8_t> one = encode_map_image(build_route_map(t.route(), config), t.route());
    config.threads = 4;
    EXPECT_EQ(encode_map_image(build_route_map(t.route(), config), t.route()), one);
}

// --metric iso2631: every window's limit is what the search with the full ISO
// 2631-1 measures (`halftruck limit --metric iso2631`'s: ComfortLimitSearch
// with IsoCapacity > 0) finds on that window's road alone, exactly: the same
// speeds, runs, steps and first speed over, in lanes (each weighting its
// samples by Wk) and in the core's search alike. And the image says so.
TEST(MapBuild, Iso2631WindowsAreLimitMetricIso2631OnEachWindow) {
    const RouteTable t = flat_route(100.0);
    MapBuildConfig config;
    config.payloads = {damped_example_truck()};
    config.calibration.metric = ComfortMetric::iso2631;
    config.calibration.limit_mps2 = 0.315;
    const RouteMap lanes = build_route_map(t.route(), config);
    config.lanes = false;
    const RouteMap core = build_route_map(t.route(), config);
    auto ahead = std::make_unique<LookaheadLimits<double, kHostRmsCapacity, 3>>();
    ASSERT_TRUE(ahead->initialize(config.payloads[0], config.features, t.route(), config.calibration));
    LimitSearchConfig limit_config = map_search_config(config);
    ASSERT_EQ(limit_config.metric.metric, ComfortMetric::iso2631);
    int searched = 0;
    for (std::size_t k = 0; k < lanes.payloads[0].windows.size(); ++k) {
        const WindowLimit& w = lanes.payloads[0].windows[k];
        EXPECT_EQ(w.limit_kmh, core.payloads[0].windows[k].limit_kmh) << k;
        EXPECT_EQ(w.steps, core.payloads[0].windows[k].steps) << k;
        if (w.level) continue;
        ++searched;
        const auto road = RoadSource<double>::route(&t.route(), w.start_m, lanes.window_to_m[k]);
        auto full = std::make_unique<ComfortLimitSearch<double, kHostRmsCapacity, kHostRmsCapacity>>();
        full->start(config.payloads[0], config.features, road, limit_config);
        while (full->run(1000000) == LimitStatus::running) {
        }
        EXPECT_EQ(full->limit_kmh(), w.limit_kmh) << k;
        EXPECT_EQ(full->steps(), w.steps) << k;
        EXPECT_EQ(full->status(), w.status) << k;
        EXPECT_LE(full->rcl_at_limit_db(), 0.315) << k;  // the MTVV at the limit, m/s^2
    }
    EXPECT_GE(searched, 1);
    // Not the RCL's map: the hump's ISO limit lies above (28.3 against 25.3 km/h).
    config.calibration.metric = ComfortMetric::rcl;
    const RouteMap rcl = build_route_map(t.route(), config);
    EXPECT_GT(lanes.payloads[0].cells[11].limit_dkmh, rcl.payloads[0].cells[11].limit_dkmh + 10);
    const std::vector<std::uint8_t> image = encode_map_image(lanes, t.route());
    ComfortLimitMap reader;
    ASSERT_EQ(reader.open(image.data(), image.size(), t.route()), MapStatus::ok);
    EXPECT_EQ(reader.metric(), ComfortMetric::iso2631);
    EXPECT_EQ(reader.threshold(), 0.315f);
    const std::vector<std::uint8_t> rcl_image = encode_map_image(rcl, t.route());
    ASSERT_EQ(reader.open(rcl_image.data(), rcl_image.size(), t.route()), MapStatus::ok);
    EXPECT_TRUE(reader.judged_as(ComfortMetric::rcl, 113.0));
}

}  // namespace
}  // namespace halftruck::host
