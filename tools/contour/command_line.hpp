// A small parser for `--name value` options: every subcommand declares the
// options it takes, so that a typo is an error rather than silently ignored.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace contour::cli {

struct ParsedOptions {
    std::map<std::string, std::string> values;
    bool help = false;
    std::string error;  // empty when parsing succeeded

    bool has(const std::string& name) const { return values.count(name) != 0; }
    const std::string& get(const std::string& name) const { return values.at(name); }
};

// args excludes the program and subcommand names.
ParsedOptions parse_options(const std::vector<std::string>& args, const std::set<std::string>& known,
                            const std::set<std::string>& required);

// Parses a finite, positive number; false when text is not one.
bool parse_positive(const std::string& text, double& value);

}  // namespace contour::cli
