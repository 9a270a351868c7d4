// Marching cubes that evaluates the field only near its zero set.
//
// 1. An octree over the grid: the coarsest level is sampled everywhere; a cell is refined only
//    if its corners change sign or min |f(corner)| <= L * (half its diagonal), i.e. a zero may
//    lie inside given the Lipschitz bound L (every point of a cube is within half a diagonal
//    of a corner). A child is tested first on bounds from its parent's corners
//    (|f(x)| >= |f(c)| - L |x - c|): only children the bounds cannot reject are evaluated.
// 2. The finest level, in cells two fine cells wide: marching cubes sees only the signs of
//    nodes, and the bound |f(x) - f(c)| <= L |x - c| proves the sign of most inner nodes from
//    the cell's corners; only the others are evaluated, then the fine cells whose node signs
//    differ, which are exactly the crossing cells, get their remaining corners.
// 3. The surface walk: a crossing cell whose face changes sign has a crossing neighbour across
//    it; neighbours missed because L was too small are added until the surface closes.
// With a true bound no crossing cell is missed, and the result equals the full grid's.
#pragma once

#include "contour/status.hpp"
#include "isosurface_builder.hpp"
#include "node_evaluator.hpp"

namespace contour::detail {

struct NarrowBandSettings {
    double lipschitz = 0;  // <= 0: estimate from the coarsest level
    double lipschitz_safety = 2.0;
    int64_t max_nodes = 0;  // stored node values allowed before Errc::out_of_memory
    size_t max_bytes = 0;   // and the memory they may take
};

struct NarrowBandResult {
    double lipschitz = 0;
    int64_t crossing_cells = 0;
    int64_t followed_cells = 0;
};

Result<NarrowBandResult> sample_narrow_band(const IsosurfaceGrid& grid, const NarrowBandSettings& settings,
                                            NodeEvaluator& evaluator, ProgressReporter& progress,
                                            IsosurfaceBuilder& builder);

}  // namespace contour::detail
