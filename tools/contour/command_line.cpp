#include "command_line.hpp"

#include <charconv>
#include <cmath>

namespace contour::cli {

ParsedOptions parse_options(const std::vector<std::string>& args, const std::set<std::string>& known,
                            const std::set<std::string>& required)
{
    ParsedOptions parsed;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg == "--help" || arg == "-h") {
            parsed.help = true;
            return parsed;
        }
        if (known.count(arg) == 0) {
            parsed.error = "unknown option '" + arg + "'";
            return parsed;
        }
        if (i + 1 >= args.size()) {
            parsed.error = "option " + arg + " needs a value";
            return parsed;
        }
        if (parsed.has(arg)) {
            parsed.error = "option " + arg + " is given twice";
            return parsed;
        }
        parsed.values[arg] = args[++i];
    }
    for (const std::string& name : required)
        if (!parsed.has(name)) {
            parsed.error = "missing " + name;
            return parsed;
        }
    return parsed;
}

bool parse_positive(const std::string& text, double& value)
{
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end && std::isfinite(value) && value > 0.0;
}

}  // namespace contour::cli
