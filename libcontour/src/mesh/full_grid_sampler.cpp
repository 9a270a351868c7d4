#include "full_grid_sampler.hpp"

#include <vector>

namespace contour::detail {

Status sample_full_grid(const IsosurfaceGrid& grid, NodeEvaluator& evaluator, ProgressReporter& progress,
                        IsosurfaceBuilder& builder)
{
    const int64_t nx = grid.cells[0] + 1;
    const int64_t ny = grid.cells[1] + 1;
    const int64_t nz = grid.cells[2] + 1;
    const size_t slab = static_cast<size_t>(nx * ny);
    std::vector<uint64_t> keys(slab);
    std::vector<double> below(slab);
    std::vector<double> above(slab);
    for (int64_t k = 0; k < nz; ++k) {
        progress.begin_phase(static_cast<double>(k) / static_cast<double>(nz), static_cast<double>(k + 1) / static_cast<double>(nz));
        for (int64_t j = 0; j < ny; ++j)
            for (int64_t i = 0; i < nx; ++i) keys[static_cast<size_t>(i + nx * j)] = IsosurfaceGrid::node_key(i, j, k);
        CT_RETURN_IF_ERROR(evaluator.evaluate(keys, above));
        if (k > 0) {
            const auto value_at = [&](int64_t i, int64_t j, int64_t kk) {
                const std::vector<double>& layer = kk == k ? above : below;
                return layer[static_cast<size_t>(i + nx * j)];
            };
            for (int64_t j = 0; j + 1 < ny; ++j)
                for (int64_t i = 0; i + 1 < nx; ++i) builder.add_cell(i, j, k - 1, cell_corner_values(i, j, k - 1, 1, value_at));
        }
        std::swap(below, above);
    }
    return Status::success();
}

}  // namespace contour::detail
