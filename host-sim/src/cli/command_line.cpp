#include "cli/command_line.hpp"

#include "cli/input_error.hpp"
#include "io/input_text.hpp"

namespace halftruck::host {

bool ParsedOptions::has(const std::string& name) const {
    return given.count(name) != 0;
}

std::optional<std::string> ParsedOptions::value(const std::string& name) const {
    const auto it = given.find(name);
    if (it == given.end() || it->second.empty()) return std::nullopt;
    return it->second.front();
}

const std::vector<std::string>& ParsedOptions::values(const std::string& name) const {
    static const std::vector<std::string> none;
    const auto it = given.find(name);
    return it == given.end() ? none : it->second;
}

std::optional<double> ParsedOptions::number(const std::string& name) const {
    const auto text = value(name);
    if (!text) return std::nullopt;
    double v = 0.0;
    if (const char* problem = text::parse_number(*text, v))
        throw InputError(command + ": --" + name + ": " + text::quote(*text) + " " + problem);
    return v;
}

ParsedOptions parse_options(const std::string& command, const std::vector<OptionSpec>& table,
                            const std::vector<std::string>& args) {
    ParsedOptions parsed;
    parsed.command = command;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
            throw InputError(command + ": unexpected argument '" + arg +
                             "' (options start with --; see 'halftruck " + command + " --help')");
        }
        std::string name = arg.substr(2);
        std::optional<std::string> inline_value;
        const auto eq = name.find('=');
        if (eq != std::string::npos) {
            inline_value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        const OptionSpec* spec = nullptr;
        for (const auto& s : table)
            if (s.name == name) spec = &s;
        if (!spec)
            throw InputError(command + ": unknown option '--" + name + "' (see 'halftruck " + command +
                             " --help')");
        if (!spec->repeatable && parsed.has(name))
            throw InputError(command + ": option '--" + name + "' given twice");
        std::string value;
        if (spec->takes_value) {
            if (inline_value) {
                value = *inline_value;
            } else {
                if (i + 1 >= args.size())
                    throw InputError(command + ": option '--" + name + "' needs a value (" +
                                     spec->value_hint + ")");
                value = args[++i];
            }
        } else if (inline_value) {
            throw InputError(command + ": option '--" + name + "' takes no value");
        }
        parsed.given[name].push_back(value);
    }
    return parsed;
}

std::string options_help(const std::vector<OptionSpec>& table) {
    std::string out;
    for (const auto& s : table) {
        std::string left = "  --" + s.name + (s.takes_value ? " " + s.value_hint : "");
        if (left.size() < 30)
            left.resize(30, ' ');
        else
            left += "  ";
        out += left + s.help + "\n";
    }
    return out;
}

}  // namespace halftruck::host
