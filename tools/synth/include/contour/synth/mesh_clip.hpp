// A mesh cut down to where the data reach: comparisons of a model with a true
// surface are made only inside the data's box, in the frame of the drives
// (along strike, across strike, RL), where an axis-aligned box fits the data.
#pragma once

#include "contour/mesh.hpp"

#include <Eigen/Geometry>

namespace contour::synth {

// The triangles of `mesh` whose three vertices, rotated by `to_frame` from the
// mine grid, lie in `box`; only the vertices they use are kept (same origin).
Mesh clip_to_box(const Mesh& mesh, const Eigen::Matrix3d& to_frame, const Eigen::AlignedBox3d& box);

}  // namespace contour::synth
