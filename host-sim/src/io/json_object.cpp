#include "io/json_object.hpp"

#include <cmath>
#include <cstdio>

#include "io/input_text.hpp"
#include "io/utf8_text.hpp"

namespace halftruck::host {

std::string json_string(const std::string& text) {
    std::string out = "\"";
    // JSON is UTF-8: a byte that is not part of valid UTF-8 becomes U+FFFD.
    for (unsigned char c : text::valid_utf8(text)) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (c < 0x20) {
                    char buffer[8];
                    std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
                    out += buffer;
                } else {
                    out += static_cast<char>(c);
                }
        }
    }
    return out + "\"";
}

std::string json_number(double value) {
    return std::isfinite(value) ? text::format_number(value) : "null";
}

JsonObject& JsonObject::add(const std::string& key, double value) {
    members_.push_back({key, json_number(value), {}, false});
    return *this;
}
JsonObject& JsonObject::add(const std::string& key, std::int64_t value) {
    members_.push_back({key, std::to_string(value), {}, false});
    return *this;
}
JsonObject& JsonObject::add(const std::string& key, std::uint64_t value) {
    members_.push_back({key, std::to_string(value), {}, false});
    return *this;
}
JsonObject& JsonObject::add(const std::string& key, bool value) {
    members_.push_back({key, value ? "true" : "false", {}, false});
    return *this;
}
JsonObject& JsonObject::add(const std::string& key, const std::string& value) {
    members_.push_back({key, json_string(value), {}, false});
    return *this;
}
JsonObject& JsonObject::add(const std::string& key, const JsonObject& value) {
    members_.push_back({key, {}, {value}, false});
    return *this;
}
JsonObject& JsonObject::add(const std::string& key, const std::vector<JsonObject>& values) {
    members_.push_back({key, {}, values, true});
    return *this;
}
JsonObject& JsonObject::add(const std::string& key, const std::vector<double>& values) {
    std::string encoded = "[";
    for (std::size_t i = 0; i < values.size(); ++i) encoded += (i ? ", " : "") + json_number(values[i]);
    members_.push_back({key, encoded + "]", {}, false});
    return *this;
}
JsonObject& JsonObject::add_null(const std::string& key) {
    members_.push_back({key, "null", {}, false});
    return *this;
}

std::string JsonObject::str(int depth) const {
    if (members_.empty()) return "{}";
    const std::string pad(static_cast<std::size_t>(2 * (depth + 1)), ' ');
    const std::string close_pad(static_cast<std::size_t>(2 * depth), ' ');
    std::string out = "{\n";
    for (std::size_t i = 0; i < members_.size(); ++i) {
        const Member& m = members_[i];
        out += pad + json_string(m.key) + ": ";
        if (m.is_array) {
            if (m.nested.empty()) {
                out += "[]";
            } else {
                out += "[\n";
                for (std::size_t k = 0; k < m.nested.size(); ++k)
                    out += pad + "  " + m.nested[k].str(depth + 2) + (k + 1 < m.nested.size() ? ",\n" : "\n");
                out += pad + "]";
            }
        } else if (!m.nested.empty()) {
            out += m.nested.front().str(depth + 1);
        } else {
            out += m.scalar;
        }
        out += i + 1 < members_.size() ? ",\n" : "\n";
    }
    return out + close_pad + "}";
}

}  // namespace halftruck::host
