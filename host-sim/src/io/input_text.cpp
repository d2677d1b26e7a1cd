#include "io/input_text.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>

#include "cli/input_error.hpp"

namespace halftruck::host::text {

std::string read_file(const std::string& path) {
    const auto fail = [&path](const char* what, int err) {
        return InputError(std::string(what) + " " + quote(path) + ": " +
                          (err ? std::strerror(err) : "read error"));
    };
    errno = 0;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) throw fail("cannot open", errno);
    std::string text;
    char chunk[65536];
    std::size_t n = 0;
    errno = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) text.append(chunk, n);
    // A directory opens but fails on read (EISDIR).
    if (std::ferror(file.get())) throw fail("cannot read", errno);
    return text;
}

std::string_view trim(std::string_view s) {
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (!s.empty() && blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && blank(s.back())) s.remove_suffix(1);
    return s;
}

const char* parse_number(std::string_view s, double& out) {
    // from_chars is locale-independent and rejects hex, leading spaces and '+'.
    if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
    if (s.empty()) return "is not a number";
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (end != s.data() + s.size() || (ec != std::errc() && ec != std::errc::result_out_of_range))
        return "is not a number";
    if (ec == std::errc::result_out_of_range) return "is out of range";
    if (!std::isfinite(v)) return "is not a finite number";
    out = v;
    return nullptr;
}

std::string quote(std::string_view s) {
    constexpr std::size_t kMaxShown = 60;
    std::string q = "'";
    for (std::size_t i = 0; i < s.size() && i < kMaxShown; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c >= 0x20 && c < 0x7f) {
            q += static_cast<char>(c);
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            q += hex;
        }
    }
    if (s.size() > kMaxShown) q += "...";
    return q + "'";
}

std::string format_number(double v) {
    // Plain digits where they stay short (700000, not 7e+05); exponents elsewhere.
    const double magnitude = std::fabs(v);
    const bool plain = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15);
    char buf[64];
    const auto [end, ec] = plain ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                                 : std::to_chars(buf, buf + sizeof buf, v);
    if (ec != std::errc()) return "?";
    return std::string(buf, end);
}

std::string format_label(double v) {
    if (!std::isfinite(v)) return format_number(v);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    double rounded = 0.0;
    if (std::from_chars(buf, buf + std::strlen(buf), rounded).ec != std::errc()) return format_number(v);
    return format_number(rounded);
}

std::string format_rounded(double v, int decimals, bool down) {
    if (!std::isfinite(v)) return format_number(v);
    const double scale = std::pow(10.0, decimals);
    const double scaled = v * scale;
    const double nearest = std::round(scaled);
    const double units = std::fabs(scaled - nearest) <= 1e-9 * std::max(1.0, std::fabs(scaled)) ? nearest
                         : down ? std::floor(scaled)
                                : std::ceil(scaled);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, units / scale);
    std::string out = buf;
    if (out.find('.') != std::string::npos) {
        while (out.back() == '0') out.pop_back();
        if (out.back() == '.') out.pop_back();
    }
    return out == "-0" ? "0" : out;
}

LineReader::LineReader(std::string_view text) : rest_(text) {
    if (rest_.substr(0, 3) == "\xEF\xBB\xBF") rest_.remove_prefix(3);
}

bool LineReader::next(std::string_view& line, std::size_t& number) {
    if (done_) return false;
    const std::size_t nl = rest_.find('\n');
    if (nl == std::string_view::npos) {
        done_ = true;
        if (rest_.empty()) return false;  // text ending in '\n' has no extra empty line
        line = rest_;
    } else {
        line = rest_.substr(0, nl);
        rest_.remove_prefix(nl + 1);
    }
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    number = ++number_;
    return true;
}

}  // namespace halftruck::host::text
