#include "io/param_file.hpp"

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <vector>

#include "cli/input_error.hpp"
#include "halftruck/model/param_check.hpp"
#include "halftruck/model/param_fields.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {
namespace {

const ParamField* find_field(std::string_view key) {
    for (const ParamField& f : kParamFields)
        if (key == f.key) return &f;
    return nullptr;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
            diag = up;
        }
    }
    return row[b.size()];
}

// "did you mean 'x'?" when one key is close, else the list of all keys.
std::string unknown_key_hint(std::string_view key) {
    const ParamField* best = nullptr;
    std::size_t best_distance = 0;
    if (key.size() <= 64) {  // a long key is junk: a distance would not help
        for (const ParamField& f : kParamFields) {
            const std::size_t d = edit_distance(key, f.key);
            if (!best || d < best_distance) {
                best = &f;
                best_distance = d;
            }
        }
    }
    if (best && best_distance <= std::max<std::size_t>(3, key.size() / 3))
        return "(did you mean '" + std::string(best->key) + "'?)";
    std::string list = "(known keys:";
    for (const ParamField& f : kParamFields) list += std::string(" ") + f.key;
    return list + ")";
}

// The spring a default bump-stop stiffness derives from: front_bump_stiffness_npm -> front_stiffness_npm.
std::string spring_key(std::string bump_key) {
    const std::size_t at = bump_key.find("bump_");
    if (at != std::string::npos) bump_key.erase(at, 5);
    return bump_key;
}

std::string where(const std::string& source, std::size_t line) {
    return line ? source + ":" + std::to_string(line) : source;
}

}  // namespace

VehicleParams parse_params(const std::string& text, const std::string& source_name,
                           const VehicleParams& base) {
    VehicleParams p = base;
    std::size_t line_of[kParamFieldCount] = {};  // where each key was set, 0 if not
    std::string given[kParamFieldCount];         // and the value as written there
    text::LineReader lines(text);
    std::string_view line;
    std::size_t number = 0;
    while (lines.next(line, number)) {
        const std::string at = where(source_name, number) + ": ";
        const std::string_view content = text::trim(line.substr(0, line.find('#')));
        if (content.empty()) continue;
        const std::size_t eq = content.find('=');
        const std::string_view key =
            eq == std::string_view::npos ? content : text::trim(content.substr(0, eq));
        if (eq == std::string_view::npos || key.empty())
            throw InputError(at + "expected 'key = value', got " + text::quote(content));
        const ParamField* field = find_field(key);
        if (!field) throw InputError(at + "unknown key " + text::quote(key) + " " + unknown_key_hint(key));
        const std::size_t index = static_cast<std::size_t>(field - kParamFields);
        if (line_of[index] != 0)
            throw InputError(at + "key '" + field->key + "' repeated (first given on line " +
                             std::to_string(line_of[index]) + ")");
        const std::string_view value = text::trim(content.substr(eq + 1));
        double v = 0.0;
        if (const char* problem = text::parse_number(value, v))
            throw InputError(at + "key '" + field->key + "': value " + text::quote(value) + " " + problem);
        p.*(field->member) = v;
        if (field->given) p.*(field->given) = true;
        line_of[index] = number;
        given[index] = std::string(value);
    }

    const ParamCheck check = check_params(p);
    if (!check.ok()) {
        std::string key = check.key;
        std::string note;
        const ParamField* field = find_field(key);
        std::size_t line_no = field ? line_of[field - kParamFields] : 0;
        // The value as the file gives it ("1e308", not "1e+308"), where it does.
        std::string value = line_no ? given[field - kParamFields] : text::format_number(check.value);
        if (field && field->given && !(p.*(field->given))) {
            // A derived bump-stop stiffness: the spring it is derived from is to blame.
            const std::string spring = spring_key(key);
            note = " (10 x " + spring + ")";
            value = text::format_number(check.value);
            if (const ParamField* s = find_field(spring)) line_no = line_of[s - kParamFields];
        }
        throw InputError(where(source_name, line_no) + ": parameter '" + key + "' = " + value + note + ": " +
                         param_problem(check));
    }
    return p;
}

std::string param_origin(const VehicleParams& params, const std::string& key, const std::string* path,
                         const std::string& truck) {
    const ParamField* field = find_field(key);
    if (!field) return "parameter '" + key + "'";
    std::string set_by = key, note;
    if (field->given && !(params.*(field->given))) {
        set_by = spring_key(key);  // a bump-stop stiffness not given: 10 x its spring
        note = " (10 x " + set_by + ")";
    }
    if (path) {
        // The file was read once already: it is there and well formed. The value
        // is named as the file writes it.
        const std::string content_of_file = text::read_file(*path);
        text::LineReader lines(content_of_file);
        std::string_view line;
        std::size_t number = 0;
        while (lines.next(line, number)) {
            const std::string_view content = text::trim(line.substr(0, line.find('#')));
            const std::size_t eq = content.find('=');
            if (eq == std::string_view::npos || text::trim(content.substr(0, eq)) != set_by) continue;
            const std::string given(text::trim(content.substr(eq + 1)));
            return where(*path, number) + ": parameter '" + key +
                   "' = " + (note.empty() ? given : "10 x " + set_by + " = 10 x " + given + " (not given)");
        }
    }
    return "parameter '" + key + "' = " + text::format_number(params.*(field->member)) + note + " (" + truck +
           " truck's value" + (path ? ", not set in " + text::quote(*path) : "") + ")";
}

std::string param_problem(const ParamCheck& check) {
    if (check.status != ParamStatus::implausible || check.field == nullptr) return describe(check.status);
    const ParamField& f = *check.field;
    const bool above = check.value > f.max;
    return std::string(above ? "above the plausible maximum of " : "below the plausible minimum of ") +
           text::format_number(above ? f.max : f.min) + " " + f.unit + " (the range " +
           text::format_number(f.min) + " to " + text::format_number(f.max) + " " + f.unit +
           ": docs/model.md)";
}

VehicleParams read_param_file(const std::string& path, const VehicleParams& base) {
    return parse_params(text::read_file(path), path, base);
}

std::string format_params(const VehicleParams& params) {
    std::string out;
    for (const ParamField& f : kParamFields) {
        if (f.given && !(params.*(f.given))) {
            out += std::string("# ") + f.key + " not given: defaults to 10 x " + spring_key(f.key) + "\n";
            continue;
        }
        out += std::string(f.key) + " = " + text::format_number(params.*(f.member)) + "\n";
    }
    return out;
}

}  // namespace halftruck::host
