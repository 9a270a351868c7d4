#include "contour/georef/image_fit.hpp"

#include "affine_fit.hpp"
#include "point_set_checks.hpp"
#include "projective_fit.hpp"
#include "similarity_fit.hpp"

#include <Eigen/LU>

#include <cmath>
#include <string>

namespace contour::georef {
namespace {

// Beyond this many control points the O(n^3) triple check and the report make no sense.
constexpr size_t kMaxControlPoints = 10000;

int parameter_count(FitModel model)
{
    switch (model) {
        case FitModel::similarity:
            return 4;
        case FitModel::affine:
            return 6;
        case FitModel::projective:
            return 8;
    }
    return 0;
}

Status check_input(std::span<const ControlPoint> points, FitModel model)
{
    if (parameter_count(model) == 0) return Status::error(Errc::invalid_argument, "unknown fit model");
    const auto needed = static_cast<size_t>(minimum_control_points(model));
    if (points.size() < needed)
        return Status::error(Errc::invalid_argument, std::string("a ") + fit_model_name(model) +
                                                         " fit needs at least " + std::to_string(needed) +
                                                         " control points, got " + std::to_string(points.size()));
    if (points.size() > kMaxControlPoints)
        return Status::error(Errc::invalid_argument,
                             "more than " + std::to_string(kMaxControlPoints) + " control points");
    for (size_t i = 0; i < points.size(); ++i) {
        if (!points[i].pixel.allFinite() || !points[i].st.allFinite())
            return Status::error(Errc::invalid_argument, "control point " + std::to_string(i + 1) + " is not finite");
        if (points[i].pixel.cwiseAbs().maxCoeff() > kMaxFitCoordinate ||
            points[i].st.cwiseAbs().maxCoeff() > kMaxFitCoordinate)
            return Status::error(Errc::invalid_argument,
                                 "control point " + std::to_string(i + 1) + " lies beyond 1e9 pixels or metres");
        for (size_t j = 0; j < i; ++j)
            if (points[j].pixel == points[i].pixel)
                return Status::error(Errc::degenerate, "control points " + std::to_string(j + 1) + " and " +
                                                           std::to_string(i + 1) + " share one pixel");
    }
    return Status::success();
}

}  // namespace

const char* fit_model_name(FitModel model)
{
    switch (model) {
        case FitModel::similarity:
            return "similarity";
        case FitModel::affine:
            return "affine";
        case FitModel::projective:
            return "projective";
    }
    return "unknown";
}

int minimum_control_points(FitModel model)
{
    return (parameter_count(model) + 1) / 2;
}

Result<Vec2> ImageToSketch::apply(const Vec2& pixel) const
{
    const Eigen::Vector3d q = h_ * Eigen::Vector3d(pixel.x(), pixel.y(), 1.0);
    if (!(q.z() > 0.0) || !q.allFinite())
        return Status::error(Errc::degenerate, "the point lies on or beyond the horizon of the projective fit");
    return Vec2(q.head<2>() / q.z());
}

Result<Vec2> ImageToSketch::invert(const Vec2& st) const
{
    Eigen::Matrix3d inverse;
    bool invertible = false;
    h_.computeInverseWithCheck(inverse, invertible);
    if (!invertible) return Status::error(Errc::degenerate, "the image-to-sketch map is singular");
    const Eigen::Vector3d p = inverse * Eigen::Vector3d(st.x(), st.y(), 1.0);
    // A pixel in front of the camera maps to w > 0; H^-1 returns it scaled by 1/w, so its sign must match.
    if (!(p.z() > 0.0) || !p.allFinite())
        return Status::error(Errc::degenerate, "the sketch point has no pixel in front of the camera");
    return Vec2(p.head<2>() / p.z());
}

Result<ImageToSketch> scale_transform(double metres_per_pixel, const Vec2& reference_pixel, const Vec2& reference_st)
{
    if (!std::isfinite(metres_per_pixel) || metres_per_pixel <= 0.0)
        return Status::error(Errc::invalid_argument, "metres_per_pixel must be a positive number");
    if (!reference_pixel.allFinite() || !reference_st.allFinite())
        return Status::error(Errc::invalid_argument, "the scale's reference point is not finite");
    const double m = metres_per_pixel;
    Eigen::Matrix3d h;
    h << m, 0.0, reference_st.x() - m * reference_pixel.x(), 0.0, -m, reference_st.y() + m * reference_pixel.y(), 0.0,
        0.0, 1.0;
    return ImageToSketch(h);
}

Result<double> scale_from_bar(const Vec2& a, const Vec2& b, double metres)
{
    if (!a.allFinite() || !b.allFinite() || !std::isfinite(metres))
        return Status::error(Errc::invalid_argument, "the scale bar is not finite");
    if (metres <= 0.0) return Status::error(Errc::invalid_argument, "the scale bar's length must be positive");
    const double pixels = (b - a).norm();
    if (pixels < 1.0) return Status::error(Errc::invalid_argument, "the scale bar's ends are less than a pixel apart");
    return metres / pixels;
}

Result<ImageFit> fit_image_to_sketch(std::span<const ControlPoint> points, FitModel model)
{
    CT_RETURN_IF_ERROR(check_input(points, model));
    std::vector<Vec2> pixels;
    std::vector<Vec2> st;
    for (const ControlPoint& p : points) {
        pixels.push_back(p.pixel);
        st.push_back(p.st);
    }
    Result<Eigen::Matrix3d> matrix = Status::error(Errc::internal, "no fit");
    if (model == FitModel::similarity) {
        CT_RETURN_IF_ERROR(detail::check_not_one_spot(pixels, "pixels"));
        CT_RETURN_IF_ERROR(detail::check_not_one_spot(st, "surveyed points"));
        matrix = detail::fit_similarity(pixels, st);
    } else {
        CT_RETURN_IF_ERROR(detail::check_not_on_a_line(pixels, "pixels"));
        CT_RETURN_IF_ERROR(detail::check_not_on_a_line(st, "surveyed points"));
        if (model == FitModel::affine) {
            matrix = detail::fit_affine(pixels, st);
        } else {
            if (points.size() == 4) {
                CT_RETURN_IF_ERROR(detail::check_no_three_on_a_line(pixels, "pixels"));
                CT_RETURN_IF_ERROR(detail::check_no_three_on_a_line(st, "surveyed points"));
            }
            matrix = detail::fit_projective(pixels, st);
        }
    }
    if (!matrix.ok()) return matrix.status();
    if (!matrix->allFinite()) return Status::error(Errc::numerical, "the fit did not converge to finite values");

    ImageFit fit;
    fit.transform = ImageToSketch(*matrix);
    double sum = 0.0;
    for (const ControlPoint& p : points) {
        CT_ASSIGN_OR_RETURN(const Vec2 mapped, fit.transform.apply(p.pixel));
        fit.residuals.push_back((mapped - p.st).norm());
        sum += fit.residuals.back() * fit.residuals.back();
    }
    fit.rms = std::sqrt(sum / static_cast<double>(points.size()));
    fit.redundancy = 2 * static_cast<int>(points.size()) - parameter_count(model);
    return fit;
}

}  // namespace contour::georef
