#include "ride/quantities_table.hpp"

#include <cstdio>

#include "ride/host_fixed.hpp"

namespace halftruck::host {

std::vector<QuantityRange> quantity_ranges(const QuantityPeaks& p) {
    using Q = Quantities<HostFixed>;
    const auto r = [](const char* name, const char* unit, auto format, double peak) {
        using F = decltype(format);
        return QuantityRange{name, unit, F::kFracBits, F::kMax, peak};
    };
    return {
        r("length", "m", Q::length{}, p.length_m),
        r("ratio", "rad, 1", Q::ratio{}, p.ratio),
        r("velocity", "m/s, rad/s", Q::velocity{}, p.velocity_mps),
        r("accel", "m/s^2, rad/s^2", Q::accel{}, p.accel_mps2),
        r("coefficient (slope)", "1", Q::coefficient{}, p.slope),
        r("square", "(m/s^2)^2", Q::square{}, p.acc_square),
    };
}

std::string quantity_ranges_text(const QuantityPeaks& peaks) {
    std::string out;
    char line[160];
    std::snprintf(line, sizeof line, "  %-20s %-15s %6s %12s %12s %10s\n", "quantity", "unit", "frac",
                  "range", "largest", "used");
    out += line;
    for (const QuantityRange& q : quantity_ranges(peaks)) {
        std::snprintf(line, sizeof line, "  %-20s %-15s %6d %12.4g %12.4g %9.2f%%\n", q.name, q.unit,
                      q.frac_bits, q.range, q.peak, 100.0 * q.peak / q.range);
        out += line;
    }
    return out;
}

std::vector<JsonObject> quantity_ranges_json(const QuantityPeaks& peaks) {
    std::vector<JsonObject> rows;
    for (const QuantityRange& q : quantity_ranges(peaks)) {
        JsonObject o;
        o.add("quantity", q.name).add("unit", q.unit).add("frac_bits", q.frac_bits);
        o.add("range", q.range).add("largest", q.peak);
        rows.push_back(o);
    }
    return rows;
}

}  // namespace halftruck::host
