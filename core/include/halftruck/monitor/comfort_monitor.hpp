// The comfort monitor: the one object the ECU's task calls, once per tick.
// initialize() once; step(inputs) each tick returns the outputs. Each tick:
//  1. the clock: time since the last tick, and whether the tick came late;
//  2. the inputs' plausibility (input_faults.hpp): the speed to go on, faults;
//  3. the truck's position: the odometer when given, else the speed integrated;
//  4. the digital twin: the model over the route at the measured speed, as many
//     1 ms steps as the tick holds, feeding a running RMS: the predicted RCL
//     (with the calibration's metric iso2631, the running RMS of the
//     Wk-weighted acceleration, as for the accelerometer's);
//  5. the limit ahead: with a comfort-limit map (comfort_limit_map.hpp, built
//     on the host by `halftruck map`) the lowest of its cells from the front
//     axle to the end of the look-ahead, for the payloads around the load;
//     else (no map, a map refused, a load outside its payloads) the look-ahead
//     (lookahead_limits.hpp): the rest of the tick's budget of model steps
//     searches the windows ahead, the lowest that applies in the range;
//  6. the warning (comfort_warning.hpp) from the speed against that limit and
//     from the measured RCL (or Wk-weighted running RMS).
// Memory is fixed by the template parameters; work per tick by the budget.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "halftruck/comfort/ride_comfort.hpp"
#include "halftruck/comfort/running_rms.hpp"
#include "halftruck/limit/comfort_limit_map.hpp"
#include "halftruck/model/ride_simulation.hpp"
#include "halftruck/monitor/calibration_range.hpp"
#include "halftruck/monitor/comfort_warning.hpp"
#include "halftruck/monitor/input_faults.hpp"
#include "halftruck/monitor/lookahead_fit.hpp"
#include "halftruck/monitor/lookahead_limits.hpp"
#include "halftruck/monitor/monitor_calibration.hpp"
#include "halftruck/monitor/monitor_numbers.hpp"
#include "halftruck/monitor/monitor_signals.hpp"
#include "halftruck/road/compact_route.hpp"

namespace halftruck {

enum class MonitorStatus {
    ok,
    invalid_calibration,  // see MonitorSetup::calibration_field
    invalid_params,       // see MonitorSetup::params
    invalid_route,        // see MonitorSetup::route and ::road
    window_not_fitting,   // rms_tau_s / (dt * block) is not 1..RmsCapacity
    search_not_starting,  // a window's limit search refused its set-up
    not_initialized,
};

constexpr const char* describe(MonitorStatus s) {
    switch (s) {
        case MonitorStatus::ok:
            return "ok";
        case MonitorStatus::invalid_calibration:
            return "a calibration value is out of range";
        case MonitorStatus::invalid_params:
            return "invalid vehicle parameters";
        case MonitorStatus::invalid_route:
            return "invalid route";
        case MonitorStatus::window_not_fitting:
            return "the running-RMS window does not fit the monitor's capacity";
        case MonitorStatus::search_not_starting:
            return "the look-ahead limit search cannot start";
        case MonitorStatus::not_initialized:
            return "not initialised";
    }
    return "unknown";
}

struct MonitorSetup {
    MonitorStatus status = MonitorStatus::not_initialized;
    const char* calibration_field = nullptr;
    ParamCheck params{};
    RouteStatus route = RouteStatus::ok;
    RoadStatus road = RoadStatus::ok;
    double road_at_m = 0.0;  // height_out_of_range: where the road that leaves it starts
    constexpr bool ok() const { return status == MonitorStatus::ok; }
};

// The ECU configuration: a 1 s window of 100 block entries, 16 windows ahead.
inline constexpr std::size_t kEcuRmsCapacity = 100;
inline constexpr std::size_t kEcuWindowCapacity = 16;

template <typename T, std::size_t RmsCapacity = kEcuRmsCapacity,
          std::size_t WindowCapacity = kEcuWindowCapacity>
class ComfortMonitor {
public:
    using P = Position<T>;
    using R = typename MonitorNumbers<T>::Real;
    using Pos = typename MonitorNumbers<T>::Pos;
    using V = typename Quantities<T>::velocity;
    using G = typename Quantities<T>::accel;
    using Sq = typename Quantities<T>::square;

    ComfortMonitor() = default;
    // Its parts point at each other: the monitor stays where it was made.
    ComfortMonitor(const ComfortMonitor&) = delete;
    ComfortMonitor& operator=(const ComfortMonitor&) = delete;
    ~ComfortMonitor() = default;

    // params are copied; route and calibration are caller-owned (flash) and
    // must outlive the monitor. A monitor that failed to initialise refuses to
    // step (its outputs stay at rest, warning off).
    [[gnu::cold]] MonitorSetup initialize(const VehicleParams& params, const ModelFeatures& features,
                                          const CompactRoute& route, const MonitorCalibration& cal) {
        ready_ = false;
        setup_ = MonitorSetup{};
        const auto fail = [this](MonitorStatus s) {
            setup_.status = s;
            return setup_;
        };
        // What the scalar can hold (a fixed-point sweep top past 230 km/h), and
        // what the ring of windows can serve (the minimum look-ahead).
        setup_.calibration_field = check_calibration_for<T>(cal).field;
        if (setup_.calibration_field != nullptr) return fail(MonitorStatus::invalid_calibration);
        setup_.params = check_params(params);
        if (!setup_.params.ok()) return fail(MonitorStatus::invalid_params);
        setup_.calibration_field = check_lookahead_fits(cal, WindowCapacity, params.wheelbase_m()).field;
        if (setup_.calibration_field != nullptr) return fail(MonitorStatus::invalid_calibration);
        setup_.route = check_route(route);
        if (setup_.route != RouteStatus::ok) return fail(MonitorStatus::invalid_route);
        params_ = params;
        cal_ = &cal;
        route_ = &route;
        const RoadSource<T> whole = whole_route();
        setup_.road = whole.check();
        if (setup_.road != RoadStatus::ok) return fail(MonitorStatus::invalid_route);
        if (!fits_range(whole, route.begin_m)) return fail(MonitorStatus::invalid_route);
        const SimSetup sim = twin_.initialize(params_, features, whole, 0.0, cal.model_dt_s, route.begin_m);
        if (!sim.ok()) return fail(MonitorStatus::invalid_route);
        const double block = static_cast<double>(cal.rms_block_samples);
        if (!twin_rms_.initialize(entries(cal.rms_tau_s / (cal.model_dt_s * block)), cal.rms_block_samples) ||
            !measured_rms_.initialize(entries(cal.rms_tau_s / (cal.tick_period_s * block)),
                                      cal.rms_block_samples))
            return fail(MonitorStatus::window_not_fitting);
        twin_db_.clear();
        measured_db_.clear();
        if (!ahead_.initialize(params_, features, route, cal))
            return fail(MonitorStatus::search_not_starting);
        // ISO 2631-1: the twin and the accelerometer weighted by the search's
        // Wk (one set of coefficients, at the model's step, which the
        // calibration's check made the tick's); their thresholds as window sums.
        wk_ = nullptr;
        if (cal.metric == ComfortMetric::iso2631) {
            if (!ahead_.weighting().ready()) {
                setup_.calibration_field = "metric";
                return fail(MonitorStatus::invalid_calibration);
            }
            wk_ = &ahead_.weighting();
            const double window = static_cast<double>(measured_rms_.window_entries());
            const double off = cal.measured_iso_on_mps2 - cal.measured_iso_hysteresis_mps2;
            iso_on_sum_ = lit<Sq>(cal.measured_iso_on_mps2 * cal.measured_iso_on_mps2 * window);
            iso_off_sum_ = lit<Sq>(off * off * window);
        }
        twin_wk_.reset();
        measured_wk_.reset();
        for (std::size_t k = 0; k < ahead_.window_count(); ++k)
            if (!fits_range(ahead_.window_road(k), ahead_.window_from_m(k)))
                return fail(MonitorStatus::invalid_route);
        faults_.reset(cal);
        warning_.reset(cal);
        out_ = MonitorOutputs{};
        out_.front_x_m = route.begin_m;
        started_ = false;
        last_us_ = 0;
        period_us_ = us_of(cal.tick_period_s);  // at most 10^6: checked
        max_gap_us_ =
            us_of(cal.stale_timeout_s > cal.tick_period_s ? cal.stale_timeout_s : cal.tick_period_s);
        monitor_us_ = 0;
        twin_ns_ = 0;
        // Whole nanoseconds: model_dt_s is at most the tick (1 s at most, calibration_range.hpp).
        // Positive (checked): +0.5 rounds; the freestanding core has no lround.
        // NOLINTNEXTLINE(bugprone-incorrect-roundings)
        dt_ns_ = static_cast<std::uint64_t>(cal.model_dt_s * 1e9 + 0.5);
        if (dt_ns_ == 0) dt_ns_ = 1;
        late_after_us_ = us_of(cal.tick_period_s + cal.late_tick_tolerance_s);
        dt_s_ = static_cast<R>(cal.model_dt_s);
        max_mps_ = static_cast<R>(cal.max_speed_kmh / 3.6);
        lead_time_s_ = static_cast<R>(cal.lead_time_s);
        min_lookahead_m_ = static_cast<R>(cal.min_lookahead_m);
        correction_share_ = static_cast<R>(cal.odometer_correction_share);
        correction_mps_ = static_cast<R>(cal.odometer_correction_mps);
        params_mass_kg_ = static_cast<float>(params.sprung_mass_kg);
        x_ = pos_of<Pos>(route.begin_m);
        begin_ = pos_of<Pos>(route.begin_m);
        end_ = pos_of<Pos>(route.end_m());
        pending_m_ = 0;
        last_odometer_m_ = 0.0;
        have_odometer_ = false;
        odometer_jumps_ = 0;
        features_ = features;
        map_ = ComfortLimitMap{};
        map_status_ = MapStatus::not_open;
        map_refused_ = false;
        searching_since_map_ = false;
        measured_samples_ = 0;
        ready_ = true;
        setup_.status = MonitorStatus::ok;
        return setup_;
    }
    // The calibration is kept by address: a temporary would dangle.
    MonitorSetup initialize(const VehicleParams&, const ModelFeatures&, const CompactRoute&,
                            const MonitorCalibration&&) = delete;

    // A comfort-limit map for the route (flash, caller-owned, must outlive the
    // monitor), after initialize(). One that does not open against the route
    // (CRC, route checksum, format) is refused: the fault map_refused stays
    // on, and the monitor keeps its own search. O(image + route), once.
    MapStatus attach_map(const std::uint8_t* bytes, std::size_t n) {
        map_status_ = ready_ ? map_.open(bytes, n, *route_) : MapStatus::not_open;
        // A map built by another measure, or against another threshold, answers another question.
        if (map_status_ == MapStatus::ok &&
            !map_.judged_as(cal_->metric,
                            cal_->metric == ComfortMetric::iso2631 ? cal_->limit_mps2 : cal_->limit_db))
            map_status_ = MapStatus::metric_mismatch;
        map_cache_ = MapCache{};
        if (map_status_ != MapStatus::ok) map_ = ComfortLimitMap{};
        map_refused_ = ready_ && map_status_ != MapStatus::ok;
        return map_status_;
    }
    MapStatus map_status() const { return map_status_; }
    bool has_map() const { return map_.is_open(); }

    const MonitorOutputs& step(const MonitorInputs& in) {
        if (!ready_) return out_;
        const MonitorCalibration& c = *cal_;
        // 1. The clock: the time since the tick before. Monitor time is kept in
        // whole microseconds, so timers land on exact ticks, and only ever goes
        // forward. A clock that went backwards (its source reset) or forward by
        // more than the speed's stale timeout (no speed is trusted that long, so
        // no position can be integrated across it) has jumped: the tick counts
        // as one period (clock_jump) and the monitor's time, which every timer
        // runs on, goes on from there; the next tick is measured from the new reading.
        std::uint64_t elapsed_us = 0;
        bool clock_jump = false;
        if (started_) {
            clock_jump = in.time_us < last_us_ || in.time_us - last_us_ > max_gap_us_;
            elapsed_us = clock_jump ? period_us_ : in.time_us - last_us_;
        }
        const bool late = !clock_jump && elapsed_us > late_after_us_;
        started_ = true;
        last_us_ = in.time_us;
        monitor_us_ += elapsed_us;

        // 2. Inputs.
        faults_.update(in, monitor_us_, late, clock_jump);
        const R speed_kmh = faults_.speed_kmh();
        const R speed_mps = speed_kmh * R(1.0 / 3.6);

        // 3. Position along the route: the speed integrated, corrected towards
        // the odometer at a bounded rate; a reading far off is a jump.
        const bool jumped = follow_odometer(in, speed_mps, elapsed_us);
        if (jumped) restart_twin(speed_mps);

        // 4. The twin, following the position: at the measured speed, corrected
        // (beyond a 1 mm dead band) when the odometer or a capped tick moved it away.
        const std::uint32_t budget = c.budget_steps_per_tick;
        const std::uint64_t now_ns = monitor_us_ * 1000u;
        if (now_ns - twin_ns_ > 1000u * dt_ns_)
            twin_ns_ = now_ns - 1000u * dt_ns_;  // a long pause: let it go
        const std::uint64_t lag_ns = now_ns - twin_ns_;
        const std::uint64_t due =
            lag_ns <= 0xffffffffu ? static_cast<std::uint32_t>(lag_ns) / static_cast<std::uint32_t>(dt_ns_)
                                  : lag_ns / dt_ns_;
        const std::uint32_t n = due < budget ? static_cast<std::uint32_t>(due) : budget;
        if (n > 0) {
            twin_ns_ += n * dt_ns_;
            const R span_s = static_cast<R>(n) * dt_s_;
            const R behind_s = static_cast<R>(now_ns - twin_ns_) * R(1e-9);
            // Where the twin should be at the end of its steps, less where it will be at this speed.
            const R error_m = pos_minus(pos_plus(x_, -(speed_mps * behind_s)),
                                        pos_plus(twin_.front_x_m(), speed_mps * span_s));
            R twin_mps = speed_mps;
            if (error_m > R(1e-3) || error_m < R(-1e-3)) twin_mps = speed_mps + error_m / span_s;
            if (!(twin_mps > R(0))) twin_mps = 0;
            if (twin_mps > max_mps_) twin_mps = max_mps_;
            twin_.set_speed_mps(velocity_of(twin_mps));
            for (std::uint32_t i = 0; i < n; ++i) {
                twin_.step();
                G acc = twin_.current().comfort_acc_mps2;
                if (wk_ != nullptr) acc = twin_wk_.step(*wk_, acc);  // one push inlined, not two
                twin_rms_.push(acc);
            }
        }

        // Measured RCL (or weighted RMS): valid once a whole window of sound
        // samples has come in. The weighting starts settled on the first
        // sample (gravity in the reading is no step for its high pass).
        if (faults_.acc_sound()) {
            G acc = lit<G>(faults_.acc_mps2());
            if (wk_ != nullptr) {
                if (measured_samples_ == 0) measured_wk_.settle(*wk_, acc);
                acc = measured_wk_.step(*wk_, acc);
            }
            measured_rms_.push(acc);
            if (measured_samples_ < measured_window_samples()) ++measured_samples_;
        } else if (measured_samples_ > 0) {
            measured_rms_.reset();
            measured_db_.clear();
            measured_samples_ = 0;
        }
        const bool measured_valid = measured_samples_ >= measured_window_samples();

        // 5. The limit ahead: from the map when it can serve, else the search.
        const double x_m = pos_metres(x_);
        R lookahead_m = speed_mps * lead_time_s_;
        if (lookahead_m < min_lookahead_m_) lookahead_m = min_lookahead_m_;
        LimitAhead limit;
        bool load_outside = false;
        bool from_map = false;
        std::uint64_t searched = 0;
        if (map_.is_open()) {
            const float mass_kg = c.has_load_sensor ? static_cast<float>(in.sprung_mass_kg) : params_mass_kg_;
            const bool load_ok = !c.has_load_sensor || in.load_valid;
            from_map = load_ok && map_limit(mass_kg, x_m, pos_plus(x_, lookahead_m), limit);
            load_outside = !from_map;
            if (from_map) searching_since_map_ = false;
        }
        if (!from_map) {
            // The search from where the truck is (after map ticks its ring is stale).
            if (map_.is_open() && !searching_since_map_) {
                ahead_.restart();
                searching_since_map_ = true;
            }
            const double wheelbase_m = params_.wheelbase_m();
            ahead_.track_speed(static_cast<double>(speed_kmh), x_m);
            searched = ahead_.work(budget - n, x_m - wheelbase_m);
            const double most_m = ahead_.max_lookahead_m(wheelbase_m);
            if (static_cast<double>(lookahead_m) > most_m) lookahead_m = static_cast<R>(most_m);
            limit = ahead_.query(x_m, x_m + static_cast<double>(lookahead_m));
        }

        // 6. The warning.
        WarningDemand<R> d;
        d.speed_kmh = speed_kmh;
        d.limit_known = limit.known;
        d.limit_ready = limit.state == LimitState::ready;
        d.route_over = limit.state == LimitState::none_ahead;
        d.limit_kmh = static_cast<R>(limit.limit_kmh);
        d.measured_valid = measured_valid;
        double measured_db = 0.0;
        if (measured_valid && wk_ == nullptr) {
            measured_db = measured_db_.of(measured_rms_);
            d.measured_above_on = measured_db > c.measured_rcl_on_db;
            d.measured_below_off = measured_db < c.measured_rcl_on_db - c.measured_rcl_hysteresis_db;
        } else if (measured_valid) {  // sums against sums: no square root a tick
            const Sq sum = measured_rms_.sum_of_squares();
            d.measured_above_on = sum > iso_on_sum_;
            d.measured_below_off = sum < iso_off_sum_;
        }
        d.speed_fault = !faults_.speed_sound();
        warning_.update(monitor_us_, d);

        out_.time_us = in.time_us;
        out_.warning = warning_.on();
        out_.warning_reason = warning_.reason();
        out_.speed_kmh = static_cast<double>(speed_kmh);
        out_.front_x_m = x_m;
        out_.predicted_acc_mps2 = as_double(twin_.current().comfort_acc_mps2);
        out_.metric = c.metric;
        out_.predicted_rcl_db = wk_ == nullptr ? twin_db_.of(twin_rms_) : 0.0;
        out_.predicted_wk_rms_mps2 = wk_ != nullptr ? twin_db_.rms_of(twin_rms_) : 0.0;
        out_.limit_state = limit.state;
        out_.limit_known = limit.known;
        out_.limit_below = limit.below;
        out_.limit_ahead_kmh = limit.limit_kmh;
        out_.limit_from_m = limit.from_m;
        out_.lookahead_m = static_cast<double>(lookahead_m);
        out_.measured_rcl_db = measured_db;
        out_.measured_wk_rms_mps2 =
            wk_ != nullptr && measured_valid ? measured_db_.rms_of(measured_rms_) : 0.0;
        out_.measured_rcl_valid = measured_valid;
        out_.fault_bits = faults_.bits() | (map_refused_ ? fault_bit(FaultReason::map_refused) : 0u) |
                          (load_outside ? fault_bit(FaultReason::load_outside_map) : 0u);
        out_.fault_reason = first_fault(out_.fault_bits);
        out_.limit_from_map = from_map;
        out_.fault = out_.fault_bits != 0;
        out_.twin_steps_this_tick = n;
        out_.steps_this_tick = n + static_cast<std::uint32_t>(searched);
        out_.total_steps += out_.steps_this_tick;
        out_.windows_searched = ahead_.windows_searched();
        ++out_.ticks;
        return out_;
    }

    const MonitorOutputs& outputs() const { return out_; }
    const MonitorSetup& setup() const { return setup_; }
    bool ready() const { return ready_; }
    const LookaheadLimits<T, RmsCapacity, WindowCapacity>& lookahead() const { return ahead_; }
    const RideSimulation<T>& twin() const { return twin_; }

    // The highest speed at which the look-ahead keeps up at worst: one hop of
    // road per worst-case window search at the tick's spare budget. With the
    // speed band, per speed (1 km/h apart, from the sweep's top down) for the
    // windows comfortable around it. Set-up and reports, not the tick: O(speeds
    // x sweep speeds).
    double sustained_speed_kmh() const {
        if (!ready_) return 0.0;
        const double spare =
            static_cast<double>(cal_->budget_steps_per_tick) - cal_->tick_period_s / cal_->model_dt_s;
        const double hop_m = ahead_.hop_m();
        const auto keeps_up_to = [&](std::uint64_t worst) {
            return 3.6 * hop_m / (static_cast<double>(worst) / spare * cal_->tick_period_s);
        };
        if (!cal_->search_speed_band) return keeps_up_to(ahead_.worst_steps());
        // NOLINTNEXTLINE(cert-flp30-c): v - 1 is exact below 2^52: no drift in the count.
        for (double v = cal_->sweep.v_hi_kmh; v >= 1.0; v -= 1.0)
            if (keeps_up_to(ahead_.worst_steps_at(v)) >= v) return v;
        return 0.0;
    }

    std::size_t odometer_jumps() const { return odometer_jumps_; }

private:
    // The lowest of the map's cells over [from, to] for the payloads around the
    // mass (the lower of the two); false when the mass is outside the map's
    // payloads. O(cells in the look-ahead): 34 at 150 km/h, 4 s, 5 m cells.
    // The cells' lowest is kept until the range of cells or the mass changes
    // (a new cell every 5 m: every 200 ticks at 90 km/h).
    bool map_limit(float mass_kg, double from_m, Pos to, LimitAhead& a) {
        const std::size_t first = cell_at(x_), last = cell_at(to);
        if (!map_cache_.valid || first != map_cache_.first || last != map_cache_.last ||
            !(mass_kg == map_cache_.mass_kg)) {
            map_cache_.lowest = map_.lowest_for_mass(mass_kg, first, last);
            map_cache_.first = first;
            map_cache_.last = last;
            map_cache_.mass_kg = mass_kg;
            map_cache_.valid = true;
            map_cache_.limit_kmh = static_cast<double>(map_cache_.lowest.limit.limit_dkmh) * 0.1;
            map_cache_.cell_from_m =
                map_.route_begin_m() + map_.cell_m() * static_cast<double>(map_cache_.lowest.cell);
        }
        const MapLimit& lowest = map_cache_.lowest;
        if (lowest.load != LoadStatus::ok) return false;
        a = LimitAhead{};
        if (x_ > end_) {
            a.state = LimitState::none_ahead;
            return true;
        }
        a.state = LimitState::ready;
        a.known = true;
        a.limit_kmh = map_cache_.limit_kmh;
        a.from_m = map_cache_.cell_from_m > from_m ? map_cache_.cell_from_m : from_m;
        return true;
    }

    // The map's cell at a position: the double build as the map reads a
    // double; else from whole millimetres past the route's begin, in integers
    // (cells are whole millimetres, so the edge is where the double build has it).
    std::size_t cell_at(double x) const { return map_.cell_of(x); }
    std::size_t cell_at(RoadPosition x) const {
        const std::int64_t u = (x - begin_).units();
        if (u <= 0) return 0;
        const std::uint64_t mm = ((static_cast<std::uint64_t>(u) >> 16) * 1000u) >> 16;
        return map_.cell_of_mm(mm < 0xffffffffu ? static_cast<std::uint32_t>(mm) : 0xffffffffu);
    }

    // The twin's speed in its velocity format (set when it changes).
    static V velocity_of(R mps) {
        if constexpr (std::is_same<V, R>::value)
            return mps;
        else
            return lit<V>(static_cast<double>(mps));
    }

    // Fixed point: a road the monitor runs (the twin's whole route, each
    // window) stays within half the length format's range, since the model's
    // displacements follow the road. Set-up only: O(the route's samples) a road.
    bool fits_range(const RoadSource<T>& road, double from_m) {
        using L = typename Quantities<T>::length;
        const double range_m = 0.5 * ScalarTraits<L>::max_value;
        if (range_m > 1e6 || road.route_extent_m() <= range_m) return true;
        setup_.road = RoadStatus::height_out_of_range;
        setup_.road_at_m = from_m;
        return false;
    }

    // The position from the integrated speed and the odometer; true on a jump.
    bool follow_odometer(const MonitorInputs& in, R speed_mps, std::uint64_t elapsed_us) {
        const MonitorCalibration& c = *cal_;
        const R elapsed_s = static_cast<R>(elapsed_us) * R(1e-6);
        x_ = pos_plus(x_, speed_mps * elapsed_s);
        const bool usable =
            in.odometer_valid && is_finite(in.odometer_m) && in.odometer_m > -1e9 && in.odometer_m < 1e9;
        bool jumped = false;
        if (usable && (!have_odometer_ || in.odometer_m != last_odometer_m_)) {
            const double error_m = in.odometer_m - pos_metres(x_);
            if (!have_odometer_ || error_m > c.odometer_jump_m || error_m < -c.odometer_jump_m) {
                jumped = have_odometer_;
                x_ = pos_of<Pos>(in.odometer_m);
                pending_m_ = 0;
            } else {
                pending_m_ = static_cast<R>(error_m);
            }
            have_odometer_ = true;
            last_odometer_m_ = in.odometer_m;
        }
        if (pending_m_ != R(0)) {  // nothing to correct on most ticks
            const R most_m = (correction_share_ * speed_mps + correction_mps_) * elapsed_s;
            const R step_m = pending_m_ > most_m ? most_m : (pending_m_ < -most_m ? -most_m : pending_m_);
            x_ = pos_plus(x_, step_m);
            pending_m_ -= step_m;
        }
        if (jumped) ++odometer_jumps_;
        return jumped;
    }

    // The twin's road: the whole route (route_ set).
    RoadSource<T> whole_route() const {
        return RoadSource<T>::route(route_, P(route_->begin_m), P(route_->end_m()));
    }

    // After a jump the twin starts again where the truck is, at rest on the
    // road there, and its window starts empty.
    void restart_twin(R speed_mps) {
        const RoadSource<T> whole = whole_route();
        double start = pos_metres(x_);
        if (start < route_->begin_m) start = route_->begin_m;
        const double v = static_cast<double>(speed_mps);
        twin_.initialize(params_, features_, whole, v < 0.0 ? 0.0 : v, cal_->model_dt_s, start);
        twin_rms_.reset();
        twin_db_.clear();
        twin_wk_.reset();
        twin_ns_ = monitor_us_ * 1000u;
    }

    std::size_t measured_window_samples() const {
        return measured_rms_.window_entries() * measured_rms_.block_samples();
    }

    static std::size_t entries(double n) {
        if (!(n >= 0.5) || n > 1e9) return 0;
        return static_cast<std::size_t>(n + 0.5);  // NOLINT(bugprone-incorrect-roundings): in [0.5, 1e9]
    }

    static double db_of(const RunningRms<T, RmsCapacity>& rms) {
        const double ms = as_double(rms.mean_square());
        return ms > 0.0 ? rcl_db_of_mean_square(ms) : -__builtin_huge_val();
    }
    // A window's RCL, worked out again only when the window moved (once a block
    // of rms_block_samples): a double log10 costs an ECU 3 000 instructions.
    struct DbCache {
        std::size_t seen = ~std::size_t{0};
        double db = 0.0;
        double of(const RunningRms<T, RmsCapacity>& rms) {
            if (rms.samples_seen() != seen) {
                seen = rms.samples_seen();
                db = db_of(rms);
            }
            return db;
        }
        // The window's RMS in m/s^2 instead (a double square root), for the
        // Wk-weighted rings: one cache serves the one the calibration uses.
        double rms_of(const RunningRms<T, RmsCapacity>& rms) {
            if (rms.samples_seen() != seen) {
                seen = rms.samples_seen();
                db = rms.rms();
            }
            return db;
        }
        void clear() { seen = ~std::size_t{0}; }
    };

    VehicleParams params_{};
    const MonitorCalibration* cal_ = &kDefaultMonitorCalibration;
    const CompactRoute* route_ = nullptr;
    RideSimulation<T> twin_{};
    RunningRms<T, RmsCapacity> twin_rms_{};
    RunningRms<T, RmsCapacity> measured_rms_{};
    DbCache twin_db_{}, measured_db_{};
    // ISO 2631-1 (the calibration's metric iso2631): the search's Wk, null
    // for the RCL; the twin's and the accelerometer's filter histories; the
    // accelerometer's thresholds as window sums.
    const WeightingCoefficients<T>* wk_ = nullptr;
    WeightingHistory<T> twin_wk_{}, measured_wk_{};
    Sq iso_on_sum_{}, iso_off_sum_{};
    struct MapCache {
        bool valid = false;
        std::size_t first = 0, last = 0;
        float mass_kg = 0.0f;
        MapLimit lowest{};
        double limit_kmh = 0.0, cell_from_m = 0.0;  // the lowest's, for the outputs
    };
    MapCache map_cache_{};
    LookaheadLimits<T, RmsCapacity, WindowCapacity> ahead_{};
    InputFaults<R> faults_{};
    ComfortWarning<R> warning_{};
    MonitorOutputs out_{};
    MonitorSetup setup_{};
    std::uint64_t last_us_ = 0;
    std::uint64_t period_us_ = 1000;      // the tick period: what a tick whose clock jumped counts
    std::uint64_t max_gap_us_ = 2000000;  // the longest step of the clock that is time (stale timeout)
    std::uint64_t monitor_us_ = 0;        // monotonic time since the first tick
    std::uint64_t twin_ns_ = 0;           // the time the twin has reached, in nanoseconds
    // The calibration in the tick's numbers (monitor_numbers.hpp), made once.
    std::uint64_t dt_ns_ = 1000000, late_after_us_ = 1500;
    R dt_s_ = R(0.001), max_mps_ = 0, lead_time_s_ = 0, min_lookahead_m_ = 0;
    R correction_share_ = 0, correction_mps_ = 0;
    float params_mass_kg_ = 0.0f;
    Pos x_{};              // front axle along the route
    Pos begin_{}, end_{};  // the route's
    R pending_m_ = 0;      // the odometer's correction still to make
    double last_odometer_m_ = 0.0;
    bool have_odometer_ = false;
    std::size_t odometer_jumps_ = 0;
    ModelFeatures features_{};
    ComfortLimitMap map_{};
    MapStatus map_status_ = MapStatus::not_open;
    bool map_refused_ = false;
    bool searching_since_map_ = false;
    std::size_t measured_samples_ = 0;
    bool started_ = false;
    bool ready_ = false;
};

}  // namespace halftruck
