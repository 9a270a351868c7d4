#include "contour/synth/body.hpp"

#include <Eigen/LU>

#include <cmath>

namespace contour::synth {
namespace {

constexpr int kNewtonSteps = 50;
constexpr int kLagrangeSteps = 30;
constexpr int kBacktracks = 20;

// Newton along the gradient; the value is close to a signed distance, so a
// few steps reach the surface.
Vec3 newton_onto_surface(const Body& body, Vec3 point, double tolerance)
{
    for (int step = 0; step < kNewtonSteps; ++step) {
        const double value = body.value(point);
        if (std::abs(value) <= tolerance) break;
        const Vec3 gradient = body.gradient(point);
        const double squared = gradient.squaredNorm();
        if (!(squared > 0.0) || !std::isfinite(squared)) break;
        point -= (value / squared) * gradient;
    }
    return point;
}

// Central differences of the gradient: Body exposes no second derivatives.
Eigen::Matrix3d hessian(const Body& body, const Vec3& point, double step)
{
    Eigen::Matrix3d h;
    for (int axis = 0; axis < 3; ++axis) {
        Vec3 forward = point, backward = point;
        forward[axis] += step;
        backward[axis] -= step;
        h.col(axis) = (body.gradient(forward) - body.gradient(backward)) / (forward[axis] - backward[axis]);
    }
    return 0.5 * (h + h.transpose());
}

// The conditions for the nearest point: x - p + lambda grad f(x) = 0, f(x) = 0.
Eigen::Vector4d lagrange_residual(const Body& body, const Vec3& point, const Vec3& x, double lambda)
{
    Eigen::Vector4d r;
    r.head<3>() = x - point + lambda * body.gradient(x);
    r[3] = body.value(x);
    return r;
}

}  // namespace

Vec3 project_to_surface(const Body& body, const Vec3& point)
{
    const double size = body.bounds().diagonal().norm();
    const double tolerance = 1e-10 * size;
    Vec3 newton_foot = newton_onto_surface(body, point, tolerance);
    // The Newton foot is not the nearest point on a curved surface: solve the
    // Lagrange conditions from it by Newton's method, with backtracking.
    Vec3 x = newton_foot;
    const Vec3 g0 = body.gradient(x);
    if (!(g0.squaredNorm() > 0.0)) return newton_foot;
    double lambda = (point - x).dot(g0) / g0.squaredNorm();
    Eigen::Vector4d residual = lagrange_residual(body, point, x, lambda);
    for (int step = 0; step < kLagrangeSteps && residual.norm() > tolerance; ++step) {
        Eigen::Matrix4d jacobian = Eigen::Matrix4d::Zero();
        const Vec3 g = body.gradient(x);
        jacobian.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() + lambda * hessian(body, x, 1e-5 * size);
        jacobian.topRightCorner<3, 1>() = g;
        jacobian.bottomLeftCorner<1, 3>() = g.transpose();
        const Eigen::Vector4d delta = -jacobian.partialPivLu().solve(residual);
        if (!delta.allFinite()) break;
        bool improved = false;
        double fraction = 1.0;
        for (int backtrack = 0; backtrack < kBacktracks && !improved; ++backtrack, fraction *= 0.5) {
            const Vec3 x_next = x + fraction * delta.head<3>();
            const double lambda_next = lambda + fraction * delta[3];
            const Eigen::Vector4d next = lagrange_residual(body, point, x_next, lambda_next);
            if (next.norm() < residual.norm()) {
                x = x_next;
                lambda = lambda_next;
                residual = next;
                improved = true;
            }
        }
        if (!improved) break;
    }
    const Vec3 foot = newton_onto_surface(body, x, tolerance);
    // A critical point of the distance that is farther than the Newton foot
    // (the far side of a thin body) is not the answer.
    return (point - foot).norm() <= (point - newton_foot).norm() ? foot : newton_foot;
}

double distance_to_surface(const Body& body, const Vec3& point)
{
    return (point - project_to_surface(body, point)).norm();
}

}  // namespace contour::synth
