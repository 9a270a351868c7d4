#pragma once

#include <string>
#include <vector>

namespace contour::cli {

// `contour model`: polylines (and pins) to an oriented mesh. Returns the exit code.
int run_model_command(const std::vector<std::string>& args);

}  // namespace contour::cli
