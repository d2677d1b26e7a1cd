#include "map/map_builder.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "lanes/lane_limit_search.hpp"
#include "ride/ride_run.hpp"
#include "threads/spread_thread.hpp"

namespace halftruck::host {

namespace {

using Lookahead = LookaheadLimits<double, kHostRmsCapacity, 3>;
using Search = ComfortLimitSearch<double, kHostRmsCapacity>;

constexpr double kJoinM = 0.5;  // as LookaheadLimits: rough ranges this close are one rough road

std::uint16_t dkmh_down(double kmh) {
    const double d = std::floor(kmh * 10.0 + 1e-6);  // 1e-6: 25.3 stays 25.3, not 25.2
    return static_cast<std::uint16_t>(std::clamp(d, 0.0, static_cast<double>(kMapLimitMask)));
}

CellStatus cell_status(LimitStatus s) {
    switch (s) {
        case LimitStatus::found:
            return CellStatus::found;
        case LimitStatus::below_range:
            return CellStatus::below_range;
        default:
            return CellStatus::above_range;
    }
}

std::size_t cell_at(double x_m, const CompactRoute& route, std::uint32_t cell_mm, std::size_t cells) {
    const double u = (x_m - route.begin_m) / (static_cast<double>(cell_mm) * 1e-3);
    if (!(u > 0.0)) return 0;
    if (u >= static_cast<double>(cells - 1)) return cells - 1;
    return static_cast<std::size_t>(u);
}

}  // namespace

LimitSearchConfig map_search_config(const MapBuildConfig& config) {
    LimitSearchConfig c;
    c.sweep = config.sweep;
    c.run.dt_s = config.calibration.model_dt_s;
    c.run.tau_s = config.calibration.rms_tau_s;
    c.run.limit_db = config.calibration.limit_db;
    c.run.block_samples = 1;
    c.metric = MetricConfig{config.calibration.metric, config.calibration.limit_mps2};
    return c;
}

std::vector<CellLimit> cells_from_windows(const std::vector<WindowLimit>& windows, const CompactRoute& route,
                                          std::uint32_t cell_mm, const SweepConfig& sweep) {
    const std::size_t n = map_cell_count(route.end_m() - route.begin_m, cell_mm);
    std::vector<CellLimit> cells(n, CellLimit{CellStatus::above_range, dkmh_down(sweep.v_hi_kmh)});
    // The rough windows by where they start to apply, cut into connected stretches.
    std::vector<const WindowLimit*> rough;
    for (const WindowLimit& w : windows)
        if (!w.level) rough.push_back(&w);
    std::stable_sort(rough.begin(), rough.end(), [](const WindowLimit* a, const WindowLimit* b) {
        return a->apply_from_m < b->apply_from_m;
    });
    for (std::size_t first = 0; first < rough.size();) {
        std::size_t last = first;
        double reach_m = rough[first]->apply_to_m;
        while (last + 1 < rough.size() && rough[last + 1]->apply_from_m <= reach_m + kJoinM)
            reach_m = std::max(reach_m, rough[++last]->apply_to_m);
        const std::size_t from_cell = cell_at(rough[first]->apply_from_m, route, cell_mm, n);
        for (std::size_t i = first; i <= last; ++i) {
            const WindowLimit& w = *rough[i];
            const CellLimit value{cell_status(w.status), dkmh_down(w.limit_kmh)};
            const std::size_t to_cell = cell_at(w.apply_to_m, route, cell_mm, n);
            for (std::size_t c = from_cell; c <= to_cell; ++c)
                if (value.limit_dkmh < cells[c].limit_dkmh) cells[c] = value;
        }
        first = last + 1;
    }
    return cells;
}

RouteMap build_route_map(const CompactRoute& route, const MapBuildConfig& config) {
    const auto started = std::chrono::steady_clock::now();
    if (config.payloads.empty()) throw InputError("map: no payload to map");
    if (config.payloads.size() > kMapMaxPayloads)
        throw InputError("map: " + std::to_string(config.payloads.size()) + " payloads: at most " +
                         std::to_string(kMapMaxPayloads) + " fit a map");
    for (std::size_t p = 1; p < config.payloads.size(); ++p) {
        const double a = config.payloads[p - 1].sprung_mass_kg, b = config.payloads[p].sprung_mass_kg;
        if (!(static_cast<float>(b) > static_cast<float>(a)))
            throw InputError("map: payloads out of order: payload " + std::to_string(p + 1) + " (" +
                             text::format_number(b) + " kg) is not heavier than payload " +
                             std::to_string(p) + " (" + text::format_number(a) +
                             " kg); give them in strictly increasing sprung mass");
    }
    if (config.cell_mm < kMapMinCellMm || config.cell_mm > kMapMaxCellMm)
        throw InputError("map: --cell-m " + text::format_number(config.cell_mm * 1e-3) +
                         ": expected 0.01 to 1000 m");
    if (config.threads < 1 || config.threads > 1024)
        throw InputError("map: --threads " + std::to_string(config.threads) + ": expected 1 to 1024");

    RouteMap map;
    map.cell_mm = config.cell_mm;
    map.window_length_m = config.calibration.window_length_m;
    map.window_hop_m = config.calibration.window_hop_m;
    map.metric = config.calibration.metric;
    map.threshold = config.calibration.metric == ComfortMetric::iso2631 ? config.calibration.limit_mps2
                                                                        : config.calibration.limit_db;
    map.payloads.resize(config.payloads.size());
    std::vector<std::unique_ptr<Lookahead>> ahead;
    for (std::size_t p = 0; p < config.payloads.size(); ++p) {
        map.payloads[p].params = config.payloads[p];
        ahead.push_back(std::make_unique<Lookahead>());
        if (!ahead[p]->initialize(map.payloads[p].params, config.features, route, config.calibration))
            throw InputError("map: payload " + std::to_string(p + 1) +
                             ": the comfort-limit search cannot start on this route with these parameters");
        map.payloads[p].windows.resize(ahead[p]->window_count());
    }
    for (std::size_t k = 0; k < ahead.front()->window_count(); ++k)
        map.window_to_m.push_back(ahead.front()->window_to_m(k));
    // One task a (payload, window), taken in order by whichever thread is free;
    // each result goes to its own slot, so the thread count changes nothing.
    std::vector<std::pair<std::size_t, std::size_t>> tasks;
    for (std::size_t p = 0; p < ahead.size(); ++p)
        for (std::size_t k = 0; k < ahead[p]->window_count(); ++k) tasks.emplace_back(p, k);
    const LimitSearchConfig search_config = map_search_config(config);
    std::atomic<std::size_t> next{0};
    // Each window's speeds in SIMD lanes (one thread each: the windows are
    // spread over the threads), or the core's search one speed at a time.
    const auto worker = [&]() {
        auto search = std::make_unique<Search>();
        auto lanes = std::make_unique<LaneLimitSearch<double>>(1);
        for (std::size_t t = next++; t < tasks.size(); t = next++) {
            const auto [p, k] = tasks[t];
            map.payloads[p].windows[k] = config.lanes ? ahead[p]->search_alone(k, search_config, *lanes)
                                                      : ahead[p]->search_alone(k, search_config, *search);
        }
    };
    const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(config.threads, tasks.size()));
    std::vector<SpreadThread> pool;
    pool.reserve(threads);
    for (unsigned i = 1; i < threads; ++i) pool.emplace_back(i, worker);
    worker();
    for (SpreadThread& t : pool) t.join();

    for (std::size_t p = 0; p < map.payloads.size(); ++p) {
        PayloadMap& pm = map.payloads[p];
        for (std::size_t k = 0; k < pm.windows.size(); ++k) {
            if (pm.windows[k].status == LimitStatus::invalid || pm.windows[k].status == LimitStatus::running)
                throw InputError("map: payload " + std::to_string(p + 1) + ", window " + std::to_string(k) +
                                 " from " + text::format_label(ahead[p]->window_from_m(k)) +
                                 " m: the comfort-limit search could not run");
            map.steps += pm.windows[k].steps;
        }
        pm.cells = cells_from_windows(pm.windows, route, config.cell_mm, config.sweep);
    }
    map.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return map;
}

std::vector<MapSegment> map_segments(const RouteMap& map, const CompactRoute& route) {
    std::vector<MapSegment> out;
    if (map.payloads.empty()) return out;
    const std::size_t n = map.payloads.front().cells.size();
    const double cell_m = static_cast<double>(map.cell_mm) * 1e-3;
    const auto same = [&](std::size_t a, std::size_t b) {
        for (const PayloadMap& p : map.payloads)
            if (p.cells[a].limit_dkmh != p.cells[b].limit_dkmh || p.cells[a].status != p.cells[b].status)
                return false;
        return true;
    };
    for (std::size_t first = 0; first < n;) {
        std::size_t last = first;
        while (last + 1 < n && same(first, last + 1)) ++last;
        MapSegment s;
        s.from_m = route.begin_m + cell_m * static_cast<double>(first);
        s.to_m = std::min(route.begin_m + cell_m * static_cast<double>(last + 1), route.end_m());
        for (const PayloadMap& p : map.payloads) s.limits.push_back(p.cells[first]);
        out.push_back(s);
        first = last + 1;
    }
    return out;
}

}  // namespace halftruck::host
