// A Body from an implicit function G in local body coordinates. The value is
// G / |grad G|, the first-order distance to the zero set: exactly unit
// gradient on the surface, close to a signed distance near it, and as smooth
// as G. Its exact gradient needs G's Hessian, which Jet<2> supplies.
#pragma once

#include "contour/status.hpp"
#include "contour/synth/body.hpp"
#include "jet.hpp"

#include <cmath>
#include <memory>
#include <utility>

namespace contour::synth::detail {

// The grid box of a local box: the box of its eight transformed corners.
Eigen::AlignedBox3d grid_bounds(const Placement& placement, const Eigen::AlignedBox3d& local);

// Shape provides:
//   template <int O> Jet<O> implicit(const JetPoint<O>& local) const;  // < 0 inside, grad != 0 off the centre
//   Eigen::AlignedBox3d local_bounds() const;
//   double centre_depth() const;  // |value| where grad G vanishes (the centre)
template <class Shape>
class ImplicitBody final : public Body {
public:
    ImplicitBody(Shape shape, const Placement& placement, const char* name)
        : shape_(std::move(shape)),
          origin_(placement.origin),
          rotation_(placement_rotation(placement)),
          bounds_(grid_bounds(placement, shape_.local_bounds())),
          name_(name)
    {
    }

    double value(const Vec3& point) const override
    {
        const Jet<1> g = shape_.implicit(jet_point<1>(local(point)));
        const double slope = g.g.norm();
        if (!regular(g.v, slope)) return singular_value(g.v);
        return g.v / slope;
    }

    Vec3 gradient(const Vec3& point) const override
    {
        const Jet<2> g = shape_.implicit(jet_point<2>(local(point)));
        const double slope = g.g.norm();
        if (!regular(g.v, slope)) return Vec3::Zero();
        // grad(G / |grad G|) = grad G / |grad G| - G * H grad G / |grad G|^3
        const Vec3 local_gradient = g.g / slope - (g.v / (slope * slope * slope)) * (g.h * g.g);
        return rotation_ * local_gradient;
    }

    Eigen::AlignedBox3d bounds() const override { return bounds_; }
    const char* name() const override { return name_; }

private:
    Vec3 local(const Vec3& point) const { return rotation_.transpose() * (point - origin_); }

    static bool regular(double g, double slope) { return std::isfinite(g) && std::isfinite(slope) && slope > 0.0; }

    // Only at a shape's centre (grad G = 0 or 0/0): the sign of G if known, else inside.
    double singular_value(double g) const
    {
        return std::isfinite(g) && g > 0.0 ? shape_.centre_depth() : -shape_.centre_depth();
    }

    Shape shape_;
    Vec3 origin_;
    Eigen::Matrix3d rotation_;
    Eigen::AlignedBox3d bounds_;
    const char* name_;
};

template <class Shape>
Result<std::unique_ptr<Body>> make_implicit_body(Shape shape, const Placement& placement, const char* name)
{
    return Result<std::unique_ptr<Body>>(std::make_unique<ImplicitBody<Shape>>(std::move(shape), placement, name));
}

}  // namespace contour::synth::detail
