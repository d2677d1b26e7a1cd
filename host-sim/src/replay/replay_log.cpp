#include "replay/replay_log.hpp"

#include <cmath>

#include "halftruck/comfort/ride_comfort.hpp"

namespace halftruck::host {

const char* ReplayLogWriter::header() {
    return "t_s,x_m,speed_kmh,limit_ahead_kmh,limit_state,limit_from_m,lookahead_m,predicted_acc_mps2,"
           "predicted_rcl_db,measured_rcl_db,warning,warning_reason,fault,fault_reason,fault_bits,steps,"
           "twin_steps,measured_rms_mps2,metric,predicted_wk_rms_mps2,measured_wk_rms_mps2";
}

ReplayLogWriter::ReplayLogWriter(const std::string& path) : file_(path) {
    file_.print("%s\n", header());
}

namespace {

// Fixed decimals keep the log byte-identical between runs and short; an
// unknown value is an empty cell.
void cell(OutputFile& f, bool known, double v, int decimals) {
    if (known && std::isfinite(v))
        f.print(",%.*f", decimals, v);
    else
        f.print(",");
}

}  // namespace

void ReplayLogWriter::write(const ReplayTick& t) {
    const MonitorOutputs& o = t.out;
    file_.print("%.6f,%.4f,%.3f", t.t_s, o.front_x_m, o.speed_kmh);
    cell(file_, o.limit_known, o.limit_ahead_kmh, 2);
    file_.print(",%s", limit_state_name(o.limit_state));
    cell(file_, o.limit_known, o.limit_from_m, 2);
    file_.print(",%.1f,%.6f", o.lookahead_m, o.predicted_acc_mps2);
    cell(file_, o.metric == ComfortMetric::rcl, o.predicted_rcl_db, 3);
    cell(file_, o.measured_rcl_valid && o.metric == ComfortMetric::rcl, o.measured_rcl_db, 3);
    file_.print(",%d,%s,%d,%s,%u,%u,%u", o.warning ? 1 : 0, warning_reason_name(o.warning_reason),
                o.fault ? 1 : 0, fault_reason_name(o.fault_reason), o.fault_bits, o.steps_this_tick,
                o.twin_steps_this_tick);
    // The measured RMS itself: 0 for an accelerometer of zeros, whose level in
    // dB (-inf) is an empty measured_rcl_db cell as no reading is.
    const double rms = std::isfinite(o.measured_rcl_db)
                           ? kReferenceAccMps2 * std::pow(10.0, o.measured_rcl_db / 20.0)
                           : (o.measured_rcl_db < 0.0 ? 0.0 : std::nan(""));
    const bool iso = o.metric == ComfortMetric::iso2631;
    cell(file_, o.measured_rcl_valid && !iso, rms, 6);
    // ISO 2631-1 (metric iso2631): the twin's and the accelerometer's Wk-weighted 1 s running RMS.
    file_.print(",%s", comfort_metric_name(o.metric));
    cell(file_, iso, o.predicted_wk_rms_mps2, 6);
    cell(file_, iso && o.measured_rcl_valid, o.measured_wk_rms_mps2, 6);
    file_.print("\n");
}

void write_replay_events(OutputFile& f, const std::vector<ReplayEvent>& events) {
    f.print("t_s,x_m,speed_kmh,limit_kmh,limit_from_m,kind,reason\n");
    for (const ReplayEvent& e : events) {
        f.print("%.3f,%.2f,%.2f", e.t_s, e.x_m, e.speed_kmh);
        cell(f, true, e.limit_kmh, 2);
        cell(f, std::isfinite(e.limit_kmh), e.limit_from_m, 2);
        f.print(",%s,%s\n", e.kind.c_str(), e.reason.c_str());
    }
    f.close();
}

void write_replay_windows(OutputFile& f, const std::vector<ReplayWindow>& windows) {
    f.print("from_m,to_m,apply_from_m,apply_to_m,limit_kmh,status,steps,done_t_s\n");
    for (const ReplayWindow& w : windows)
        f.print("%.2f,%.2f,%.2f,%.2f,%.4f,%s,%llu,%.3f\n", w.from_m, w.to_m, w.apply_from_m, w.apply_to_m,
                w.limit_kmh, w.status.c_str(), static_cast<unsigned long long>(w.steps), w.done_t_s);
    f.close();
}

}  // namespace halftruck::host
