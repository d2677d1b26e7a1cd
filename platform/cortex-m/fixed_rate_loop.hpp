// The controller's task as a fixed-rate loop, in the style of the generated
// code of Simulink Embedded Coder: app.initialize() once, then app.step() once
// per tick. A step that has not returned when the next tick arrives has overrun
// its deadline: the loop counts it, latches a flag, and, as a rate-monotonic
// executive does, skips the ticks that passed during it (no step is started
// late); the next step starts at the next tick.
//
// Clock is the tick source: static ticks() (a 64-bit tick count),
// now_us() (microseconds, for the worst step time) and wait_for_tick(t)
// (returns once ticks() has reached t). On the Cortex-M targets it is
// SysTickClock (systick.hpp). Nothing here knows the core or the host.
#pragma once

#include <cstdint>

namespace halftruck::platform {

template <typename App, typename Clock>
class FixedRateLoop {
public:
    explicit FixedRateLoop(App& app) : app_(app) {}

    // Runs `steps` steps, one per tick; initializes the app on the first call.
    void run(std::uint32_t steps) {
        if (!initialized_) {
            app_.initialize();
            initialized_ = true;
            next_ = Clock::ticks() + 1;
        }
        for (std::uint32_t i = 0; i < steps; ++i) {
            Clock::wait_for_tick(next_);
            const std::uint64_t release = next_;
            const std::uint64_t start_us = Clock::now_us();
            app_.step();
            const std::uint64_t took_us = Clock::now_us() - start_us;
            const std::uint64_t now = Clock::ticks();
            ++steps_;
            worst_step_us_ = took_us > worst_step_us_ ? took_us : worst_step_us_;
            if (now != release) {  // the next tick came before the step returned
                ++overruns_;
                overrun_ = true;
                skipped_ticks_ += static_cast<std::uint32_t>(now - release);
                next_ = now + 1;
            } else {
                next_ = release + 1;
            }
        }
    }

    std::uint32_t steps() const { return steps_; }
    // Latched: true once any step has overrun, until clear_overrun().
    bool overrun() const { return overrun_; }
    void clear_overrun() { overrun_ = false; }
    std::uint32_t overruns() const { return overruns_; }
    // Ticks at which no step started because the step before was still running.
    std::uint32_t skipped_ticks() const { return skipped_ticks_; }
    std::uint64_t worst_step_us() const { return worst_step_us_; }

private:
    App& app_;
    bool initialized_ = false;
    bool overrun_ = false;
    std::uint64_t next_ = 0;
    std::uint32_t steps_ = 0;
    std::uint32_t overruns_ = 0;
    std::uint32_t skipped_ticks_ = 0;
    std::uint64_t worst_step_us_ = 0;
};

}  // namespace halftruck::platform
