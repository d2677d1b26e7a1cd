#include "replay/candump_log.hpp"

#include <cstdio>
#include <string_view>

#include "cli/input_error.hpp"
#include "halftruck/platform/can/j1939_messages.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {

namespace {

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

// The line's problem, or nullptr; the frame (kept only when `keep`).
struct Parsed {
    std::uint64_t time_us = 0;
    std::string_view interface;
    CanFrame frame;
    bool keep = false;  // a classic data frame: the replay's traffic
};

// `(SECONDS.USECS)`: up to 12 digits of seconds, exactly 6 of microseconds.
const char* parse_time(std::string_view t, std::uint64_t& us) {
    if (t.size() < 3 || t.front() != '(' || t.back() != ')') return "the time is not in parentheses";
    t = t.substr(1, t.size() - 2);
    const std::size_t point = t.find('.');
    if (point == std::string_view::npos) return "the time has no decimal point";
    const std::string_view whole = t.substr(0, point), frac = t.substr(point + 1);
    if (whole.empty() || whole.size() > 12) return "the time's seconds are not 1 to 12 digits";
    if (frac.size() != 6) return "the time does not have 6 digits of microseconds";
    std::uint64_t s = 0, u = 0;
    for (char c : whole) {
        if (c < '0' || c > '9') return "the time is not a number";
        s = s * 10 + static_cast<std::uint64_t>(c - '0');
    }
    for (char c : frac) {
        if (c < '0' || c > '9') return "the time is not a number";
        u = u * 10 + static_cast<std::uint64_t>(c - '0');
    }
    us = s * 1000000u + u;
    return nullptr;
}

const char* parse_hex_bytes(std::string_view d, std::size_t most, std::uint8_t* out, std::uint8_t& n) {
    if (d.size() % 2 != 0) return "the data has an odd number of hex digits";
    if (d.size() / 2 > most)
        return most == 8 ? "the data has more than 8 bytes" : "the data has more than 64 bytes";
    for (std::size_t i = 0; i < d.size(); i += 2) {
        const int hi = hex_value(d[i]), lo = hex_value(d[i + 1]);
        if (hi < 0 || lo < 0) return "the data is not hex";
        if (out != nullptr) out[i / 2] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    n = static_cast<std::uint8_t>(d.size() / 2);
    return nullptr;
}

const char* parse_frame(std::string_view f, Parsed& p) {
    const std::size_t hash = f.find('#');
    if (hash == std::string_view::npos) return "the frame has no '#' between identifier and data";
    const std::string_view id = f.substr(0, hash);
    if (id.size() != 3 && id.size() != 8)
        return "the identifier is not 3 hex digits (standard) or 8 (extended)";
    std::uint32_t v = 0;
    for (char c : id) {
        const int h = hex_value(c);
        if (h < 0) return "the identifier is not hex";
        v = v * 16 + static_cast<std::uint32_t>(h);
    }
    bool error_frame = false;
    if (id.size() == 3) {
        if (v > kCanStandardIdMask) return "the standard identifier is above 7FF";
    } else if (v > kCanExtendedIdMask) {
        // candump writes error frames with CAN_ERR_FLAG in the identifier.
        if ((v & 0xe0000000u) != 0x20000000u) return "the extended identifier is above 1FFFFFFF";
        error_frame = true;
    }
    std::string_view data = f.substr(hash + 1);
    if (!data.empty() && data.front() == '#') {
        // CAN FD: a flags digit, then up to 64 bytes. Read, not replayed.
        data.remove_prefix(1);
        if (data.empty() || hex_value(data.front()) < 0) return "the CAN FD frame has no flags digit";
        std::uint8_t n = 0;
        return parse_hex_bytes(data.substr(1), 64, nullptr, n);
    }
    if (!data.empty() && (data.front() == 'R' || data.front() == 'r')) {
        // A remote request, its length optional: no data.
        const std::string_view len = data.substr(1);
        if (len.size() > 1 || (len.size() == 1 && (len[0] < '0' || len[0] > '8')))
            return "the remote frame's length is not 0 to 8";
        return nullptr;
    }
    std::uint8_t n = 0;
    if (const char* problem = parse_hex_bytes(data, 8, p.frame.data, n)) return problem;
    p.frame.id = error_frame ? 0 : v;
    p.frame.extended = id.size() == 8;
    p.frame.dlc = n;
    p.keep = !error_frame;
    return nullptr;
}

const char* parse_line(std::string_view line, Parsed& p) {
    std::string_view fields[4];
    std::size_t count = 0;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        if (i == line.size()) break;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (count == 4) return "more than a time, an interface, a frame and a direction";
        fields[count++] = line.substr(start, i - start);
    }
    if (count < 3) return "expected '(SECONDS.USECS) INTERFACE ID#DATA'";
    if (count == 4 && fields[3] != "R" && fields[3] != "T")
        return "the field after the frame is not a direction, R or T";
    if (const char* problem = parse_time(fields[0], p.time_us)) return problem;
    if (fields[1].size() > 15) return "the interface name is longer than 15 characters";
    p.interface = fields[1];
    return parse_frame(fields[2], p);
}

}  // namespace

Drive parse_candump(const std::string& content, const std::string& source_name) {
    Drive drive;
    text::LineReader lines(content);
    std::string_view line;
    std::size_t number = 0, previous_line = 0, frames = 0;
    std::uint64_t first_us = 0, last_us = 0;
    const auto max_span_us = static_cast<std::uint64_t>(kMaxDriveSpanS * 1e6);
    while (lines.next(line, number)) {
        const std::string_view row = text::trim(line);
        if (row.empty() || row.front() == '#') continue;
        const std::string at = source_name + ":" + std::to_string(number);
        Parsed p;
        if (const char* problem = parse_line(row, p))
            throw InputError(at + ": " + problem + " in " + text::quote(row));
        if (frames == 0) {
            first_us = p.time_us;
        } else if (p.time_us < last_us) {
            throw InputError(at + ": the time " + text::quote(row.substr(0, row.find(')') + 1)) +
                             " goes back from the previous line's (line " + std::to_string(previous_line) +
                             ")");
        }
        if (p.time_us - first_us > max_span_us)
            throw InputError(at + ": the time is more than 24 h after the first line's");
        last_us = p.time_us;
        previous_line = number;
        ++frames;
        ++drive.can_lines;
        if (!p.keep) continue;
        const j1939::Pgn pgn = j1939::pgn_of(p.frame);
        if (pgn.j1939 && pgn.id.pgn == j1939::kPgnCcvs1) {
            ++drive.speed_frames;
            if (drive.bus_interface.empty()) drive.bus_interface = std::string(p.interface);
        } else if (pgn.j1939 && pgn.id.pgn == j1939::kPgnVw) {
            ++drive.load_frames;
        }
        drive.bus.push_back({p.time_us - first_us, p.frame});
    }
    if (frames == 0) throw InputError(source_name + ": no frames (the log is empty)");
    if (drive.speed_frames == 0)
        throw InputError(source_name +
                         ": no CCVS1 frame (PGN 65265, 0x18FEF1xx): no vehicle speed to replay");
    // The replay ends after the last line's time, whatever its frame.
    drive.bus_end_us = last_us - first_us;
    drive.bus_start_us = first_us;
    drive.has_loads = drive.load_frames > 0;
    return drive;
}

Drive read_candump_file(const std::string& path) {
    return parse_candump(text::read_file(path), path);
}

std::string candump_line(std::uint64_t time_us, const std::string& interface, const CanFrame& f) {
    char head[64];
    std::snprintf(head, sizeof head, "(%010llu.%06llu) ", static_cast<unsigned long long>(time_us / 1000000u),
                  static_cast<unsigned long long>(time_us % 1000000u));
    char id[16];
    if (f.extended)
        std::snprintf(id, sizeof id, "%08X#", static_cast<unsigned>(f.id & kCanExtendedIdMask));
    else
        std::snprintf(id, sizeof id, "%03X#", static_cast<unsigned>(f.id & kCanStandardIdMask));
    std::string line = head + interface + " " + id;
    for (int i = 0; i < f.dlc && i < 8; ++i) {
        char b[3];
        std::snprintf(b, sizeof b, "%02X", static_cast<unsigned>(f.data[i]));
        line += b;
    }
    line += '\n';
    return line;
}

void write_candump(OutputFile& file, const std::vector<BusFrame>& frames, std::uint64_t start_us,
                   const std::string& interface) {
    for (const BusFrame& b : frames)
        file.print("%s", candump_line(start_us + b.time_us, interface, b.frame).c_str());
    file.close();
}

}  // namespace halftruck::host
