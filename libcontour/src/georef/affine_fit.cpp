#include "affine_fit.hpp"

#include "hartley_normalisation.hpp"

#include <Eigen/QR>

namespace contour::georef::detail {

Result<Eigen::Matrix3d> fit_affine(std::span<const Vec2> pixels, std::span<const Vec2> st)
{
    const Normalised from = hartley_normalise(pixels);
    const auto n = static_cast<Eigen::Index>(pixels.size());
    Eigen::MatrixX3d design(n, 3);
    Eigen::MatrixX2d target(n, 2);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Vec2& p = from.points[static_cast<size_t>(i)];
        design.row(i) << p.x(), p.y(), 1.0;
        target.row(i) = st[static_cast<size_t>(i)].transpose();
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixX3d> qr(design);
    if (qr.rank() < 3) return Status::error(Errc::numerical, "the affine fit is rank deficient");
    const Eigen::Matrix<double, 3, 2> solution = qr.solve(target);
    Eigen::Matrix3d normalised = Eigen::Matrix3d::Identity();
    normalised.topRows<2>() = solution.transpose();
    return Eigen::Matrix3d(normalised * from.transform);
}

}  // namespace contour::georef::detail
