#include "similarity_fit.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace contour::georef::detail {

Result<Eigen::Matrix3d> fit_similarity(std::span<const Vec2> pixels, std::span<const Vec2> st)
{
    const auto n = static_cast<Eigen::Index>(pixels.size());
    Eigen::Matrix2Xd from(2, n);
    Eigen::Matrix2Xd to(2, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        from.col(i) = Vec2(pixels[static_cast<size_t>(i)].x(), -pixels[static_cast<size_t>(i)].y());
        to.col(i) = st[static_cast<size_t>(i)];
    }
    // Umeyama forces a rotation; look at the cross-covariance first to see whether a mirror would fit better.
    const Eigen::Matrix2Xd from_centred = from.colwise() - from.rowwise().mean();
    const Eigen::Matrix2Xd to_centred = to.colwise() - to.rowwise().mean();
    const Eigen::Matrix2d cross = to_centred * from_centred.transpose();
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(cross);
    const Vec2& sigma = svd.singularValues();
    if (cross.determinant() < 0.0 && sigma(1) >= kMirrorCheckSpread * sigma(0))
        return Status::error(Errc::degenerate,
                             "the control points show a mirrored sketch: check the sketch kind and view "
                             "(a similarity never mirrors; an affine or projective fit would hide the mistake)");

    // Dynamic sizes: GCC 12 warns falsely (stringop-overread) inside Umeyama's fixed 2-row code.
    const Eigen::MatrixXd similarity = Eigen::umeyama(Eigen::MatrixXd(from), Eigen::MatrixXd(to), true);
    if (!similarity.allFinite() || similarity.topLeftCorner<2, 2>().determinant() <= 0.0)
        return Status::error(Errc::numerical, "the similarity fit is singular");
    const Eigen::Matrix3d flip_y = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
    return Eigen::Matrix3d(Eigen::Matrix3d(similarity) * flip_y);
}

}  // namespace contour::georef::detail
