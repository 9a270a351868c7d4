// The scripted mode's command file: one command a line, '#' starts a comment.
// Parsing is separate from running so that a typo fails before the session starts.
#pragma once

#include "contour/status.hpp"

#include <string>
#include <vector>

namespace contour::tablet {

struct ScriptCommand {
    std::string name;
    std::vector<std::string> words;  // the arguments as written
    std::vector<double> numbers;     // the arguments that are numbers, in order
    int line = 0;
};

// Each command with its argument count; the parser refuses others.
struct ScriptCommandSpec {
    const char* name;
    int arguments;  // -1: any number
    const char* help;
};

const std::vector<ScriptCommandSpec>& script_commands();

// Refuses unknown commands and wrong argument counts, naming the line.
Result<std::vector<ScriptCommand>> parse_script(const std::string& text, const std::string& file_name);

}  // namespace contour::tablet
