// A picture of the model without a GPU: an orthographic z-buffer rasteriser
// with flat shading, the mesh seen from above (plan, north up) and obliquely
// from the south-east, side by side on a dark background.
#pragma once

#include "contour/image.hpp"
#include "contour/mesh.hpp"
#include "contour/status.hpp"

#include <cstdint>

namespace contour::demo {

// bgr8, width x height, each view in one half. Errc::invalid_argument for an
// empty mesh, a size below 64 x 32 or above kMaxImageSide, or a mesh without extent.
Result<Image> render_mesh(const Mesh& mesh, int32_t width = 1200, int32_t height = 600);

}  // namespace contour::demo
