// libFuzzer target: any bytes as a candump -l log. The reader must either return
// a drive or throw InputError; a log it accepts must write back (candump_line)
// to a log that reads as the same frames at the same times, and, when short,
// replay through the comfort monitor and its J1939 node without a crash,
// undefined behaviour or a tick over its budget, sending one frame a 100 ms.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "cli/input_error.hpp"
#include "replay/candump_log.hpp"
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

bool same(const halftruck::CanFrame& a, const halftruck::CanFrame& b) {
    return a.id == b.id && a.extended == b.extended && a.dlc == b.dlc &&
           std::memcmp(a.data, b.data, a.dlc) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace halftruck::host;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const Drive drive = parse_candump(text, "fuzz.log");
        if (drive.speed_frames == 0 || drive.can_lines == 0) std::abort();  // the reader promised both
        std::string back;
        for (const BusFrame& b : drive.bus)
            back += candump_line(drive.bus_start_us + b.time_us, "can0", b.frame);
        if (!drive.bus.empty()) {
            const Drive again = parse_candump(back, "back.log");
            if (again.bus.size() != drive.bus.size()) std::abort();
            for (std::size_t i = 0; i < drive.bus.size(); ++i)
                if (again.bus[i].time_us + again.bus_start_us != drive.bus[i].time_us + drive.bus_start_us ||
                    !same(again.bus[i].frame, drive.bus[i].frame))
                    std::abort();
        }
        if (drive.bus_end_us > 500000) return 0;
        ReplayConfig config;
        config.params = halftruck::damped_example_truck();
        config.calibration.has_load_sensor = drive.has_loads;
        config.calibration.budget_steps_per_tick = 10;
        const ReplaySummary s = run_replay(tiny_route(), drive, config, {});
        if (s.max_steps_per_tick > config.calibration.budget_steps_per_tick) std::abort();
        if (s.sent_frames.size() != drive.bus_end_us / 100000 + 1) std::abort();
    } catch (const InputError&) {
    }
    return 0;
}
