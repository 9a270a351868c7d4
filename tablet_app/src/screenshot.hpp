// The frame just rendered (the back buffer, before the swap) as a PNG file.
#pragma once

#include "contour/status.hpp"

#include <string>

namespace contour::tablet {

Status write_screenshot(const std::string& path, int width, int height);

}  // namespace contour::tablet
