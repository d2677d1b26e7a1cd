#include <cmath>
#include <cstdio>
#include <string>

#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "cli/input_error.hpp"
#include "cli/run_options.hpp"
#include "halftruck/comfort/ride_comfort.hpp"
#include "io/input_files_json.hpp"
#include "io/input_text.hpp"
#include "io/json_object.hpp"
#include "ride/comfort_limit.hpp"

namespace halftruck::host {

namespace {

std::vector<OptionSpec> limit_options() {
    // No --duration: each run of the search lasts the spec's default.
    std::vector<OptionSpec> own = metric_options();
    const std::vector<OptionSpec> rest = {
        {"from-kmh", true, false, "V", "lowest speed of the search, km/h (default 5)"},
        {"to-kmh", true, false, "V", "highest speed of the search, km/h (default 150)"},
        {"step-kmh", true, false, "S", "sweep step, km/h (default 1)"},
        {"resolution-kmh", true, false, "S", "bisection resolution, km/h (default 0.1)"},
        {"threads", true, false, "N", "threads running the search's speeds (default: the machine's cores)"},
        {"scalar-search", false, false, "",
         "one speed at a time on one core, the core's own search (the reference; same answer)"},
        {"json", false, false, "", "print one JSON object"},
        {"help", false, false, "", "show this help"},
    };
    own.insert(own.end(), rest.begin(), rest.end());
    return run_command_options(own, false);
}

// The decimals a resolution needs: 0.1 -> 1, 0.5 -> 1, 0.05 -> 2, 1 -> 0.
int decimals_of(double resolution_kmh) {
    const double d = std::ceil(-std::log10(resolution_kmh) - 1e-9);
    return d < 0.0 ? 0 : d > 6.0 ? 6 : static_cast<int>(d);
}

// The limit by ISO 2631-1's MTVV, each figure on its true side as the RCL's.
void print_iso_limit(const LimitResult& r, const RideRunConfig& config, const SweepConfig& sweep) {
    switch (r.status) {
        case LimitStatus::found:
            std::printf(
                "comfort speed limit %s km/h (ISO 2631-1 MTVV %.4f m/s^2 at %s km/h; %s km/h is over %g "
                "m/s^2)\n",
                text::format_rounded(r.limit_kmh, decimals_of(sweep.resolution_kmh), true).c_str(),
                std::floor(r.rcl_at_limit_db * 1e4) / 1e4, text::format_rounded(r.limit_kmh, 6, true).c_str(),
                text::format_rounded(r.first_over_kmh, 6, false).c_str(), config.limit_mps2);
            break;
        case LimitStatus::above_range:
            std::printf(
                "comfort speed limit above %g km/h: no speed up to there has an ISO 2631-1 MTVV over %g "
                "m/s^2 "
                "(%.4f m/s^2 at %g km/h)\n",
                r.limit_kmh, config.limit_mps2, r.rcl_at_limit_db, r.limit_kmh);
            break;
        case LimitStatus::below_range:
            std::printf(
                "comfort speed limit below %g km/h: already there the ISO 2631-1 MTVV is over %g m/s^2\n",
                r.limit_kmh, config.limit_mps2);
            break;
        default:
            break;
    }
}

}  // namespace

int limit_command(const std::vector<std::string>& args) {
    const auto table = limit_options();
    const ParsedOptions options = parse_options("limit", table, args);
    if (options.has("help")) {
        std::printf(
            "usage: halftruck limit [options]\n\nThe largest speed up to which every speed keeps the peak "
            "RCL at or "
            "below 113 dB.\n\n%s",
            options_help(table).c_str());
        return 0;
    }
    RideRunConfig config = ride_config_from(options);
    metric_from(options, config);
    const bool iso = config.metric == ComfortMetric::iso2631;
    const HostRoad road = road_from(options);
    for (const char* name : {"from-kmh", "to-kmh"}) require_plausible_speed(options, name);
    SweepConfig sweep;
    sweep.v_lo_kmh = positive_or(options, "from-kmh", sweep.v_lo_kmh);
    sweep.v_hi_kmh = positive_or(options, "to-kmh", sweep.v_hi_kmh);
    sweep.sweep_step_kmh = positive_or(options, "step-kmh", sweep.sweep_step_kmh);
    sweep.resolution_kmh = positive_or(options, "resolution-kmh", sweep.resolution_kmh);
    LimitSearchRun how;
    how.lanes = !options.has("scalar-search");
    how.threads = threads_from(options);
    const LimitResult r = find_comfort_limit(road, config, sweep, how);

    if (options.has("json")) {
        JsonObject report;
        report.add("limit_kmh", r.limit_kmh);
        report.add("status", limit_status_name(r.status));
        // An exceeding run stops at its first sample over the limit, so below range
        // the level at v_lo is only "over"; above range no speed was found over.
        report.add("metric", comfort_metric_name(config.metric));
        const char* level_key = iso ? "mtvv_at_limit_mps2" : "rcl_at_limit_db";
        if (r.status == LimitStatus::below_range)
            report.add_null(level_key);
        else
            report.add(level_key, r.rcl_at_limit_db);
        if (r.status == LimitStatus::above_range)
            report.add_null("first_over_kmh");
        else
            report.add("first_over_kmh", r.first_over_kmh);
        if (iso)
            report.add("limit_mps2", config.limit_mps2);
        else
            report.add("limit_db", kComfortLimitDb);
        report.add("runs", r.runs);
        report.add("steps", r.steps);
        report.add("elapsed_s", r.elapsed_s);
        report.add("lane_steps", r.lane_steps);
        report.add("core_steps", r.core_steps);
        report.add("settled_steps", r.settled_steps);
        report.add("threads", static_cast<std::uint64_t>(r.threads));
        report.add("model", model_name(config.features));
        report.add("scalar", scalar_name(config.scalar));
        if (config.scalar == Scalar::fixed_point) report.add("saturations", r.saturations);
        report.add("road", road.description());
        add_input_files(report, options);
        report.add("tau_s", config.tau_s);
        report.add("dt_s", config.dt_s);
        std::printf("%s\n", report.str().c_str());
        return 0;
    }
    if (iso) {
        print_iso_limit(r, config, sweep);
    } else
        switch (r.status) {
            case LimitStatus::found: {
                // Each figure on its true side: the limit at the resolution's digits and
                // its level rounded down, the speeds the bisection ended on as they were
                // run (to 6 decimals, away from the limit).
                const int digits = decimals_of(sweep.resolution_kmh);
                std::printf(
                    "comfort speed limit %s km/h (peak RCL %.2f dB at %s km/h; %s km/h is over %g dB)\n",
                    text::format_rounded(r.limit_kmh, digits, true).c_str(),
                    std::floor(r.rcl_at_limit_db * 100.0) / 100.0,
                    text::format_rounded(r.limit_kmh, 6, true).c_str(),
                    text::format_rounded(r.first_over_kmh, 6, false).c_str(), kComfortLimitDb);
                break;
            }
            case LimitStatus::above_range:
                std::printf(
                    "comfort speed limit above %g km/h: no speed up to there exceeds %g dB (peak RCL %.2f dB "
                    "at "
                    "%g km/h)\n",
                    r.limit_kmh, kComfortLimitDb, r.rcl_at_limit_db, r.limit_kmh);
                break;
            case LimitStatus::below_range:
                std::printf("comfort speed limit below %g km/h: already there the peak RCL is over %g dB\n",
                            r.limit_kmh, kComfortLimitDb);
                break;
            default:
                break;
        }
    std::printf("%s, %s model; %llu runs, %llu steps, %.3f s\n", road.description().c_str(),
                model_name(config.features).c_str(), static_cast<unsigned long long>(r.runs),
                static_cast<unsigned long long>(r.steps), r.elapsed_s);
    if (config.scalar == Scalar::fixed_point)
        std::printf("fixed point: %llu saturations%s\n", static_cast<unsigned long long>(r.saturations),
                    r.saturations ? " (results clipped at a format's range: not to be trusted)" : "");
    return 0;
}

}  // namespace halftruck::host
