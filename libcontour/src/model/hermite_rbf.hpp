// A Hermite-Birkhoff RBF interpolant: the surface through oriented points from
// their positions and normals alone, instead of off-surface points at +-eps.
//
//   f(x) = sum_j a_j phi(x - x_j) - sum_j b_j . grad phi(x - x_j) + p(x),
//
// phi(d) = |d|^3, p linear, with f(x_i) = 0 and grad f(x_i) = g n_i at every
// point: the second sum is b_j . grad_y phi(x - y) at y = x_j, the term the
// gradient functional contributes, which makes the system symmetric. It is
// indefinite (a saddle point with the polynomial), so it is solved by
// PartialPivLU (Eigen's LDLT fails on it, NOTES.md). docs/HERMITE.md compares
// it with the off-surface method. Not wired into RbfModel: a study piece.
#pragma once

#include "contour/model/scalar_field.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <span>
#include <vector>

namespace contour::model_detail {

// phi(d) = |d|^3 and its derivatives with respect to d = x - y.
double hermite_phi(const Vec3& d);
Vec3 hermite_phi_gradient(const Vec3& d);         // 3 |d| d
Eigen::Matrix3d hermite_phi_hessian(const Vec3& d);  // 3 (|d| I + d d^T / |d|), 0 at d = 0

struct HermiteOptions {
    // The dense system has 4 n + 4 unknowns: 1 500 points hold a 290 MB matrix.
    size_t max_points = 1500;
    // A system whose estimated reciprocal condition number is below this is refused.
    double min_rcond = 1e-14;
    // |grad f| asked for at the points (per metre). All values being 0, f scales with it and the
    // zero set does not move; it only sets the field's units.
    double gradient_magnitude = 1;
};

class HermiteRbf final : public ScalarField {
public:
    // points: mine grid; normals: outward, one per point (normalised here). Errors: invalid_argument
    // (sizes differ, no point, NaN, a zero normal), out_of_memory (more than max_points),
    // numerical (singular or ill-conditioned: duplicate points, or a solve that misses its constraints).
    static Result<HermiteRbf> fit(std::span<const Vec3> points, std::span<const Vec3> normals,
                                  const HermiteOptions& options = {});

    // Mine-grid coordinates; values in metres (times gradient_magnitude), gradient per metre.
    double value(const Vec3& point) const override;
    void values(std::span<const Vec3> points, std::span<double> out) const override;
    Vec3 gradient(const Vec3& point) const;
    // The data's box padded by a tenth of its diagonal.
    Eigen::AlignedBox3d bounds() const override { return bounds_; }

    size_t size() const { return cx_.size(); }
    size_t unknowns() const { return 4 * size() + 4; }
    // Eigen's estimate of 1 / cond_1 of the system matrix, in the local frame.
    double rcond() const { return rcond_; }

private:
    // local = (world - origin_) * scale_: centred, diagonal 2, as the off-surface model's frame.
    Vec3 origin_ = Vec3::Zero();
    double scale_ = 1;
    Eigen::AlignedBox3d bounds_;
    // Centres (local) and their weights, as arrays so that evaluation vectorises.
    Eigen::ArrayXd cx_, cy_, cz_, a_, bx_, by_, bz_;
    Eigen::Vector4d poly_ = Eigen::Vector4d::Zero();  // p(x) = poly[0] + poly[1..3] . x (local)
    double rcond_ = 0;

    double local_value(const Vec3& x) const;
    Vec3 local_gradient(const Vec3& x) const;
};

}  // namespace contour::model_detail
