#include "replay/drive_file.hpp"

#include <cmath>
#include <limits>
#include <string_view>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {

namespace {

enum Column { kTime, kSpeed, kAcc, kSpeedValid, kColumns };
constexpr const char* kName[kColumns] = {"time_s", "speed_kmh", "acc_mps2", "speed_valid"};

std::vector<std::string_view> split(std::string_view row) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = row.find(',', start);
        fields.push_back(
            text::trim(row.substr(start, comma == std::string_view::npos ? row.npos : comma - start)));
        if (comma == std::string_view::npos) return fields;
        start = comma + 1;
    }
}

bool same_letters(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const char c = a[i] >= 'A' && a[i] <= 'Z' ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
        if (c != b[i]) return false;
    }
    return true;
}

// nan, inf, +inf, -inf (any letter case): values a faulty bus can carry.
bool special_value(std::string_view s, double& out) {
    if (same_letters(s, "nan")) {
        out = std::numeric_limits<double>::quiet_NaN();
        return true;
    }
    const bool negative = !s.empty() && s.front() == '-';
    if (!s.empty() && (s.front() == '-' || s.front() == '+')) s.remove_prefix(1);
    if (same_letters(s, "inf") || same_letters(s, "infinity")) {
        out = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
        return true;
    }
    return false;
}

}  // namespace

Drive parse_drive(const std::string& content, const std::string& source_name) {
    Drive drive;
    int index[kColumns] = {-1, -1, -1, -1};
    std::size_t field_count = 0;
    bool have_header = false;
    std::size_t previous_line = 0;
    text::LineReader lines(content);
    std::string_view line;
    std::size_t number = 0;
    while (lines.next(line, number)) {
        const std::string at = source_name + ":" + std::to_string(number);
        const std::string_view row = text::trim(line);
        if (row.empty() || row.front() == '#') continue;
        const std::vector<std::string_view> fields = split(row);
        if (!have_header) {
            for (std::size_t i = 0; i < fields.size(); ++i) {
                int c = 0;
                while (c < kColumns && fields[i] != kName[c]) ++c;
                if (c == kColumns)
                    throw InputError(at + ": unknown column " + text::quote(fields[i]) +
                                     " in the header (expected time_s, speed_kmh and optionally acc_mps2, "
                                     "speed_valid)");
                if (index[c] >= 0)
                    throw InputError(at + ": column " + text::quote(fields[i]) +
                                     " appears twice in the header");
                index[c] = static_cast<int>(i);
            }
            for (int c = 0; c < kAcc; ++c)
                if (index[c] < 0)
                    throw InputError(at + ": the header " + text::quote(row) + " has no " + kName[c] +
                                     " column (expected time_s,speed_kmh[,acc_mps2][,speed_valid])");
            drive.has_acc_column = index[kAcc] >= 0;
            field_count = fields.size();
            have_header = true;
            continue;
        }
        if (fields.size() != field_count)
            throw InputError(at + ": expected " + std::to_string(field_count) + " fields, got " +
                             std::to_string(fields.size()) + " in " + text::quote(row));
        const auto field_at = [&](int c) { return fields[static_cast<std::size_t>(index[c])]; };
        const auto fail = [&](int c, const char* problem) {
            return InputError(at + ", column " + std::to_string(index[c] + 1) + " (" + kName[c] +
                              "): " + text::quote(field_at(c)) + " " + problem);
        };
        DriveFrame f;
        if (const char* problem = text::parse_number(field_at(kTime), f.time_s)) throw fail(kTime, problem);
        // Times far from zero cannot resolve a 1 ms tick in double (at 1e15 s one
        // ulp is 0.125 s): 1e9 s (31 years) keeps the tick exact to 1e-7 s.
        if (!(f.time_s >= -kMaxDriveTimeS && f.time_s <= kMaxDriveTimeS))
            throw InputError(at + ", column " + std::to_string(index[kTime] + 1) +
                             " (time_s): " + text::quote(field_at(kTime)) + " is beyond +-1e9 s");
        // A replay ticks through the whole span: bound it, so a stray value is an
        // error, not days of ticking.
        if (!drive.frames.empty() && f.time_s - drive.frames.front().time_s > kMaxDriveSpanS)
            throw InputError(at + ", column " + std::to_string(index[kTime] + 1) +
                             " (time_s): " + text::quote(field_at(kTime)) + " is more than " +
                             text::format_number(kMaxDriveSpanS) + " s (24 h) after the first row's time " +
                             text::format_number(drive.frames.front().time_s));
        if (!drive.frames.empty() && !(f.time_s > drive.frames.back().time_s))
            throw InputError(at + ", column " + std::to_string(index[kTime] + 1) + " (time_s): " +
                             text::quote(field_at(kTime)) + " is not greater than the previous time " +
                             text::format_number(drive.frames.back().time_s) + " on line " +
                             std::to_string(previous_line));
        if (index[kSpeedValid] >= 0) {
            const std::string_view valid = field_at(kSpeedValid);
            if (valid != "0" && valid != "1")
                throw fail(kSpeedValid, "is not 0 or 1 (1: the frame's speed is valid; 0: not available)");
            f.speed_valid = valid == "1";
        }
        // A frame whose speed is not available need not carry a value.
        if (!f.speed_valid && field_at(kSpeed).empty()) {
            f.speed_kmh = std::numeric_limits<double>::quiet_NaN();
        } else if (!special_value(field_at(kSpeed), f.speed_kmh)) {
            if (const char* problem = text::parse_number(field_at(kSpeed), f.speed_kmh))
                throw fail(kSpeed, problem);
        }
        if (drive.has_acc_column && !field_at(kAcc).empty()) {
            f.has_acc = true;
            if (!special_value(field_at(kAcc), f.acc_mps2)) {
                if (const char* problem = text::parse_number(field_at(kAcc), f.acc_mps2))
                    throw fail(kAcc, problem);
            }
        }
        drive.frames.push_back(f);
        previous_line = number;
    }
    if (!have_header)
        throw InputError(source_name +
                         ": no header 'time_s,speed_kmh[,acc_mps2][,speed_valid]' (the file is empty or only "
                         "comments)");
    if (drive.frames.empty())
        throw InputError(source_name + ": a drive needs at least one row after its header");
    return drive;
}

Drive read_drive_file(const std::string& path) {
    return parse_drive(text::read_file(path), path);
}

}  // namespace halftruck::host
