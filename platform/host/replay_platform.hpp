// The host's implementation of the controller platform for replaying a
// recorded drive: time is the replay's own (it jumps to each tick's deadline,
// so the loop runs as fast as the host can), inputs are the drive's rows held
// from one row to the next (zero-order hold, as a bus signal: each row is one
// frame and advances the frame counter), and the warning and every tick's
// outputs go to the harness. Late ticks can be injected. Or, for a recorded CAN
// log, the inputs are its frames, each handed over (receive_frame) once the clock
// has reached its time, for the loop's J1939 node to decode; the frames the node
// sends are kept with their time.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "halftruck/platform/can/can_frame.hpp"
#include "halftruck/platform/controller_platform.hpp"

namespace halftruck::host {

// One row of a drive: one bus frame.
struct DriveFrame {
    double time_s = 0.0;
    double speed_kmh = 0.0;   // as recorded: NaN, infinities and negatives reach the monitor
    bool speed_valid = true;  // the frame's validity (a J1939 speed 'not available'): speed_invalid
    bool has_acc = false;     // an empty acc cell: no reading (not valid)
    double acc_mps2 = 0.0;
};

// One frame of a recorded CAN log (or one sent): its time in microseconds.
struct BusFrame {
    std::uint64_t time_us = 0;
    CanFrame frame;
};

// Final, and its base's destructor is protected: it cannot be deleted through a
// pointer to its base, which is what the check guards against.
// NOLINTNEXTLINE(cppcoreguidelines-virtual-class-destructor)
class ReplayPlatform final : public ControllerPlatform {
public:
    using Publish = std::function<void(const MonitorOutputs&)>;
    using Log = std::function<void(const std::string&)>;

    // The clock reads 0 at the first frame's time. frames must not be empty.
    ReplayPlatform(const std::vector<DriveFrame>& frames, Publish publish, Log log);
    // From a CAN log: its frames' times relative to its first line (0), not
    // decreasing. The replay ends after end_us.
    ReplayPlatform(const std::vector<BusFrame>& bus, std::uint64_t end_us, Publish publish, Log log);

    // The tick due at or after at_s (drive time) comes delay_s late.
    void add_late_tick(double at_s, double delay_s);

    std::uint64_t now_us() override { return clock_us_; }
    void wait_until_us(std::uint64_t deadline_us) override;
    bool read_inputs(MonitorInputs& in) override;
    void set_warning(bool on, WarningReason reason) override;
    void publish(const MonitorOutputs& out) override { publish_(out); }
    void log_line(const char* text) override { log_(text); }
    bool receive_frame(CanFrame& frame) override;
    bool send_frame(const CanFrame& frame) override;

    // The frames sent, with the platform's time (microseconds since the first frame or row).
    const std::vector<BusFrame>& sent() const { return sent_; }

    bool warning() const { return warning_; }
    WarningReason warning_reason() const { return reason_; }
    // Drive time of a platform time.
    double drive_time_s(std::uint64_t t_us) const { return start_s_ + static_cast<double>(t_us) * 1e-6; }
    double duration_s() const { return last_s_ - start_s_; }

private:
    struct LateTick {
        std::uint64_t at_us;
        std::uint64_t delay_us;
        bool done;
    };

    static const std::vector<DriveFrame> kNoRows;
    static const std::vector<BusFrame> kNoFrames;
    const std::vector<DriveFrame>& frames_;
    const std::vector<BusFrame>& bus_;
    std::size_t next_bus_ = 0;
    std::vector<BusFrame> sent_;
    double last_s_ = 0.0;
    Publish publish_;
    Log log_;
    std::vector<LateTick> late_;
    double start_s_ = 0.0;
    std::uint64_t clock_us_ = 0;
    std::size_t row_ = 0;
    bool warning_ = false;
    WarningReason reason_ = WarningReason::none;
};

}  // namespace halftruck::host
