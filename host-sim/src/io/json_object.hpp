// A small ordered JSON object builder for the tool's --json reports.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace halftruck::host {

class JsonObject {
public:
    JsonObject& add(const std::string& key, double value);
    JsonObject& add(const std::string& key, std::int64_t value);
    JsonObject& add(const std::string& key, std::uint64_t value);
    JsonObject& add(const std::string& key, int value) { return add(key, static_cast<std::int64_t>(value)); }
    JsonObject& add(const std::string& key, bool value);
    JsonObject& add(const std::string& key, const std::string& value);
    JsonObject& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
    JsonObject& add(const std::string& key, const JsonObject& value);
    JsonObject& add(const std::string& key, const std::vector<JsonObject>& values);
    JsonObject& add(const std::string& key, const std::vector<double>& values);
    JsonObject& add_null(const std::string& key);
    // Pretty-printed with two-space indents at the given depth.
    std::string str(int depth = 0) const;

private:
    struct Member {
        std::string key;
        std::string scalar;              // an encoded value, when not nested
        std::vector<JsonObject> nested;  // one object, or the elements of an array
        bool is_array = false;
    };
    std::vector<Member> members_;
};

// `text` as a JSON string: valid UTF-8 whatever its bytes (each byte that is
// not part of well-formed UTF-8 becomes U+FFFD), control characters escaped.
std::string json_string(const std::string& text);
// JSON has no NaN or infinity: those become null.
std::string json_number(double value);

}  // namespace halftruck::host
