// `halftruck paper`: every case of the spec's section 12, ours beside the
// paper's, with the assumption each of ours rests on, and plots in the spirit of
// the paper's Figs. 7 to 10. Writes DIR/paper.md and DIR/paper/*.png.
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "cli/input_error.hpp"
#include "cli/run_options.hpp"
#include "halftruck/comfort/ride_comfort.hpp"
#include "io/input_text.hpp"
#include "io/output_file.hpp"
#include "io/utf8_text.hpp"
#include "plot/gnuplot_plot.hpp"
#include "ride/comfort_limit.hpp"
#include "ride/linear_modes.hpp"
#include "ride/speed_sweep.hpp"
#include "road/road_spec.hpp"

namespace halftruck::host {

namespace {

struct Trace {
    std::vector<double> t_s, z_m, acc_mps2;
    double peak_z_m = 0.0, peak_acc_mps2 = 0.0, peak_rcl_db = 0.0, peak_theta_rad = 0.0;
    double liftoff_s = 0.0, bump_s = 0.0;
};

Trace trace(const std::string& spec, const VehicleParams& params, const ModelFeatures& features,
            double speed_kmh) {
    RideRunConfig config;
    config.params = params;
    config.features = features;
    config.speed_kmh = speed_kmh;
    Trace t;
    run_ride(HostRoad::from_spec(parse_road_spec(spec)), config, [&](const RideSample& s) {
        const auto& e = s.eval;
        t.t_s.push_back(s.t_s);
        t.z_m.push_back(s.state.z_m);
        t.acc_mps2.push_back(e.comfort_acc_mps2);
        t.peak_z_m = std::max(t.peak_z_m, std::fabs(s.state.z_m));
        t.peak_theta_rad = std::max(t.peak_theta_rad, std::fabs(s.state.theta_rad));
        t.peak_acc_mps2 = std::max(t.peak_acc_mps2, std::fabs(e.comfort_acc_mps2));
        t.peak_rcl_db = s.peak_rcl_db;
        if (e.front.tire == 0.0 || e.rear.tire == 0.0) t.liftoff_s += config.dt_s;
        if (e.front.bump_stop > 0.0 || e.rear.bump_stop > 0.0) t.bump_s += config.dt_s;
    });
    return t;
}

LimitResult limit_of(const std::string& spec, const VehicleParams& params, const ModelFeatures& features) {
    RideRunConfig config;
    config.params = params;
    config.features = features;
    return find_comfort_limit(HostRoad::from_spec(parse_road_spec(spec)), config, SweepConfig{});
}

std::string limit_text(const std::string& spec, const VehicleParams& params, const ModelFeatures& features) {
    const LimitResult r = limit_of(spec, params, features);
    char buf[64];
    switch (r.status) {
        case LimitStatus::found:
            // Rounded down: the limit printed is itself comfortable.
            std::snprintf(buf, sizeof buf, "%s km/h", text::format_rounded(r.limit_kmh, 1, true).c_str());
            break;
        case LimitStatus::below_range:
            std::snprintf(buf, sizeof buf, "below 5 km/h");
            break;
        case LimitStatus::above_range:
            std::snprintf(buf, sizeof buf, "above 150 km/h");
            break;
        default:
            std::snprintf(buf, sizeof buf, "(failed)");
    }
    return buf;
}

std::vector<SweepPoint> rcl_curve(const std::string& spec, const VehicleParams& params,
                                  const ModelFeatures& f) {
    RideRunConfig config;
    config.params = params;
    config.features = f;
    return run_sweep(HostRoad::from_spec(parse_road_spec(spec)), config, sweep_speeds(5.0, 150.0, 5.0));
}

PlotSeries curve_series(const std::string& title, const std::vector<SweepPoint>& points) {
    PlotSeries s{title, {}, {}, "linespoints"};
    for (const auto& p : points) {
        s.x.push_back(p.speed_kmh);
        s.y.push_back(p.peak_rcl_db);
    }
    return s;
}

PlotSpec plot(const std::string& title, const std::string& x_label, const std::string& y_label,
              std::vector<PlotSeries> series, bool comfort_line) {
    PlotSpec p;
    p.title = title;
    p.x_label = x_label;
    p.y_label = y_label;
    p.series = std::move(series);
    if (comfort_line) {
        p.horizontal_lines = {kComfortLimitDb};
        p.horizontal_label = "comfort limit 113 dB";
    }
    return p;
}

std::string fmt(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

void make_dir(const std::string& path) {
    if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST)
        throw InputError("cannot create directory '" + path + "'");
}

const char* kBump = "half-sine:height=0.2,length=1";
const char* kTrap = "trapezoid:height=0.1,length=0.3";
const char* kSine10 = "half-sine:height=0.1,length=1";
const char* kSine05 = "half-sine:height=0.05,length=1";

}  // namespace

int paper_command(const std::vector<std::string>& args) {
    const std::vector<OptionSpec> table = {
        {"out-dir", true, false, "DIR", "where paper.md and paper/*.png go (default docs)"},
        {"no-plots", false, false, "", "write paper.md without drawing the figures"},
        {"help", false, false, "", "show this help"},
    };
    const ParsedOptions options = parse_options("paper", table, args);
    if (options.has("help")) {
        std::printf(
            "usage: halftruck paper [options]\n\nRuns the paper's cases; writes our figures beside "
            "its.\n\n%s",
            options_help(table).c_str());
        return 0;
    }
    const std::string dir = options.value("out-dir").value_or("docs");
    const bool plots = !options.has("no-plots");
    make_dir(dir);
    if (plots) make_dir(dir + "/paper");
    const VehicleParams paper = paper_truck();
    const VehicleParams damped = damped_example_truck();
    const ModelFeatures nl = ModelFeatures::nonlinear();
    const ModelFeatures lin = ModelFeatures::linear();

    const Trace bump_nl = trace(kBump, paper, nl, 30.0);
    const Trace bump_lin = trace(kBump, paper, lin, 30.0);
    const Trace bump_nl_d = trace(kBump, damped, nl, 30.0);
    const Trace bump_lin_d = trace(kBump, damped, lin, 30.0);
    const Trace fig5 = trace("trapezoid:height=0.25,length=2.25", paper, nl, 15.0);
    const Trace fig6 = trace("half-sine:height=0.5,length=6", paper, nl, 80.0);
    const Trace fig5_d = trace("trapezoid:height=0.25,length=2.25", damped, nl, 15.0);
    const Trace fig6_d = trace("half-sine:height=0.5,length=6", damped, nl, 80.0);
    const LinearModes modes = linear_modes(paper);
    const LinearModes modes_d = linear_modes(damped);

    OutputFile md(dir + "/paper.md");
    md.print("# Our figures beside the paper's\n\n");
    md.print(
        "Generated by `build/host/bin/halftruck paper` (do not edit by hand). Every run: RK4 at 1 ms, "
        "running RMS over 1 s, A_ref = 1e-6 m/s^2, obstacle start 1 m ahead of the front axle, run until "
        "the rear axle has left the obstacle plus 3 s (spec sections 8 to 11). *Paper truck*: the paper's "
        "Table 2; *damped truck*: our damped example truck (c_f = 15000, c_r = 25000 N s/m).\n\n");
    md.print(
        "| case (spec section 12) | paper | ours, paper truck | ours, damped truck | what ours rests on |\n");
    md.print("|---|---|---|---|---|\n");
    md.print(
        "| half-sine 0.2 m x 1 m, 30 km/h, peak body displacement, nonlinear / linear | 0.066 / 0.082 m | %s "
        "/ %s m "
        "| %s / %s m | Table 2 data; the wheels leave the road (nonlinear: %.2f s), the bump stops strike "
        "(%.2f s) |\n",
        fmt("%.3f", bump_nl.peak_z_m).c_str(), fmt("%.3f", bump_lin.peak_z_m).c_str(),
        fmt("%.3f", bump_nl_d.peak_z_m).c_str(), fmt("%.3f", bump_lin_d.peak_z_m).c_str(), bump_nl.liftoff_s,
        bump_nl.bump_s);
    md.print(
        "| same road, peak body acceleration, nonlinear / linear | 1.7 / 2.3 m/s^2 | %s / %s m/s^2 | %s / %s "
        "m/s^2 | bump-stop clearance 0.08 m and stiffness 10 k (assumed); CG comfort point |\n",
        fmt("%.1f", bump_nl.peak_acc_mps2).c_str(), fmt("%.1f", bump_lin.peak_acc_mps2).c_str(),
        fmt("%.1f", bump_nl_d.peak_acc_mps2).c_str(), fmt("%.1f", bump_lin_d.peak_acc_mps2).c_str());
    md.print(
        "| comfort speed limit, trapezoid 0.1 m x 0.3 m, nonlinear | 84 km/h | %s | %s | 1 s running RMS, "
        "A_ref 1e-6 m/s^2 (assumed), ramp = L/3 (assumed) |\n",
        limit_text(kTrap, paper, nl).c_str(), limit_text(kTrap, damped, nl).c_str());
    md.print(
        "| comfort speed limit, half-sine 0.1 m x 1 m, nonlinear | 93 (Fig. 9) / 100 (Fig. 10) km/h | %s | "
        "%s "
        "| as above |\n",
        limit_text(kSine10, paper, nl).c_str(), limit_text(kSine10, damped, nl).c_str());
    md.print("| comfort speed limit, half-sine 0.05 m x 1 m, nonlinear | 107 km/h | %s | %s | as above |\n",
             limit_text(kSine05, paper, nl).c_str(), limit_text(kSine05, damped, nl).c_str());
    md.print("| comfort speed limit, half-sine 0.1 m x 1 m, linear | 75 km/h | %s | %s | as above |\n",
             limit_text(kSine10, paper, lin).c_str(), limit_text(kSine10, damped, lin).c_str());
    md.print(
        "| trapezoid 0.25 m x 2.25 m, 15 km/h, peak acceleration (another truck's data) | 12.3 m/s^2 | %s "
        "m/s^2 | %s m/s^2 | our Table 2 truck: the paper's truck for this case is not given |\n",
        fmt("%.1f", fig5.peak_acc_mps2).c_str(), fmt("%.1f", fig5_d.peak_acc_mps2).c_str());
    md.print(
        "| half-sine 0.5 m x 6 m, 80 km/h, peak acceleration (same) | 12.6 m/s^2 | %s m/s^2 | %s m/s^2 | as "
        "above |\n\n",
        fmt("%.1f", fig6.peak_acc_mps2).c_str(), fmt("%.1f", fig6_d.peak_acc_mps2).c_str());

    md.print("## Why ours differ: the physics\n\n");
    md.print(
        "**The truck rings.** The linear model's undamped modes (from its mass and stiffness matrices) are "
        "%.2f Hz (bounce), %.2f Hz (pitch), %.1f and %.1f Hz (axle hop); with the paper's damping the body "
        "modes are damped at %.1f %% and %.1f %% of critical (the damped truck: %.0f %% and %.0f %%). A bump "
        "sets the body ringing for many seconds, and a 1 s running RMS stays high the whole time.\n\n",
        modes.frequency_hz[0], modes.frequency_hz[1], modes.frequency_hz[2], modes.frequency_hz[3],
        100.0 * modes.damping_ratio[0], 100.0 * modes.damping_ratio[1], 100.0 * modes_d.damping_ratio[0],
        100.0 * modes_d.damping_ratio[1]);
    const double w = 2.0 * M_PI * modes.frequency_hz[0];
    md.print(
        "**The paper's displacement and acceleration cannot both hold.** A body swinging 0.082 m at its "
        "%.2f Hz bounce mode accelerates by (2 pi f)^2 z = %.1f m/s^2, not 2.3; 2.3 m/s^2 at that frequency "
        "means a swing of %.3f m. Our linear run gives %.3f m and %.1f m/s^2, consistent with each "
        "other.\n\n",
        modes.frequency_hz[0], w * w * 0.082, 2.3 / (w * w), bump_lin.peak_z_m, bump_lin.peak_acc_mps2);
    md.print(
        "**A 0.2 m bump throws the wheels.** The static tire deflections are 10.2 mm (front) and 17.6 mm "
        "(rear): a 0.2 m bump crossed in %.2f s at 30 km/h lifts each wheel far more than that, so in the "
        "nonlinear model both wheels leave the road (%.2f s without contact in all) and the suspensions "
        "strike their bump stops (%.2f s). The body's acceleration is dominated by those impacts, which a "
        "linear model without bump stops cannot show.\n\n",
        1.0 / (30.0 / 3.6), bump_nl.liftoff_s, bump_nl.bump_s);
    int below = 0, cases = 0;
    for (const char* spec : {kTrap, kSine10, kSine05})
        for (const VehicleParams* truck : {&paper, &damped}) {
            ++cases;
            below += limit_of(spec, *truck, nl).status == LimitStatus::below_range;
        }
    md.print(
        "**The comfort limits collapse.** 113 dB is an RMS of %.3f m/s^2. Of the paper's three obstacles "
        "run with the nonlinear model on the paper truck and on the damped truck, %d of %d cases already "
        "exceed it at 5 km/h: a bump of a few centimetres over a metre jolts the axles, and the body rings "
        "long enough that its 1 s RMS stays above the limit. The paper's limits of 75 to 107 km/h need a "
        "far better damped truck, or a different RMS (window, weighting or reference) than the one it "
        "states; it gives neither. On a gentle hump the limit is meaningful: 0.06 m x 10 m gives %s (paper "
        "truck) and %s (damped truck).\n\n",
        std::sqrt(mean_square_at_db(kComfortLimitDb)), below, cases,
        limit_text("half-sine:height=0.06,length=10", paper, nl).c_str(),
        limit_text("half-sine:height=0.06,length=10", damped, nl).c_str());

    md.print("## Which feature does what (ablation, half-sine 0.2 m x 1 m at 30 km/h, paper truck)\n\n");
    md.print(
        "| model | peak displacement, m | peak acceleration, m/s^2 | peak RCL, dB | time off the road, s | "
        "bump stop, s |\n|---|---|---|---|---|---|\n");
    double max_pitch = 0.0;
    const auto row = [&](const std::string& name, const ModelFeatures& f) {
        const Trace t = trace(kBump, paper, f, 30.0);
        max_pitch = std::max(max_pitch, t.peak_theta_rad);
        md.print("| %s | %.3f | %.1f | %.1f | %.3f | %.3f |\n", name.c_str(), t.peak_z_m, t.peak_acc_mps2,
                 t.peak_rcl_db, t.liftoff_s, t.bump_s);
    };
    row("linear", lin);
    for (const auto& f : kFeatureNames) {
        ModelFeatures one = lin;
        one.*(f.member) = true;
        row(std::string("linear + ") + f.name, one);
    }
    for (const auto& f : kFeatureNames) {
        ModelFeatures all_but = nl;
        all_but.*(f.member) = false;
        row(std::string("nonlinear - ") + f.name, all_but);
    }
    row("nonlinear", nl);
    md.print(
        "\nThe unilateral tire and the bump stop make most of the difference: once a wheel is in the air "
        "its tire force is zero instead of pulling the axle back, and the axle returns onto a stiff bump "
        "stop. The spring's and damper's non-linearity and the large-angle kinematics change the peaks by "
        "comparatively little at these amplitudes (the largest pitch in these runs is %.3f rad, where "
        "sin and the angle differ by %.1f %%).\n\n",
        max_pitch, 100.0 * (1.0 - std::sin(max_pitch) / max_pitch));

    if (plots) {
        write_plot(
            plot("Body displacement, half-sine 0.2 m x 1 m at 30 km/h (paper truck; cf. paper Fig. 7)",
                 "t, s", "z, m",
                 {{"nonlinear", bump_nl.t_s, bump_nl.z_m}, {"linear", bump_lin.t_s, bump_lin.z_m}}, false),
            dir + "/paper/fig7_displacement.png");
        write_plot(
            plot("Body acceleration, half-sine 0.2 m x 1 m at 30 km/h (paper truck; cf. paper Fig. 8)",
                 "t, s", "acceleration, m/s^2",
                 {{"nonlinear", bump_nl.t_s, bump_nl.acc_mps2}, {"linear", bump_lin.t_s, bump_lin.acc_mps2}},
                 false),
            dir + "/paper/fig8_acceleration.png");
        for (const auto& truck :
             {std::make_pair(std::string("paper"), paper), std::make_pair(std::string("damped"), damped)}) {
            write_plot(plot("Peak RCL against speed, nonlinear, " + truck.first + " truck (cf. paper Fig. 9)",
                            "speed, km/h", "peak RCL, dB",
                            {curve_series("trapezoid 0.1 m x 0.3 m", rcl_curve(kTrap, truck.second, nl)),
                             curve_series("half-sine 0.1 m x 1 m", rcl_curve(kSine10, truck.second, nl)),
                             curve_series("half-sine 0.05 m x 1 m", rcl_curve(kSine05, truck.second, nl))},
                            true),
                       dir + "/paper/fig9_rcl_speed_" + truck.first + ".png");
            write_plot(plot("Peak RCL against speed, half-sine 0.1 m x 1 m, " + truck.first +
                                " truck (cf. paper Fig. 10)",
                            "speed, km/h", "peak RCL, dB",
                            {curve_series("nonlinear", rcl_curve(kSine10, truck.second, nl)),
                             curve_series("linear", rcl_curve(kSine10, truck.second, lin))},
                            true),
                       dir + "/paper/fig10_linear_nonlinear_" + truck.first + ".png");
        }
        md.print("## Figures\n\n");
        md.print("![Fig. 7](paper/fig7_displacement.png)\n\n![Fig. 8](paper/fig8_acceleration.png)\n\n");
        md.print("![Fig. 9, paper truck](paper/fig9_rcl_speed_paper.png)\n\n");
        md.print("![Fig. 9, damped truck](paper/fig9_rcl_speed_damped.png)\n\n");
        md.print("![Fig. 10, paper truck](paper/fig10_linear_nonlinear_paper.png)\n\n");
        md.print("![Fig. 10, damped truck](paper/fig10_linear_nonlinear_damped.png)\n");
    }
    md.close();
    const std::string shown = text::printable_line(dir);
    std::printf("wrote %s/paper.md%s\n", shown.c_str(),
                plots ? (" and " + shown + "/paper/*.png").c_str() : "");
    return 0;
}

}  // namespace halftruck::host
