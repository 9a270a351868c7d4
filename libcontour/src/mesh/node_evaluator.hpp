// Clipped field values at grid nodes, evaluated in batches through ScalarField::values().
#pragma once

#include "contour/model/scalar_field.hpp"
#include "contour/status.hpp"
#include "isosurface_grid.hpp"
#include "progress_reporter.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace contour::detail {

class NodeEvaluator {
public:
    NodeEvaluator(const ScalarField& field, const IsosurfaceGrid& grid, size_t batch_size,
                  const ProgressReporter& progress);

    // out[n] = clipped value at node keys[n]. Nodes outside the region need no field value.
    // Reports progress after every batch (fraction of `keys` done).
    Status evaluate(std::span<const uint64_t> keys, std::span<double> out);

    int64_t evaluations() const { return evaluations_; }
    int64_t batches() const { return batches_; }

private:
    Status flush(std::span<double> out);

    const ScalarField& field_;
    const IsosurfaceGrid& grid_;
    size_t batch_size_;
    const ProgressReporter& progress_;
    std::vector<Vec3> points_;
    std::vector<double> distances_;
    std::vector<size_t> slots_;  // where each batched point's value goes in `out`
    std::vector<double> values_;
    int64_t evaluations_ = 0;
    int64_t batches_ = 0;
};

}  // namespace contour::detail
