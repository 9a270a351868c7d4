// Marching cubes over every node of the grid, two node slabs at a time (memory grows with one
// slab, not the volume). The reference the narrow band is measured against.
#pragma once

#include "contour/status.hpp"
#include "isosurface_builder.hpp"
#include "node_evaluator.hpp"

namespace contour::detail {

Status sample_full_grid(const IsosurfaceGrid& grid, NodeEvaluator& evaluator, ProgressReporter& progress,
                        IsosurfaceBuilder& builder);

}  // namespace contour::detail
