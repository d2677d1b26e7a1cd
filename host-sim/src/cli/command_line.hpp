// Options of one sub-command: `--name value`, `--name=value` or a bare `--flag`.
// Anything not in the command's table is an error that names it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace halftruck::host {

struct OptionSpec {
    std::string name;  // without the leading dashes
    bool takes_value;  // false for a flag such as --json
    bool repeatable;   // true for --feature
    std::string value_hint;
    std::string help;
};

class ParsedOptions {
public:
    bool has(const std::string& name) const;
    // The value of a single-valued option, if given.
    std::optional<std::string> value(const std::string& name) const;
    const std::vector<std::string>& values(const std::string& name) const;
    // A finite number, or InputError naming the option and the text.
    std::optional<double> number(const std::string& name) const;
    std::map<std::string, std::vector<std::string>> given;
    std::string command;
};

// Throws InputError for an unknown option, a missing value, a value given to a
// flag, a repeated single option, or a stray word.
ParsedOptions parse_options(const std::string& command, const std::vector<OptionSpec>& table,
                            const std::vector<std::string>& args);

std::string options_help(const std::vector<OptionSpec>& table);

}  // namespace halftruck::host
