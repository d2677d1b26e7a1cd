// halftruck parity: the float and fixed-point cores against double on the
// issue's parity cases, with the bars the parity test asserts.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "io/json_object.hpp"
#include "ride/parity.hpp"
#include "ride/quantities_table.hpp"

namespace halftruck::host {

namespace {

std::vector<OptionSpec> parity_options() {
    return {
        {"belgian-csv", true, false, "FILE",
         "the Belgian-block track (default: the bundled data/roads/belgian_block_track.csv)"},
        {"no-limits", false, false, "", "skip the comfort-limit comparison (the slow part)"},
        {"cases", false, false, "", "also print every case"},
        {"json", false, false, "", "print one JSON object"},
        {"help", false, false, "", "show this help"},
    };
}

JsonObject scalar_json(double peak, double rcl, double smooth, double rough, double limit, bool with_limits,
                       std::uint64_t saturations, double aw, double mtvv, double vdv) {
    JsonObject o;
    o.add("peak_acc_error", peak);
    o.add("peak_rcl_error_db", rcl);
    o.add("sample_acc_error_contact", smooth);
    o.add("sample_acc_error_liftoff_or_bump", rough);
    o.add("sample_acc_error", smooth > rough ? smooth : rough);
    if (with_limits)
        o.add("limit_error_kmh", limit);
    else
        o.add_null("limit_error_kmh");
    o.add("saturations", saturations);
    o.add("iso2631", JsonObject().add("aw_error", aw).add("mtvv_error", mtvv).add("vdv_error", vdv));
    return o;
}

JsonObject error_json(const ScalarError& e) {
    JsonObject o;
    o.add("peak_acc_error", e.peak_acc)
        .add("peak_rcl_error_db", e.peak_rcl_db)
        .add("sample_acc_error", e.sample_acc);
    o.add("iso2631", JsonObject().add("aw_error", e.aw).add("mtvv_error", e.mtvv).add("vdv_error", e.vdv));
    o.add("saturations", e.saturations);
    return o;
}

}  // namespace

int parity_command(const std::vector<std::string>& args) {
    const auto table = parity_options();
    const ParsedOptions options = parse_options("parity", table, args);
    if (options.has("help")) {
        std::printf(
            "usage: halftruck parity [options]\n\nRuns the parity cases (the spec's obstacles, ISO 8608 "
            "roads A "
            "to E, the Belgian block; both model variants) in double, float and fixed point, and prints how "
            "far "
            "float and fixed are from double.\n\n%s",
            options_help(table).c_str());
        return 0;
    }
    const std::string belgian =
        options.value("belgian-csv").value_or(HALFTRUCK_DATA_DIR "/roads/belgian_block_track.csv");
    const bool with_limits = !options.has("no-limits");
    const auto roads = parity_roads(belgian);
    const ParityReport report = run_parity(roads, with_limits);
    const ParitySummary s = summarize(report);

    if (options.has("json")) {
        JsonObject o;
        o.add("cases", static_cast<std::uint64_t>(report.cases.size()));
        o.add("truck", "damped");
        o.add("belgian_csv", belgian);
        o.add("float", scalar_json(s.float_peak, s.float_rcl_db, s.float_smooth, s.float_rough,
                                   s.float_limit_kmh, with_limits, 0, s.float_aw, s.float_mtvv, s.float_vdv));
        o.add("fixed",
              scalar_json(s.fixed_peak, s.fixed_rcl_db, s.fixed_smooth, s.fixed_rough, s.fixed_limit_kmh,
                          with_limits, s.fixed_saturations, s.fixed_aw, s.fixed_mtvv, s.fixed_vdv));
        o.add("ranges", quantity_ranges_json(report.peaks));
        if (options.has("cases")) {
            std::vector<JsonObject> rows;
            for (const ParityCase& c : report.cases) {
                JsonObject r;
                r.add("road", c.road)
                    .add("speed_kmh", c.speed_kmh)
                    .add("model", c.linear ? "linear" : "nonlinear");
                r.add("contact_lost_or_bump", c.contact_lost_or_bump).add("peak_acc_mps2", c.peak_acc_mps2);
                r.add("aw_mps2", c.aw_mps2);
                r.add("float", error_json(c.single)).add("fixed", error_json(c.fixed));
                rows.push_back(r);
            }
            o.add("per_case", rows);
        }
        std::printf("%s\n", o.str().c_str());
        return 0;
    }
    if (options.has("cases")) {
        std::printf("%-34s %6s %-9s %5s %9s | %9s %9s %9s | %9s %9s %9s %4s\n", "road", "km/h", "model",
                    "rough", "peak m/s2", "float pk", "RCL dB", "samples", "fixed pk", "RCL dB", "samples",
                    "sat");
        for (const ParityCase& c : report.cases)
            std::printf("%-34s %6.0f %-9s %5s %9.3f | %9.2e %9.2e %9.2e | %9.2e %9.2e %9.2e %4llu\n",
                        c.road.c_str(), c.speed_kmh, c.linear ? "linear" : "nonlinear",
                        c.contact_lost_or_bump ? "yes" : "no", c.peak_acc_mps2, c.single.peak_acc,
                        c.single.peak_rcl_db, c.single.sample_acc, c.fixed.peak_acc, c.fixed.peak_rcl_db,
                        c.fixed.sample_acc, static_cast<unsigned long long>(c.fixed.saturations));
        for (const ParityLimit& l : report.limits)
            std::printf("limit %-34s %-9s %-11s double %6.1f  float %6.1f  fixed %6.1f km/h\n",
                        l.road.c_str(), l.linear ? "linear" : "nonlinear", l.status.c_str(), l.double_kmh,
                        l.float_kmh, l.fixed_kmh);
        std::printf("\n");
    }
    std::printf("%zu cases (damped truck), worst error against double, and the bar each must meet:\n",
                report.cases.size());
    std::printf("%-7s %22s %16s %26s %26s %18s %12s\n", "scalar", "peak acceleration", "peak RCL",
                "per sample, contact kept", "per sample, off/bump stop", "comfort limit", "saturations");
    const auto row = [&](const char* name, double pk, double pkb, double rcl, double rclb, double sm,
                         double smb, double ro, double rob, double lim, double limb, std::uint64_t sat) {
        char limit[64] = "not run";
        if (with_limits)
            std::snprintf(limit, sizeof limit, "%.2f km/h%s", lim,
                          limb > 0 ? (lim <= limb ? " ok" : " OVER") : "");
        std::printf("%-7s %13.2e (%.1e) %9.2e dB (%g) %17.2e (%.1e) %17.2e (%.1e) %18s %12llu\n", name, pk,
                    pkb, rcl, rclb, sm, smb, ro, rob, limit, static_cast<unsigned long long>(sat));
    };
    row("float", s.float_peak, kFloatPeakBar, s.float_rcl_db, kFloatRclBarDb, s.float_smooth, kFloatSmoothBar,
        s.float_rough, kFloatRoughBar, s.float_limit_kmh, 0.0, 0);
    row("fixed", s.fixed_peak, kFixedPeakBar, s.fixed_rcl_db, kFixedRclBarDb, s.fixed_smooth, kFixedSmoothBar,
        s.fixed_rough, kFixedRoughBar, s.fixed_limit_kmh, kFixedLimitBarKmh, s.fixed_saturations);
    std::printf("\nISO 2631-1 (Wk) against double, worst relative error (bar %.1e each):\n", kIsoMeasureBar);
    const auto iso_row = [](const char* name, double aw, double mtvv, double vdv) {
        const bool ok = aw <= kIsoMeasureBar && mtvv <= kIsoMeasureBar && vdv <= kIsoMeasureBar;
        std::printf("%-7s aw %9.2e  MTVV %9.2e  VDV %9.2e %s\n", name, aw, mtvv, vdv, ok ? "ok" : "OVER");
    };
    iso_row("float", s.float_aw, s.float_mtvv, s.float_vdv);
    iso_row("fixed", s.fixed_aw, s.fixed_mtvv, s.fixed_vdv);
    std::printf(
        "\nlargest magnitude of each quantity over the double runs, against the fixed-point format:\n%s",
        quantity_ranges_text(report.peaks).c_str());
    return 0;
}

}  // namespace halftruck::host
