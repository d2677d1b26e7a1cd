// The comfort-limit map of a route, built on the host: every look-ahead window
// of the monitor (LookaheadLimits: the same cut, the same clean starts, the
// same apply ranges) searched alone with the spec's full search, on all cores,
// then folded into the map's cells (core/include/halftruck/limit/comfort_limit_map.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "halftruck/limit/comfort_limit_map.hpp"
#include "halftruck/model/model_features.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "halftruck/monitor/lookahead_limits.hpp"
#include "halftruck/monitor/monitor_calibration.hpp"

namespace halftruck::host {

struct MapBuildConfig {
    std::vector<VehicleParams> payloads;  // strictly increasing sprung mass
    ModelFeatures features{};
    MonitorCalibration calibration{};         // the window geometry, dt, tau, metric and its limit
    SweepConfig sweep{5.0, 150.0, 1.0, 0.1};  // the spec's full search
    std::uint32_t cell_mm = 5000;
    unsigned threads = 1;
    bool lanes =
        true;  // each window's speeds in SIMD lanes (lane_limit_search.hpp); false: the core's search
};

// The search's run config: the calibration's dt, tau and limit, with every
// step fed to the running RMS (block 1), as `halftruck limit` and the spec run
// it; the calibration's block means of 10 are the ECU's memory saving.
LimitSearchConfig map_search_config(const MapBuildConfig& config);

struct PayloadMap {
    VehicleParams params{};
    std::vector<WindowLimit> windows;  // window k's result, in route order
    std::vector<CellLimit> cells;
};

struct RouteMap {
    std::vector<PayloadMap> payloads;
    std::uint32_t cell_mm = 5000;
    double window_length_m = 0.0;
    double window_hop_m = 0.0;
    // What the windows were judged by: the RCL against threshold dB, or the
    // MTVV against threshold m/s^2 (the calibration's metric).
    ComfortMetric metric = ComfortMetric::rcl;
    double threshold = kComfortLimitDb;
    std::vector<double> window_to_m;  // where window k ends (its start is its result's start_m)
    std::uint64_t steps = 0;          // model steps of every search
    double elapsed_s = 0.0;
};

// InputError when the payloads are not in strictly increasing mass, a cell
// spacing or thread count is out of range, or a window's search cannot run.
// The result does not depend on the thread count.
RouteMap build_route_map(const CompactRoute& route, const MapBuildConfig& config);

// The cells from one payload's window limits: a cell takes the lowest limit
// that applies anywhere in it, and over a connected rough stretch (non-level
// windows whose apply ranges join within 0.5 m, as LookaheadLimits::query()
// joins them) the lowest of the stretch's windows from that cell on: the
// windows of the stretch not yet passed. Limits are rounded down to 0.1 km/h.
std::vector<CellLimit> cells_from_windows(const std::vector<WindowLimit>& windows, const CompactRoute& route,
                                          std::uint32_t cell_mm, const SweepConfig& sweep);

// A run of equal cells over every payload.
struct MapSegment {
    double from_m = 0.0;
    double to_m = 0.0;
    std::vector<CellLimit> limits;  // one per payload, in payload order
};

std::vector<MapSegment> map_segments(const RouteMap& map, const CompactRoute& route);

}  // namespace halftruck::host
