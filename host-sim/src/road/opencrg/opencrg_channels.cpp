#include "road/opencrg/opencrg_channels.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "io/input_text.hpp"

namespace halftruck::host::crg {
namespace {

// Lower case with runs of blanks as one space, for matching channel names.
std::string normalized(std::string_view s) {
    std::string n;
    for (char c : text::trim(s)) {
        const bool blank = c == ' ' || c == '\t';
        if (blank && !n.empty() && n.back() == ' ') continue;
        n += blank ? ' ' : c;
    }
    return lower_case(n);
}

struct Parser {
    const std::string& source;
    ChannelDefs defs;
    std::size_t phi_line = 0, slope_line = 0, bank_line = 0, x_line = 0, y_line = 0;

    [[noreturn]] void fail(std::size_t line, const std::string& what) const {
        fail_at(source, line, "$KD_DEFINITION: " + what);
    }

    void format(const HeaderLine& l) {
        if (defs.format_line)
            fail(l.number,
                 "a second '#:' format line (the first is line " + std::to_string(defs.format_line) + ")");
        const std::string_view code = text::trim(l.text.substr(2));
        if (code != "LRFI" && code != "LDFI" && code != "KRBI" && code != "KDBI")
            fail(l.number,
                 "unknown format code " + text::quote(code) + " (expected LRFI, LDFI, KRBI or KDBI)");
        defs.format = std::string(code);
        defs.format_line = l.number;
    }

    void u_channel(const HeaderLine& l) {
        if (defs.u)
            fail(l.number, "a second 'U:' channel (the first is line " + std::to_string(defs.u->line) + ")");
        std::vector<std::string_view> f;
        std::string_view rest = l.text.substr(2);
        for (std::size_t comma; (comma = rest.find(',')) != std::string_view::npos;
             rest.remove_prefix(comma + 1))
            f.push_back(text::trim(rest.substr(0, comma)));
        f.push_back(text::trim(rest));
        const std::string name = normalized(f[0]);
        if ((name != "reference line u" && name != "reference line x") || f.size() < 2 ||
            lower_case(f[1]) != "m" || f.size() > 4)
            fail(l.number, text::quote(l.text) + ": expected 'U:reference line u,m[,START[,INCREMENT]]'");
        UChannel u{l.number, std::nullopt, std::nullopt, name == "reference line x"};
        for (std::size_t i = 2; i < f.size(); ++i) {
            if (f[i].empty()) continue;
            double v = 0.0;
            if (const char* problem = text::parse_number(f[i], v))
                fail(l.number, "U:reference line u: " + text::quote(f[i]) + " " + problem);
            if (i == 3 && !(v > 0.0 && v <= 1e3))
                fail(l.number, "U:reference line u: increment " + text::quote(f[i]) +
                                   " must be greater than zero and at most 1000 m");
            (i == 2 ? u.start : u.increment) = v;
        }
        defs.u = u;
    }

    void reference_channel(const HeaderLine& l, const std::string& name, std::string_view unit) {
        struct Known {
            const char* name;
            const char* unit;
            std::optional<std::size_t> ChannelDefs::*index;
            std::size_t Parser::*line;
        };
        static const Known kKnown[] = {
            {"reference line phi", "rad", &ChannelDefs::phi, &Parser::phi_line},
            {"reference line slope", "m/m", &ChannelDefs::slope, &Parser::slope_line},
            {"reference line banking", "m/m", &ChannelDefs::bank, &Parser::bank_line},
            {"reference line x", "m", &ChannelDefs::x, &Parser::x_line},
            {"reference line y", "m", &ChannelDefs::y, &Parser::y_line}};
        for (const Known& k : kKnown) {
            if (name != k.name) continue;
            if (lower_case(unit) != k.unit)
                fail(l.number, "D:" + name + ": unit " + text::quote(unit) + ", expected '" + k.unit + "'");
            if (this->*(k.line))
                fail(l.number, "D:" + name + " is defined twice (also on line " +
                                   std::to_string(this->*(k.line)) + ")");
            this->*(k.line) = l.number;
            defs.*(k.index) = defs.channels;
            return;
        }
        fail(l.number,
             text::quote(l.text) +
                 ": reference line channels other than phi, slope, banking, x and y are not supported");
    }

    void long_section(const HeaderLine& l, const std::string& name, std::string_view unit) {
        if (lower_case(unit) != "m")
            fail(l.number, text::quote(l.text) + ": the unit of a long section must be 'm'");
        std::string_view rest = std::string_view(name).substr(std::string_view("long section").size());
        rest = text::trim(rest);
        const bool by_position = rest.substr(0, 4) == "at v";
        if (by_position) {
            rest = text::trim(rest.substr(4));
            if (rest.empty() || rest.front() != '=')
                fail(l.number, text::quote(l.text) + ": expected 'D:long section at v = X,m'");
            rest = text::trim(rest.substr(1));
        }
        if (!defs.sections.empty() && by_position != defs.by_position)
            fail(l.number, text::quote(l.text) +
                               ": long sections must be given all by number ('long section N') "
                               "or all by position ('long section at v = X'), not mixed");
        double key = 0.0;
        if (const char* problem = text::parse_number(rest, key))
            fail(l.number, text::quote(l.text) + ": " + text::quote(rest) + " " + problem);
        if (by_position && !(std::fabs(key) <= 1e5))
            fail(l.number, text::quote(l.text) + ": v is beyond +-100 km");
        if (!by_position && !(key >= 1.0 && key <= 1e9 && key == std::floor(key)))
            fail(l.number, text::quote(l.text) + ": a long section number must be a whole number from 1");
        defs.by_position = by_position;
        defs.sections.push_back({key, defs.channels, l.number});
    }

    void data_channel(const HeaderLine& l) {
        const std::string_view body = l.text.substr(2);
        const std::size_t comma = body.find(',');
        if (comma == std::string_view::npos) fail(l.number, text::quote(l.text) + ": expected 'D:NAME,UNIT'");
        const std::string name = normalized(body.substr(0, comma));
        const std::string_view unit = text::trim(body.substr(comma + 1));
        if (name.rfind("long section", 0) == 0)
            long_section(l, name, unit);
        else if (name.rfind("reference line", 0) == 0)
            reference_channel(l, name, unit);
        // Any other channel (friction, colour, ...) holds no elevation: counted only.
        ++defs.channels;
    }

    void check_numbers(const Block& block) const {
        std::vector<LongSection> s = defs.sections;
        std::sort(s.begin(), s.end(),
                  [](const LongSection& a, const LongSection& b) { return a.key < b.key; });
        for (std::size_t i = 0; i < s.size(); ++i) {
            if (i > 0 && s[i].key == s[i - 1].key)
                fail(s[i].line, "long section " + text::format_number(s[i].key) +
                                    " is defined twice (also on line " + std::to_string(s[i - 1].line) + ")");
            if (s[i].key != static_cast<double>(i + 1))
                fail(block.line, "long sections are numbered 1 to " + std::to_string(s.size()) +
                                     ", but number " + std::to_string(i + 1) + " is missing");
        }
    }
};

}  // namespace

ChannelDefs parse_channels(const Block& block, const std::string& source) {
    Parser p{source, {}};
    for (const HeaderLine& l : block.lines) {
        const std::string_view tag = l.text.substr(0, 2);
        if (tag == "#:")
            p.format(l);
        else if (tag == "U:" || tag == "u:")
            p.u_channel(l);
        else if (tag == "D:" || tag == "d:")
            p.data_channel(l);
        else
            p.fail(l.number, "expected a '#:', 'U:' or 'D:' line, got " + text::quote(l.text));
    }
    if (!p.defs.format_line) p.fail(block.line, "no '#:' format line (LRFI, LDFI, KRBI or KDBI)");
    if (p.defs.sections.size() < 2)
        p.fail(block.line, "needs at least two 'D:long section' channels, found " +
                               std::to_string(p.defs.sections.size()));
    if (!p.defs.by_position) p.check_numbers(block);
    if (p.x_line && !p.y_line)
        p.fail(p.x_line, "D:reference line x needs a 'D:reference line y' channel too");
    if (p.y_line && !p.x_line)
        p.fail(p.y_line, "D:reference line y needs a 'D:reference line x' channel too");
    if (p.x_line && p.phi_line)
        p.fail(p.phi_line,
               "the reference line is given both by its heading (phi) and by its points (x, y, line " +
                   std::to_string(p.x_line) + "); give one");
    return p.defs;
}

}  // namespace halftruck::host::crg
