#include "projective_fit.hpp"

#include "hartley_normalisation.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>

namespace contour::georef::detail {
namespace {

using Vec9 = Eigen::Matrix<double, 9, 1>;

Eigen::Matrix3d as_matrix(const Vec9& h)
{
    Eigen::Matrix3d m;
    m << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
    return m;
}

// Sum of squared transfer distances; infinity when a point falls on or behind the horizon.
double transfer_cost(const Vec9& h, std::span<const Vec2> from, std::span<const Vec2> to)
{
    double cost = 0.0;
    for (size_t i = 0; i < from.size(); ++i) {
        const Eigen::Vector3d p(from[i].x(), from[i].y(), 1.0);
        const double w = h.segment<3>(6).dot(p);
        if (!(w > 0.0)) return INFINITY;
        cost += (Vec2(h.segment<3>(0).dot(p), h.segment<3>(3).dot(p)) / w - to[i]).squaredNorm();
    }
    return cost;
}

// Levenberg-Marquardt over the 9 entries; the scale freedom is fixed by keeping |h| = 1.
Vec9 refine(Vec9 h, std::span<const Vec2> from, std::span<const Vec2> to)
{
    double cost = transfer_cost(h, from, to);
    double lambda = 1e-3;
    for (int iteration = 0; iteration < 50 && std::isfinite(cost) && cost > 0.0; ++iteration) {
        Eigen::Matrix<double, 9, 9> normal = Eigen::Matrix<double, 9, 9>::Zero();
        Vec9 gradient = Vec9::Zero();
        for (size_t i = 0; i < from.size(); ++i) {
            const Eigen::Vector3d p(from[i].x(), from[i].y(), 1.0);
            const double w = h.segment<3>(6).dot(p);
            const Vec2 mapped(h.segment<3>(0).dot(p) / w, h.segment<3>(3).dot(p) / w);
            const Vec2 r = mapped - to[i];
            Eigen::Matrix<double, 2, 9> jacobian = Eigen::Matrix<double, 2, 9>::Zero();
            jacobian.block<1, 3>(0, 0) = p.transpose() / w;
            jacobian.block<1, 3>(1, 3) = p.transpose() / w;
            jacobian.block<1, 3>(0, 6) = -mapped.x() * p.transpose() / w;
            jacobian.block<1, 3>(1, 6) = -mapped.y() * p.transpose() / w;
            normal += jacobian.transpose() * jacobian;
            gradient += jacobian.transpose() * r;
        }
        bool improved = false;
        while (lambda < 1e12) {
            Eigen::Matrix<double, 9, 9> damped = normal;
            damped.diagonal() += lambda * (normal.diagonal().array() + 1e-12).matrix();
            Vec9 candidate = h - damped.ldlt().solve(gradient);
            candidate.normalize();
            const double candidate_cost = transfer_cost(candidate, from, to);
            if (candidate_cost < cost) {
                improved = cost - candidate_cost > 1e-15 * cost;
                h = candidate;
                cost = candidate_cost;
                lambda = std::max(lambda * 0.1, 1e-12);
                break;
            }
            lambda *= 10.0;
        }
        if (!improved) break;
    }
    return h;
}

}  // namespace

Result<Eigen::Matrix3d> fit_projective(std::span<const Vec2> pixels, std::span<const Vec2> st)
{
    const Normalised from = hartley_normalise(pixels);
    const Normalised to = hartley_normalise(st);
    const auto n = static_cast<Eigen::Index>(pixels.size());
    Eigen::Matrix<double, Eigen::Dynamic, 9> system(2 * n, 9);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Vec2& p = from.points[static_cast<size_t>(i)];
        const Vec2& q = to.points[static_cast<size_t>(i)];
        system.row(2 * i) << 0, 0, 0, -p.x(), -p.y(), -1, q.y() * p.x(), q.y() * p.y(), q.y();
        system.row(2 * i + 1) << p.x(), p.y(), 1, 0, 0, 0, -q.x() * p.x(), -q.x() * p.y(), -q.x();
    }
    // With 4 points the system is 8 x 9: pad with zero rows so that the full V holds the null vector.
    if (system.rows() < 9) {
        system.conservativeResize(9, Eigen::NoChange);
        system.row(8).setZero();
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(system, Eigen::ComputeFullV);
    const Eigen::VectorXd& sigma = svd.singularValues();
    if (!(sigma(7) > 1e-10 * sigma(0)))
        return Status::error(Errc::numerical, "the projective fit is under-determined by these control points");
    Vec9 h = svd.matrixV().col(8);
    // The DLT's sign is arbitrary: choose the one that puts the control points in front (w > 0).
    int in_front = 0;
    for (const Vec2& p : from.points)
        in_front += h.segment<3>(6).dot(Eigen::Vector3d(p.x(), p.y(), 1.0)) > 0.0 ? 1 : -1;
    if (in_front < 0) h = -h;
    if (std::abs(in_front) != static_cast<int>(n))
        return Status::error(Errc::degenerate,
                             "the projective fit folds the sketch: its horizon runs between the "
                             "control points (check for swapped or mistyped points)");
    h = refine(h, from.points, to.points);

    Eigen::Matrix3d result = to.transform.inverse() * as_matrix(h) * from.transform;
    // Scale so that w = 1 at the first control point: positive and of order one at all of them.
    const double w0 = result.row(2).dot(Eigen::Vector3d(pixels[0].x(), pixels[0].y(), 1.0));
    result /= w0;
    return result;
}

}  // namespace contour::georef::detail
