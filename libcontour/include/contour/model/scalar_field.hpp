// A scalar field f: R^3 -> R whose zero set is the modelled surface.
//
// Negative inside the body, positive outside, gradient pointing outward.
// The RBF interpolant implements it; marching cubes consumes it. Batched
// evaluation lets an implementation vectorise and reuse work per block.
#pragma once

#include "contour/polyline.hpp"

#include <Eigen/Geometry>

#include <span>

namespace contour {

class ScalarField {
public:
    virtual ~ScalarField() = default;

    // Absolute mine-grid coordinates (double); implementations subtract their own origin.
    virtual double value(const Vec3& point) const = 0;

    // values[i] = value(points[i]); points.size() == values.size().
    virtual void values(std::span<const Vec3> points, std::span<double> out) const
    {
        for (size_t i = 0; i < points.size(); ++i) out[i] = value(points[i]);
    }

    // The region the field is meant for (the data's bounds, padded).
    virtual Eigen::AlignedBox3d bounds() const = 0;
};

}  // namespace contour
