// The one seam between the comfort monitor's task and the world: the clock,
// the inputs, the vehicle bus (CAN frames in and out), the warning output, and the log. The host's replay
// harness (platform/host/) and the Cortex-M ECU each implement it; ControllerLoop (controller_loop.hpp) is
// written once against it.
//
// Freestanding: no host header, no heap. An abstract class whose destructor is
// protected and not virtual, so no deleting destructor (and no operator delete)
// is ever needed on the ECU; virtual calls need no RTTI.
#pragma once

#include <cstdint>

#include "halftruck/monitor/monitor_signals.hpp"
#include "halftruck/platform/can/can_frame.hpp"

namespace halftruck {

class ControllerPlatform {
public:
    // Microseconds of a monotonic clock (SysTick on the ECU, the replay's own
    // time on the host).
    virtual std::uint64_t now_us() = 0;
    // Returns once the clock has reached deadline_us (the ECU sleeps until its
    // tick; a replay moves its clock there, or later to inject a late tick).
    virtual void wait_until_us(std::uint64_t deadline_us) = 0;
    // This tick's inputs, all but time_us (the loop sets it from now_us()).
    // False when there are no more (the end of a replay; never on the ECU).
    virtual bool read_inputs(MonitorInputs& in) = 0;
    // The vehicle bus, where the monitor has one (ControllerLoop::attach_bus: its
    // J1939 node, j1939_node.hpp, decodes what comes and encodes what goes):
    // the next frame received and not yet taken, in the order received; false
    // when none waits. A platform without a bus keeps these defaults.
    virtual bool receive_frame(CanFrame& frame) {
        (void)frame;
        return false;
    }
    // Hands a frame to the bus to send; false when it could not (no bus, queue full).
    virtual bool send_frame(const CanFrame& frame) {
        (void)frame;
        return false;
    }
    // The driver's warning: a lamp, a CAN signal, a log column.
    virtual void set_warning(bool on, WarningReason reason) = 0;
    // Every tick's outputs (a log row on the host, a diagnostic frame on the ECU).
    virtual void publish(const MonitorOutputs& out) = 0;
    // One line of text, without its newline: set-up results, overruns.
    virtual void log_line(const char* text) = 0;

protected:
    ~ControllerPlatform() = default;
};

}  // namespace halftruck
