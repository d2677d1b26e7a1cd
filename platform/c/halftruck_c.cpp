// The C interface (halftruck.h) over the core's ComfortMonitor, in the scalar
// the build chose (HALFTRUCK_C_SCALAR_*). Freestanding like the core: no heap,
// no exceptions; the monitor lives in the caller's static storage.
#include <new>

#include "c_api_fields.hpp"
#include "c_api_instance.hpp"
#include "halftruck/halftruck.h"
#include "halftruck/model/vehicle_params.hpp"
#include "halftruck/monitor/comfort_monitor.hpp"
#include "halftruck/monitor/monitor_calibration.hpp"

namespace {

using halftruck::c_api::Instance;
using halftruck::c_api::kScalarName;

static_assert(sizeof(Instance) == HALFTRUCK_MONITOR_BYTES,
              "halftruck_config.h's HALFTRUCK_MONITOR_BYTES is not this build's monitor: reconfigure");
static_assert(alignof(Instance) <= alignof(HALFTRUCK_MONITOR_ALIGN_TYPE),
              "the monitor needs a stricter alignment than HALFTRUCK_MONITOR_ALIGN_TYPE");

static_assert(HALFTRUCK_METRIC_RCL == static_cast<int>(halftruck::ComfortMetric::rcl) &&
                  HALFTRUCK_METRIC_ISO2631 == static_cast<int>(halftruck::ComfortMetric::iso2631),
              "halftruck.h's metric numbers are the core's");

// A monitor's storage once its object is constructed (the first init).
constexpr std::uint32_t kConstructed = 0x48540131u;

// The C type's storage holds the object (halftruck.h's union gives its size and
// alignment): reached through reinterpret_cast and launder, as C++17 has it.
Instance* constructed(halftruck_monitor* m) {
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast,cppcoreguidelines-pro-type-union-access)
    return m->magic == kConstructed ? std::launder(reinterpret_cast<Instance*>(m->storage.bytes)) : nullptr;
}

// The object made in that storage: placement new, nothing to own or free.
Instance* construct(halftruck_monitor* m) {
    // NOLINTNEXTLINE(cppcoreguidelines-owning-memory,cppcoreguidelines-pro-type-union-access)
    Instance* instance = new (static_cast<void*>(m->storage.bytes)) Instance();
    m->magic = kConstructed;
    return instance;
}

void clear(halftruck_setup* setup, halftruck_status status) {
    if (setup == nullptr) return;
    setup->status = status;
    setup->calibration_field = "";
    setup->vehicle_field = "";
    setup->vehicle_problem = "";
    setup->route_problem = "";
    setup->map_problem = "";
}

const char* or_empty(const char* text) {
    return text != nullptr ? text : "";
}

halftruck::VehicleParams to_core(const halftruck_vehicle& c) {
    halftruck::VehicleParams p;
#define HALFTRUCK_COPY(c_name, cpp_name) p.cpp_name = c.c_name;
    HALFTRUCK_VEHICLE_FIELDS(HALFTRUCK_COPY)
#undef HALFTRUCK_COPY
    // A bump stop of 0 N/m is "not given": ten times the spring (docs/model.md).
    p.front_bump_stiffness_npm = c.front_bump_stiffness_npm;
    p.rear_bump_stiffness_npm = c.rear_bump_stiffness_npm;
    p.front_bump_stiffness_given = c.front_bump_stiffness_npm != 0.0;
    p.rear_bump_stiffness_given = c.rear_bump_stiffness_npm != 0.0;
    return p;
}

halftruck::MonitorCalibration to_core(const halftruck_calibration& c) {
    halftruck::MonitorCalibration k;
#define HALFTRUCK_COPY(c_name, cpp_name) k.cpp_name = c.c_name;
#define HALFTRUCK_COPY_FLAG(c_name, cpp_name) k.cpp_name = c.c_name != 0;
#define HALFTRUCK_COPY_SWEEP(c_name, cpp_name) k.sweep.cpp_name = c.c_name;
    HALFTRUCK_CALIBRATION_NUMBERS(HALFTRUCK_COPY)
    HALFTRUCK_CALIBRATION_FLAGS(HALFTRUCK_COPY_FLAG)
    HALFTRUCK_SWEEP_FIELDS(HALFTRUCK_COPY_SWEEP)
#undef HALFTRUCK_COPY
#undef HALFTRUCK_COPY_FLAG
#undef HALFTRUCK_COPY_SWEEP
    // Any other number stays out of range, for check_calibration to name.
#define HALFTRUCK_COPY_ENUM(c_name, cpp_name) k.cpp_name = static_cast<decltype(k.cpp_name)>(c.c_name);
    HALFTRUCK_CALIBRATION_ENUMS(HALFTRUCK_COPY_ENUM)
#undef HALFTRUCK_COPY_ENUM
    return k;
}

halftruck::CompactRoute to_core(const halftruck_route& c) {
    halftruck::CompactRoute r;
    r.counts = c.counts;
    r.count = c.count;
    r.spacing_m = c.spacing_m;
    r.quantum_m = c.quantum_m;
    r.base_elevation_m = c.base_elevation_m;
    r.begin_m = c.begin_m;
    return r;
}

halftruck_status status_of(halftruck::MonitorStatus s) {
    switch (s) {
        case halftruck::MonitorStatus::ok:
            return HALFTRUCK_OK;
        case halftruck::MonitorStatus::invalid_calibration:
            return HALFTRUCK_INVALID_CALIBRATION;
        case halftruck::MonitorStatus::invalid_params:
            return HALFTRUCK_INVALID_VEHICLE;
        case halftruck::MonitorStatus::invalid_route:
            return HALFTRUCK_INVALID_ROUTE;
        case halftruck::MonitorStatus::window_not_fitting:
            return HALFTRUCK_WINDOW_NOT_FITTING;
        case halftruck::MonitorStatus::search_not_starting:
            return HALFTRUCK_SEARCH_NOT_STARTING;
        case halftruck::MonitorStatus::not_initialized:
            break;
    }
    return HALFTRUCK_NOT_INITIALIZED;
}

}  // namespace

extern "C" {

const char* halftruck_version(void) {
    return HALFTRUCK_VERSION;
}

const char* halftruck_scalar(void) {
    return kScalarName;
}

halftruck_status halftruck_calibration_defaults(halftruck_calibration* c) {
    if (c == nullptr) return HALFTRUCK_NULL_ARGUMENT;
    const halftruck::MonitorCalibration& k = halftruck::kDefaultMonitorCalibration;
#define HALFTRUCK_COPY(c_name, cpp_name) c->c_name = k.cpp_name;
#define HALFTRUCK_COPY_FLAG(c_name, cpp_name) c->c_name = k.cpp_name ? 1 : 0;
#define HALFTRUCK_COPY_SWEEP(c_name, cpp_name) c->c_name = k.sweep.cpp_name;
    HALFTRUCK_CALIBRATION_NUMBERS(HALFTRUCK_COPY)
    HALFTRUCK_CALIBRATION_FLAGS(HALFTRUCK_COPY_FLAG)
    HALFTRUCK_SWEEP_FIELDS(HALFTRUCK_COPY_SWEEP)
#undef HALFTRUCK_COPY
#undef HALFTRUCK_COPY_FLAG
#undef HALFTRUCK_COPY_SWEEP
#define HALFTRUCK_COPY_ENUM(c_name, cpp_name) c->c_name = static_cast<std::uint8_t>(k.cpp_name);
    HALFTRUCK_CALIBRATION_ENUMS(HALFTRUCK_COPY_ENUM)
#undef HALFTRUCK_COPY_ENUM
    return HALFTRUCK_OK;
}

halftruck_status halftruck_vehicle_damped_example(halftruck_vehicle* v) {
    if (v == nullptr) return HALFTRUCK_NULL_ARGUMENT;
    const halftruck::VehicleParams p = halftruck::damped_example_truck();
#define HALFTRUCK_COPY(c_name, cpp_name) v->c_name = p.cpp_name;
    HALFTRUCK_VEHICLE_FIELDS(HALFTRUCK_COPY)
#undef HALFTRUCK_COPY
    v->front_bump_stiffness_npm = p.front_bump_stiffness_given ? p.front_bump_stiffness_npm : 0.0;
    v->rear_bump_stiffness_npm = p.rear_bump_stiffness_given ? p.rear_bump_stiffness_npm : 0.0;
    return HALFTRUCK_OK;
}

halftruck_status halftruck_monitor_init(halftruck_monitor* monitor, const halftruck_vehicle* vehicle,
                                        const halftruck_route* route,
                                        const halftruck_calibration* calibration, halftruck_setup* setup) {
    clear(setup, HALFTRUCK_NULL_ARGUMENT);
    if (monitor == nullptr || vehicle == nullptr || route == nullptr || calibration == nullptr)
        return HALFTRUCK_NULL_ARGUMENT;
    Instance* m = constructed(monitor);
    if (m == nullptr) m = construct(monitor);
    m->route = to_core(*route);
    m->calibration = to_core(*calibration);
    const halftruck::MonitorSetup s = m->monitor.initialize(
        to_core(*vehicle), halftruck::ModelFeatures::nonlinear(), m->route, m->calibration);
    const halftruck_status status = status_of(s.status);
    clear(setup, status);
    if (setup != nullptr) {
        if (status == HALFTRUCK_INVALID_CALIBRATION) setup->calibration_field = or_empty(s.calibration_field);
        if (status == HALFTRUCK_INVALID_VEHICLE) {
            setup->vehicle_field = or_empty(s.params.key);
            setup->vehicle_problem = halftruck::describe(s.params.status);
        }
        if (status == HALFTRUCK_INVALID_ROUTE)
            setup->route_problem = s.route != halftruck::RouteStatus::ok ? halftruck::describe(s.route)
                                                                         : halftruck::describe(s.road);
    }
    return status;
}

halftruck_status halftruck_monitor_attach_map(halftruck_monitor* monitor, const uint8_t* image, size_t bytes,
                                              halftruck_setup* setup) {
    clear(setup, HALFTRUCK_NULL_ARGUMENT);
    if (monitor == nullptr) return HALFTRUCK_NULL_ARGUMENT;
    Instance* m = constructed(monitor);
    if (m == nullptr || !m->monitor.ready()) {
        clear(setup, HALFTRUCK_NOT_INITIALIZED);
        return HALFTRUCK_NOT_INITIALIZED;
    }
    const halftruck::MapStatus s = m->monitor.attach_map(image, bytes);
    const halftruck_status status = s == halftruck::MapStatus::ok ? HALFTRUCK_OK : HALFTRUCK_MAP_REFUSED;
    clear(setup, status);
    if (setup != nullptr && status != HALFTRUCK_OK) setup->map_problem = halftruck::describe(s);
    return status;
}

halftruck_status halftruck_monitor_step(halftruck_monitor* monitor, const halftruck_inputs* inputs,
                                        halftruck_outputs* outputs) {
    if (monitor == nullptr || inputs == nullptr || outputs == nullptr) return HALFTRUCK_NULL_ARGUMENT;
    Instance* m = constructed(monitor);
    if (m == nullptr || !m->monitor.ready()) return HALFTRUCK_NOT_INITIALIZED;
    halftruck::MonitorInputs in;
#define HALFTRUCK_COPY(c_name, cpp_name) in.cpp_name = inputs->c_name;
#define HALFTRUCK_COPY_FLAG(c_name, cpp_name) in.cpp_name = inputs->c_name != 0;
    HALFTRUCK_INPUT_NUMBERS(HALFTRUCK_COPY)
    HALFTRUCK_INPUT_FLAGS(HALFTRUCK_COPY_FLAG)
#undef HALFTRUCK_COPY
#undef HALFTRUCK_COPY_FLAG
    const halftruck::MonitorOutputs& out = m->monitor.step(in);
#define HALFTRUCK_COPY(c_name, cpp_name) outputs->c_name = out.cpp_name;
#define HALFTRUCK_COPY_FLAG(c_name, cpp_name) outputs->c_name = out.cpp_name ? 1 : 0;
#define HALFTRUCK_COPY_ENUM(c_name, cpp_name) outputs->c_name = static_cast<std::uint8_t>(out.cpp_name);
    HALFTRUCK_OUTPUT_NUMBERS(HALFTRUCK_COPY)
    HALFTRUCK_OUTPUT_FLAGS(HALFTRUCK_COPY_FLAG)
    HALFTRUCK_OUTPUT_ENUMS(HALFTRUCK_COPY_ENUM)
#undef HALFTRUCK_COPY
#undef HALFTRUCK_COPY_FLAG
#undef HALFTRUCK_COPY_ENUM
    return HALFTRUCK_OK;
}

const char* halftruck_status_name(halftruck_status status) {
    switch (status) {
        case HALFTRUCK_OK:
            return "ok";
        case HALFTRUCK_NULL_ARGUMENT:
            return "null_argument";
        case HALFTRUCK_INVALID_CALIBRATION:
            return "invalid_calibration";
        case HALFTRUCK_INVALID_VEHICLE:
            return "invalid_vehicle";
        case HALFTRUCK_INVALID_ROUTE:
            return "invalid_route";
        case HALFTRUCK_WINDOW_NOT_FITTING:
            return "window_not_fitting";
        case HALFTRUCK_SEARCH_NOT_STARTING:
            return "search_not_starting";
        case HALFTRUCK_NOT_INITIALIZED:
            return "not_initialized";
        case HALFTRUCK_MAP_REFUSED:
            return "map_refused";
    }
    return "unknown";
}

const char* halftruck_fault_name(uint8_t fault_reason) {
    return fault_reason < halftruck::kFaultReasonCount
               ? halftruck::fault_reason_name(static_cast<halftruck::FaultReason>(fault_reason))
               : "unknown";
}

const char* halftruck_warning_reason_name(uint8_t warning_reason) {
    return warning_reason <= static_cast<std::uint8_t>(halftruck::WarningReason::measured_iso2631)
               ? halftruck::warning_reason_name(static_cast<halftruck::WarningReason>(warning_reason))
               : "unknown";
}

const char* halftruck_limit_state_name(uint8_t limit_state) {
    return limit_state <= static_cast<std::uint8_t>(halftruck::LimitState::none_ahead)
               ? halftruck::limit_state_name(static_cast<halftruck::LimitState>(limit_state))
               : "unknown";
}

}  // extern "C"
