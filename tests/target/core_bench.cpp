// Instructions per model step and per comfort-run step of the core on the
// emulated ECU (Cortex-M4F or Cortex-M3), and the stack's high-water mark. Run
// under QEMU with -icount shift=0, where virtual time advances one nanosecond
// per instruction: SysTick counts that time, and a loop of known length
// calibrates ticks to instructions. Prints figures only.
#include <cstdint>

#include "golden_vectors.hpp"
#include "halftruck/comfort/comfort_run.hpp"
#include "halftruck/comfort/whole_body_vibration.hpp"
#include "monitor_app.hpp"
#include "semihosting.hpp"
#include "stack_paint.hpp"
#include "target_config.hpp"
#include "target_text.hpp"

namespace {

using halftruck::platform::semihost_write;
using halftruck::selftest::Line;

volatile std::uint32_t& syst_csr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
volatile std::uint32_t& syst_rvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);
volatile std::uint32_t& syst_cvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);

void systick_start() {
    syst_rvr = 0x00FFFFFFu;
    syst_cvr = 0;
    syst_csr = 5;  // enabled, processor clock, no interrupt
}

// SysTick counts down from 2^24 - 1; a measured stretch must stay below one wrap.
std::uint32_t ticks_since(std::uint32_t start) {
    return (start - syst_cvr) & 0x00FFFFFFu;
}

// Ticks per instruction: a loop of exactly two instructions per turn (subs, bne).
double instructions_per_tick() {
    const std::uint32_t turns = 500000;
    const std::uint32_t t0 = syst_cvr;
    std::uint32_t r = turns;
    __asm__ volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(r)::"cc");
    return 2.0 * turns / ticks_since(t0);
}

using halftruck::selftest::TargetScalar;
halftruck::RideSimulation<TargetScalar> g_sim;
// A recorded profile as an ECU holds one: 100 m at 5 cm, a few centimetres of unevenness.
double g_distance_m[2001];
halftruck::Quantities<TargetScalar>::length g_elevation_m[2001];
halftruck::ComfortRun<TargetScalar, 1000> g_run;
// ISO 2631-1's Wk weighting and its measures (aw, MTVV's 1 s running RMS, VDV,
// the peak) fed every step, as a run measuring ISO 2631-1 feeds them.
halftruck::WholeBodyVibration<TargetScalar, 1000> g_iso;
// The firmware's route on a 2 % grade (10 counts a sample): a window on a grade
// takes its run-up's line out in every lookup.
std::int16_t g_graded_counts[halftruck::selftest::kRouteSamples];

// The steps measured, each compiled on its own (noinline), so that its code,
// and so its count, does not depend on what main() around it looks like.
[[gnu::noinline]] void model_step() {
    g_sim.step();
}
[[gnu::noinline]] void scored_step() {
    g_run.advance(1);
}
[[gnu::noinline]] void weighted_step() {
    g_sim.step();
    g_iso.push(g_sim.current().comfort_acc_mps2);
}

template <typename Step>
double instructions_per_step(Step&& step, double per_tick) {
    double ticks = 0.0;
    const int chunks = 10, per_chunk = 500;
    for (int c = 0; c < chunks; ++c) {
        const std::uint32_t t0 = syst_cvr;
        for (int i = 0; i < per_chunk; ++i) step();
        ticks += ticks_since(t0);
    }
    return ticks * per_tick / (chunks * per_chunk);
}

}  // namespace

double model_step_cost(const halftruck::ModelFeatures& features,
                       const halftruck::RoadSource<TargetScalar>& road, double per_tick,
                       double start_m = 0.0) {
    g_sim.initialize(halftruck::damped_example_truck(), features, road, 30.0 / 3.6, 0.001, start_m);
    return instructions_per_step(model_step, per_tick);
}

void report(const char* what, double instructions) {
    semihost_write(Line().text(what).decimal(instructions, 0).text("\n").c_str());
}

// A figure for scripts/lib/ecu_json.py: "figure <dotted.key> <value>".
void figure(const char* key, double value) {
    semihost_write(Line().text("figure ").text(key).text(" ").decimal(value, 0).text("\n").c_str());
}

int main() {
    using namespace halftruck;
    systick_start();
    const double per_tick = instructions_per_tick();
    const auto hump = RoadSource<TargetScalar>::half_sine(selftest::target_length(0.06), 10.0, 1.0);
    const auto flat = RoadSource<TargetScalar>::flat();
    for (int i = 0; i <= 2000; ++i) {
        g_distance_m[i] = 0.05 * i;
        g_elevation_m[i] =
            selftest::target_length(0.01 * ((i * 37) % 17) / 17.0);  // no libm: a sawtooth-like pattern
    }
    const auto profile = RoadSource<TargetScalar>::profile({g_distance_m, 2001}, {g_elevation_m, 2001});
    semihost_write(Line()
                       .text(selftest::kTargetCpuName)
                       .text(", ")
                       .text(selftest::kTargetScalarName)
                       .text(" core, damped truck at 30 km/h, instructions per step\n")
                       .c_str());
    const double hump_step = model_step_cost(ModelFeatures::nonlinear(), hump, per_tick);
    report("model step, nonlinear, over a 0.06 m x 10 m hump:  ", hump_step);
    // The bar for the weighting: at most 15 % on a step.
    g_sim.initialize(damped_example_truck(), ModelFeatures::nonlinear(), hump, 30.0 / 3.6, 0.001, 0.0);
    g_iso.initialize(kWeightingWk, 0.001, 1000);
    const double weighted = instructions_per_step(weighted_step, per_tick);
    report("the same with ISO 2631-1's Wk and its measures:    ", weighted);
    report("model step, nonlinear, 100 m recorded profile:     ",
           model_step_cost(ModelFeatures::nonlinear(), profile, per_tick));
    const double flat_step = model_step_cost(ModelFeatures::nonlinear(), flat, per_tick);
    report("model step, nonlinear, flat road:                  ", flat_step);
    // The firmware's route, in flash (golden_vectors.hpp), whole, as the monitor
    // holds it: the truck from 35 m, over the hump (40 to 50 m) and beyond.
    const CompactRoute route = selftest::monitor_route(selftest::kMonitorRouteCounts);
    const auto whole = RoadSource<TargetScalar>::route(&route, Position<TargetScalar>(route.begin_m),
                                                       Position<TargetScalar>(route.end_m()));
    const double route_step = model_step_cost(ModelFeatures::nonlinear(), whole, per_tick, 35.0);
    report("model step, nonlinear, 100 m route in flash:       ", route_step);
    for (std::size_t i = 0; i < selftest::kRouteSamples; ++i)
        g_graded_counts[i] =
            static_cast<std::int16_t>(selftest::kMonitorRouteCounts[i] + 10 * static_cast<int>(i) - 10000);
    const CompactRoute graded = selftest::monitor_route(g_graded_counts);
    const auto graded_whole = RoadSource<TargetScalar>::route(&graded, Position<TargetScalar>(graded.begin_m),
                                                              Position<TargetScalar>(graded.end_m()));
    const double graded_step = model_step_cost(ModelFeatures::nonlinear(), graded_whole, per_tick, 35.0);
    report("model step, nonlinear, the route on a 2 % grade:   ", graded_step);
    // The figures above are for the spec's truck: struts mounted at the CG's
    // height and the comfort point at the CG, whose products the model leaves
    // out (exactly zero). A truck with both pays for them:
    VehicleParams offsets = damped_example_truck();
    offsets.front_mount_z_m = -0.3;
    offsets.rear_mount_z_m = -0.3;
    offsets.comfort_point_x_m = 2.0;
    offsets.comfort_point_z_m = 0.5;
    g_sim.initialize(offsets, ModelFeatures::nonlinear(), flat, 30.0 / 3.6, 0.001, 0.0);
    report("model step, nonlinear, flat road, offsets from CG: ",
           instructions_per_step(model_step, per_tick));
    ModelFeatures small_angle = ModelFeatures::nonlinear();
    small_angle.large_angle = false;
    report("model step, nonlinear but small angle, flat road:  ",
           model_step_cost(small_angle, flat, per_tick));
    report("model step, linear, flat road:                     ",
           model_step_cost(ModelFeatures::linear(), flat, per_tick));
    g_run.start(damped_example_truck(), ModelFeatures::nonlinear(), hump, 30.0, ComfortRunConfig{});
    report("scored step (model + running RMS), hump:           ",
           instructions_per_step(scored_step, per_tick));
    figure("step_instructions.flat", flat_step);
    figure("step_instructions.route", route_step);
    figure("step_instructions.route_graded", graded_step);
    semihost_write(
        Line().text("(calibration: ").decimal(per_tick, 2).text(" instructions per SysTick tick)\n").c_str());
    semihost_write(Line()
                       .text("stack: ")
                       .integer(static_cast<std::int64_t>(platform::stack_used_bytes()))
                       .text(" bytes used at most, of ")
                       .integer(static_cast<std::int64_t>(platform::stack_size_bytes()))
                       .text("\n")
                       .c_str());
    return 0;
}
