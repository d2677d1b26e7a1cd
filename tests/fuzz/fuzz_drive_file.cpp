// libFuzzer target: any bytes as a DRIVE.csv. The reader must either return a
// drive or throw InputError; a drive it accepts (NaN, infinite, negative,
// jumping speeds included: they are fault injection) must replay through the
// comfort monitor without a crash or undefined behaviour. Short drives only, so
// each input stays fast: the monitor sees every value the reader lets through.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli/input_error.hpp"
#include "replay/drive_file.hpp"
#include "replay/replay_run.hpp"
#include "road/route_table.hpp"

namespace {

const halftruck::host::RouteTable& tiny_route() {
    static const halftruck::host::RouteTable route = [] {
        halftruck::host::RoadProfile p;
        for (int i = 0; i <= 400; ++i) {
            p.distance_m.push_back(0.05 * i);
            p.elevation_m.push_back(i > 100 && i < 140 ? 0.02 : 0.0);  // a 2 cm plateau at 5 m
        }
        return halftruck::host::RouteTable::from_profile(p, "tiny");
    }();
    return route;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const halftruck::host::Drive drive = halftruck::host::parse_drive(text, "fuzz.csv");
        if (drive.frames.empty()) std::abort();  // the reader promised at least one row
        if (drive.frames.back().time_s - drive.frames.front().time_s > 0.5) return 0;
        halftruck::host::ReplayConfig config;
        config.params = halftruck::damped_example_truck();
        config.calibration.has_accelerometer = drive.has_acc_column;
        config.calibration.budget_steps_per_tick = 10;
        const auto summary = halftruck::host::run_replay(tiny_route(), drive, config, {});
        if (summary.max_steps_per_tick > config.calibration.budget_steps_per_tick) std::abort();
    } catch (const halftruck::host::InputError&) {
    }
    return 0;
}
