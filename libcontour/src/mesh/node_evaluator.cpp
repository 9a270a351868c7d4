#include "node_evaluator.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace contour::detail {

NodeEvaluator::NodeEvaluator(const ScalarField& field, const IsosurfaceGrid& grid, size_t batch_size,
                             const ProgressReporter& progress)
    : field_(field), grid_(grid), batch_size_(batch_size), progress_(progress)
{
    points_.reserve(batch_size_);
    distances_.reserve(batch_size_);
    slots_.reserve(batch_size_);
    values_.resize(batch_size_);
}

Status NodeEvaluator::evaluate(std::span<const uint64_t> keys, std::span<double> out)
{
    for (size_t n = 0; n < keys.size(); ++n) {
        const std::array<int64_t, 3> index = IsosurfaceGrid::node_index(keys[n]);
        const Vec3 p = grid_.node_position(index[0], index[1], index[2]);
        const double distance = grid_.region_distance(p);
        if (distance > 0) {
            out[n] = distance;
            continue;
        }
        points_.push_back(p);
        distances_.push_back(distance);
        slots_.push_back(n);
        if (points_.size() == batch_size_) {
            CT_RETURN_IF_ERROR(flush(out));
            CT_RETURN_IF_ERROR(progress_.report(static_cast<double>(n + 1) / static_cast<double>(keys.size())));
        }
    }
    if (!points_.empty()) CT_RETURN_IF_ERROR(flush(out));
    return progress_.report(1.0);
}

Status NodeEvaluator::flush(std::span<double> out)
{
    const size_t count = points_.size();
    field_.values(std::span<const Vec3>(points_.data(), count), std::span<double>(values_.data(), count));
    evaluations_ += static_cast<int64_t>(count);
    ++batches_;
    for (size_t b = 0; b < count; ++b) {
        if (!std::isfinite(values_[b])) {
            char where[160];
            std::snprintf(where, sizeof where, "the field is not finite at (%.3f, %.3f, %.3f)", points_[b].x(),
                          points_[b].y(), points_[b].z());
            return Status::error(Errc::numerical, where);
        }
        out[slots_[b]] = IsosurfaceGrid::clipped(values_[b], distances_[b]);
    }
    points_.clear();
    distances_.clear();
    slots_.clear();
    return Status::success();
}

}  // namespace contour::detail
