#pragma once

#include <string>
#include <vector>

namespace contour::cli {

// `contour vectorize`: a photographed sketch to LINES.csv. Returns the exit code.
int run_vectorize_command(const std::vector<std::string>& args);

}  // namespace contour::cli
