#include "hermite_rbf.hpp"
#include "eigen_index.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace contour::model_detail {
namespace {

using Index = Eigen::Index;

// The interpolation conditions must hold to this fraction of gradient_magnitude after the solve.
constexpr double kMaxRelativeResidual = 1e-7;

bool finite(const Vec3& v)
{
    return v.allFinite();
}

}  // namespace

double hermite_phi(const Vec3& d)
{
    const double r = d.norm();
    return r * r * r;
}

Vec3 hermite_phi_gradient(const Vec3& d)
{
    return 3 * d.norm() * d;
}

Eigen::Matrix3d hermite_phi_hessian(const Vec3& d)
{
    const double r = d.norm();
    // d d^T / r -> 0 as d -> 0: phi is C2 with a zero Hessian at the centre.
    if (r == 0) return Eigen::Matrix3d::Zero();
    return 3 * (r * Eigen::Matrix3d::Identity() + d * d.transpose() / r);
}

Result<HermiteRbf> HermiteRbf::fit(std::span<const Vec3> points, std::span<const Vec3> normals,
                                   const HermiteOptions& options)
{
    if (points.size() != normals.size())
        return Status::error(Errc::invalid_argument, "Hermite RBF: points and normals differ in number");
    if (points.empty()) return Status::error(Errc::invalid_argument, "Hermite RBF: no points");
    if (points.size() > options.max_points)
        return Status::error(Errc::out_of_memory, "Hermite RBF: " + std::to_string(points.size()) +
                                                      " points exceed the dense limit of " +
                                                      std::to_string(options.max_points));
    if (!(options.gradient_magnitude > 0) || !std::isfinite(options.gradient_magnitude))
        return Status::error(Errc::invalid_argument, "Hermite RBF: the gradient magnitude must be positive");
    Eigen::AlignedBox3d box;
    for (size_t i = 0; i < points.size(); ++i) {
        if (!finite(points[i]) || !finite(normals[i]))
            return Status::error(Errc::invalid_argument,
                                 "Hermite RBF: point " + std::to_string(i) + " or its normal is not finite");
        if (!(normals[i].norm() > 0))
            return Status::error(Errc::invalid_argument, "Hermite RBF: normal " + std::to_string(i) + " is zero");
        box.extend(points[i]);
    }

    HermiteRbf rbf;
    const double diagonal = box.diagonal().norm();
    rbf.origin_ = box.center();
    rbf.scale_ = diagonal > 0 ? 2 / diagonal : 1;
    const double pad = 0.1 * std::max(diagonal, 1.0);
    rbf.bounds_ = Eigen::AlignedBox3d(box.min().array() - pad, box.max().array() + pad);

    const size_t n = points.size();
    std::vector<Vec3> local(n), gradients(n);
    for (size_t i = 0; i < n; ++i) {
        local[i] = (points[i] - rbf.origin_) * rbf.scale_;
        gradients[i] = options.gradient_magnitude * normals[i].normalized();
    }

    // Unknowns: a_j (rows [0, n)), b_j (rows n + 3 j ...), the polynomial (last 4). The same order
    // for the conditions: values, gradients, the polynomial's side conditions.
    const Index size = idx(4 * n + 4);
    const Index grad0 = idx(n), poly0 = idx(4 * n);
    Eigen::MatrixXd system = Eigen::MatrixXd::Zero(size, size);
    for (size_t j = 0; j < n; ++j) {
        const Index aj = idx(j), bj = grad0 + idx(3 * j);
        for (size_t i = j; i < n; ++i) {
            const Index ai = idx(i), bi = grad0 + idx(3 * i);
            const Vec3 d = local[i] - local[j];
            const Vec3 g = hermite_phi_gradient(d);
            const Eigen::Matrix3d h = hermite_phi_hessian(d);
            system(ai, aj) = system(aj, ai) = hermite_phi(d);
            // Value at x_i of b_j's term, -grad phi(x_i - x_j); its transpose is the gradient at x_j of
            // a_i's term, grad phi(x_j - x_i) = -grad phi(x_i - x_j).
            system.block<1, 3>(ai, bj) = -g.transpose();
            system.block<3, 1>(bj, ai) = -g;
            // And the other way round (d changes sign, grad phi is odd).
            system.block<1, 3>(aj, bi) = g.transpose();
            system.block<3, 1>(bi, aj) = g;
            system.block<3, 3>(bi, bj) = -h;
            system.block<3, 3>(bj, bi) = -h;
        }
        system(aj, poly0) = system(poly0, aj) = 1;
        system.block<1, 3>(aj, poly0 + 1) = local[j].transpose();
        system.block<3, 1>(poly0 + 1, aj) = local[j];
        system.block<3, 3>(bj, poly0 + 1).setIdentity();
        system.block<3, 3>(poly0 + 1, bj).setIdentity();
    }
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
    for (size_t i = 0; i < n; ++i) rhs.segment<3>(grad0 + idx(3 * i)) = gradients[i];

    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(system);
    rbf.rcond_ = lu.rcond();
    if (!(rbf.rcond_ >= options.min_rcond))
        return Status::error(Errc::numerical, "Hermite RBF: the system is singular or too ill-conditioned to trust "
                                              "(reciprocal condition number " +
                                                  std::to_string(rbf.rcond_) +
                                                  "; duplicate or near-duplicate points?)");
    const Eigen::VectorXd solution = lu.solve(rhs);
    if (!solution.allFinite()) return Status::error(Errc::numerical, "Hermite RBF: the solve gave non-finite weights");

    rbf.cx_.resize(idx(n));
    rbf.cy_.resize(idx(n));
    rbf.cz_.resize(idx(n));
    rbf.a_ = solution.head(idx(n)).array();
    rbf.bx_.resize(idx(n));
    rbf.by_.resize(idx(n));
    rbf.bz_.resize(idx(n));
    for (size_t j = 0; j < n; ++j) {
        rbf.cx_[idx(j)] = local[j].x();
        rbf.cy_[idx(j)] = local[j].y();
        rbf.cz_[idx(j)] = local[j].z();
        rbf.bx_[idx(j)] = solution[grad0 + idx(3 * j)];
        rbf.by_[idx(j)] = solution[grad0 + idx(3 * j) + 1];
        rbf.bz_[idx(j)] = solution[grad0 + idx(3 * j) + 2];
    }
    rbf.poly_ = solution.tail<4>();

    // The conditions themselves: the last word on whether the solve can be trusted.
    double residual = 0;
    for (size_t i = 0; i < n; ++i) {
        residual = std::max(residual, std::abs(rbf.local_value(local[i])));
        residual = std::max(residual, (rbf.local_gradient(local[i]) - gradients[i]).cwiseAbs().maxCoeff());
    }
    if (!(residual <= kMaxRelativeResidual * options.gradient_magnitude))
        return Status::error(Errc::numerical, "Hermite RBF: the solve misses its constraints by " +
                                                  std::to_string(residual / options.gradient_magnitude) +
                                                  " of the gradient magnitude");
    return rbf;
}

double HermiteRbf::local_value(const Vec3& x) const
{
    const Eigen::ArrayXd dx = x.x() - cx_, dy = x.y() - cy_, dz = x.z() - cz_;
    const Eigen::ArrayXd r2 = dx.square() + dy.square() + dz.square();
    // a phi(d) - b . grad phi(d) = r (a r^2 - 3 b . d)
    const double kernel = (r2.sqrt() * (a_ * r2 - 3 * (bx_ * dx + by_ * dy + bz_ * dz))).sum();
    return kernel + poly_[0] + poly_.tail<3>().dot(x);
}

Vec3 HermiteRbf::local_gradient(const Vec3& x) const
{
    const Eigen::ArrayXd dx = x.x() - cx_, dy = x.y() - cy_, dz = x.z() - cz_;
    const Eigen::ArrayXd r = (dx.square() + dy.square() + dz.square()).sqrt();
    const Eigen::ArrayXd inverse_r = (r > 0).select(r.max(std::numeric_limits<double>::min()).inverse(), 0.0);
    // a grad phi(d) - H(d) b = 3 a r d - 3 (r b + d (d . b) / r)
    const Eigen::ArrayXd along = 3 * (a_ * r - (bx_ * dx + by_ * dy + bz_ * dz) * inverse_r);
    const Vec3 kernel((along * dx - 3 * r * bx_).sum(), (along * dy - 3 * r * by_).sum(),
                      (along * dz - 3 * r * bz_).sum());
    return kernel + poly_.tail<3>();
}

double HermiteRbf::value(const Vec3& point) const
{
    return local_value((point - origin_) * scale_) / scale_;
}

void HermiteRbf::values(std::span<const Vec3> points, std::span<double> out) const
{
    for (size_t i = 0; i < points.size(); ++i) out[i] = value(points[i]);
}

Vec3 HermiteRbf::gradient(const Vec3& point) const
{
    return local_gradient((point - origin_) * scale_);
}

}  // namespace contour::model_detail
