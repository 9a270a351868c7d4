#include "point_set_checks.hpp"

#include "contour/georef/image_fit.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

namespace contour::georef::detail {

Spread point_spread(std::span<const Vec2> points)
{
    if (points.empty()) return {};
    Vec2 mean = Vec2::Zero();
    for (const Vec2& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
    for (const Vec2& p : points) covariance += (p - mean) * (p - mean).transpose();
    covariance /= static_cast<double>(points.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
    const Vec2 lambda = solver.eigenvalues().cwiseMax(0.0);  // ascending
    return {std::sqrt(lambda(1)), std::sqrt(lambda(0))};
}

namespace {

// Below this a spread is rounding noise on the coordinates, not a distance.
double noise_floor(std::span<const Vec2> points)
{
    double largest = 0.0;
    for (const Vec2& p : points) largest = std::max(largest, p.cwiseAbs().maxCoeff());
    return 1e-12 * std::max(1.0, largest);
}

}  // namespace

Status check_not_one_spot(std::span<const Vec2> points, const char* what)
{
    if (point_spread(points).along <= noise_floor(points))
        return Status::error(Errc::degenerate, std::string("the control points' ") + what + " all lie in one spot");
    return Status::success();
}

Status check_not_on_a_line(std::span<const Vec2> points, const char* what)
{
    CT_RETURN_IF_ERROR(check_not_one_spot(points, what));
    const Spread spread = point_spread(points);
    if (spread.across < kMinSpreadRatio * spread.along)
        return Status::error(Errc::degenerate, std::string("the control points' ") + what +
                                                   " lie on a line: this fit needs points spread in two directions");
    return Status::success();
}

Status check_no_three_on_a_line(std::span<const Vec2> points, const char* what)
{
    const size_t n = points.size();
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j)
            for (size_t k = j + 1; k < n; ++k) {
                const Vec2 triple[] = {points[i], points[j], points[k]};
                const Spread spread = point_spread(triple);
                if (spread.across < kMinSpreadRatio * spread.along)
                    return Status::error(Errc::degenerate,
                                         std::string("control points ") + std::to_string(i + 1) + ", " +
                                             std::to_string(j + 1) + " and " + std::to_string(k + 1) + ": their " +
                                             what +
                                             " lie on a line (a projective fit from 4 points needs no 3 on a line)");
            }
    return Status::success();
}

}  // namespace contour::georef::detail
