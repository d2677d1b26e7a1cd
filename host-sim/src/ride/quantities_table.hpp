// The fixed-point formats beside the largest values the parity runs reach:
// the headroom table of docs/fixed-point.md, in text and JSON.
#pragma once

#include <string>

#include "io/json_object.hpp"
#include "ride/parity.hpp"

namespace halftruck::host {

// One kind of quantity: its format's range and the largest magnitude seen.
struct QuantityRange {
    const char* name;
    const char* unit;
    int frac_bits;
    double range;  // the format's largest magnitude
    double peak;   // the largest seen
};

// In the order of quantities.hpp.
std::vector<QuantityRange> quantity_ranges(const QuantityPeaks& peaks);
std::string quantity_ranges_text(const QuantityPeaks& peaks);
std::vector<JsonObject> quantity_ranges_json(const QuantityPeaks& peaks);

}  // namespace halftruck::host
