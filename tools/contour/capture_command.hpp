// contour capture: one frame from a camera (or the simulated source) to an image file.
#pragma once

#include <string>
#include <vector>

namespace contour::cli {

int run_capture_command(const std::vector<std::string>& args);

}  // namespace contour::cli
