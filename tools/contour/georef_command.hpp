#pragma once

#include <string>
#include <vector>

namespace contour::cli {

// `contour georef`: a sketch's LINES.csv to mine-grid P.csv. Returns the exit code.
int run_georef_command(const std::vector<std::string>& args);

}  // namespace contour::cli
