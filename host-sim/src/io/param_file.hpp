// Parameter files (spec section 2): `key = value` a line, `#` starts a comment.
#pragma once

#include <string>

#include "halftruck/model/param_check.hpp"
#include "halftruck/model/vehicle_params.hpp"

namespace halftruck::host {

// Reads the file over `base` (keys not given keep their value in base).
// Throws InputError naming the file, the line and the key for: a file that
// cannot be read, a line that is not `key = value`, an unknown key, a repeated
// key, a value that is not a finite number, and (after reading) a set that
// check_params() rejects.
VehicleParams read_param_file(const std::string& path, const VehicleParams& base = VehicleParams{});

// The same, from text already in memory; `source_name` stands for the file in messages.
VehicleParams parse_params(const std::string& text, const std::string& source_name,
                           const VehicleParams& base = VehicleParams{});

// A parameter as a message names it: "FILE:LINE: parameter 'KEY' = VALUE" with
// the value in use and the line of `path` that sets it (a bump-stop stiffness
// not given: "= VALUE (10 x SPRING)" at the spring's line); when `path` is
// null or does not set it, "parameter 'KEY' = VALUE (TRUCK's value[, not set in
// FILE])". `truck` names the built-in data the file was read over.
std::string param_origin(const VehicleParams& params, const std::string& key, const std::string* path,
                         const std::string& truck);

// What is wrong with a refused parameter, to follow "parameter 'KEY' = VALUE: ":
// the rule it breaks, and for a value outside its plausible range the limit
// it passes, with its unit ("above the plausible maximum of 1e+06 kg (docs/model.md)").
std::string param_problem(const ParamCheck& check);

// Writes every key of the table with its value, in the file format.
std::string format_params(const VehicleParams& params);

}  // namespace halftruck::host
