// SKETCH.json text for a drift sketch placed by control points, the subset of
// docs/GEOREF.md the demo writes; georef::read_sketch_json reads it back.
#pragma once

#include "contour/georef/georeference.hpp"
#include "contour/status.hpp"

#include <string>

namespace contour::demo {

// Errc::unsupported for a plane sketch or a placement by scale (the demo
// writes neither).
Result<std::string> format_sketch_json(const georef::SketchDescription& sketch);

}  // namespace contour::demo
