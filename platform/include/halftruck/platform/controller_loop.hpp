// The monitor's task at a fixed rate, as the ECU runs it (Simulink-style
// model_initialize() / model_step()): initialize() once, then step() once per
// tick: wait for the tick, read the inputs, step the monitor, drive the warning,
// publish the outputs, and flag an overrun when the step ended at or after the
// next tick's due time (that tick and any other passed are skipped). Same code
// on the host (replay) and the ECU. With a vehicle bus (Bus = j1939::Node,
// j1939_node.hpp, attached by attach_bus) the speed and the load come from the
// bus's frames each tick, and the monitor's own message goes out on it; an
// image without one (Bus = NoBus) carries none of its code.
#pragma once

#include <cstdint>

#include "halftruck/monitor/comfort_monitor.hpp"
#include "halftruck/platform/controller_platform.hpp"

namespace halftruck {

// No vehicle bus: the inputs are read_inputs()' alone, and nothing is compiled in.
struct NoBus {
    void receive(ControllerPlatform&, std::uint64_t, MonitorInputs&) {}
    void transmit(ControllerPlatform&, const MonitorOutputs&, std::uint64_t) {}
};

template <typename Monitor, typename Bus = NoBus>
class ControllerLoop {
public:
    ControllerLoop(ControllerPlatform& platform, Monitor& monitor) : platform_(platform), monitor_(monitor) {}

    // Everything kept by address (route, calibration) must outlive the loop.
    MonitorSetup initialize(const VehicleParams& params, const ModelFeatures& features,
                            const CompactRoute& route, const MonitorCalibration& cal) {
        const MonitorSetup setup = monitor_.initialize(params, features, route, cal);
        platform_.log_line(setup.ok() ? "comfort monitor ready" : describe(setup.status));
        double period = cal.tick_period_s * 1e6 + 0.5;
        if (!(period >= 1.0) || period > 1e9) period = 1000.0;  // refused above anyway
        period_us_ = static_cast<std::uint64_t>(period);
        next_due_us_ = platform_.now_us();
        overruns_ = 0;
        clock_resets_ = 0;
        overrun_ = false;
        ready_ = setup.ok();
        return setup;
    }

    // The calibration is kept by address: a temporary would dangle.
    MonitorSetup initialize(const VehicleParams&, const ModelFeatures&, const CompactRoute&,
                            const MonitorCalibration&&) = delete;

    // The vehicle bus: the node (caller-owned, reset by the caller) reads the
    // platform's frames into the inputs before each step and sends the
    // monitor's message after it. Without one the inputs are read_inputs()' alone.
    void attach_bus(Bus& bus) { bus_ = &bus; }

    // One tick. False when the platform has no more inputs or the monitor is not ready.
    bool step() {
        if (!ready_) return false;
        follow_clock(platform_.now_us());
        platform_.wait_until_us(next_due_us_);
        MonitorInputs in;
        if (!platform_.read_inputs(in)) return false;
        in.time_us = platform_.now_us();
        if (bus_ != nullptr) bus_->receive(platform_, in.time_us, in);
        const MonitorOutputs& out = monitor_.step(in);
        platform_.set_warning(out.warning, out.warning_reason);
        platform_.publish(out);
        if (bus_ != nullptr) bus_->transmit(platform_, out, in.time_us);
        next_due_us_ += period_us_;
        const std::uint64_t now = platform_.now_us();
        overrun_ = now >= next_due_us_;
        if (overrun_) {
            if (overruns_ == 0) platform_.log_line("overrun: a step ended after the next tick was due");
            ++overruns_;
            // The ticks whose time has come are skipped, as the ECU's fixed-rate
            // loop does: no burst of catch-up ticks, the next on the tick grid
            // after now, so that no two ticks ever run at the same time.
            next_due_us_ += period_us_ * ((now - next_due_us_) / period_us_ + 1);
        }
        follow_clock(now);
        return true;
    }

    bool overrun() const { return overrun_; }  // the last step missed its deadline
    std::uint64_t overruns() const { return overruns_; }
    std::uint64_t period_us() const { return period_us_; }
    // Times the clock was found behind the schedule: gone backwards (its source reset).
    std::uint64_t clock_resets() const { return clock_resets_; }

private:
    // The next tick is due at most a period after the last reading of the
    // clock; a clock further behind went backwards (its source reset), and
    // waiting for the old schedule would take as long as the clock had run
    // before: the schedule starts again from now. (The monitor reports the
    // tick: clock_jump.) A clock that leaps forward is an overrun: the ticks
    // it passed are skipped.
    void follow_clock(std::uint64_t now) {
        if (now + period_us_ >= next_due_us_) return;
        if (clock_resets_ == 0)
            platform_.log_line("clock went backwards: the tick schedule starts again from now");
        ++clock_resets_;
        next_due_us_ = now + period_us_;
    }

    ControllerPlatform& platform_;
    Monitor& monitor_;
    Bus* bus_ = nullptr;
    std::uint64_t period_us_ = 1000;
    std::uint64_t next_due_us_ = 0;
    std::uint64_t overruns_ = 0;
    std::uint64_t clock_resets_ = 0;
    bool overrun_ = false;
    bool ready_ = false;
};

}  // namespace halftruck
