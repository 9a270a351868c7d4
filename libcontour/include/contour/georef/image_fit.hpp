// From image pixels (x right, y down, as in LINES.csv) to sketch-plane metres
// (s right, t up, see sketch_frame.hpp): a scale with a reference point, or a
// least-squares fit to control points.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace contour::georef {

// similarity: rotation, uniform scale, translation (4 parameters, >= 2 points);
// affine: 6 parameters, >= 3 points not on a line;
// projective: a homography, 8 parameters, >= 4 points, no 3 of 4 on a line. It
// takes the pixels of a photo taken at an angle directly.
enum class FitModel : int32_t { similarity = 0, affine = 1, projective = 2 };

const char* fit_model_name(FitModel model);
int minimum_control_points(FitModel model);

// A point set whose spread across its main direction is below this fraction of
// the spread along it counts as lying on a line.
inline constexpr double kMinSpreadRatio = 1e-3;

// Control-point pixels and sketch metres beyond this are refused: no sketch is
// that large, and squares of such numbers in the fits stay far from overflow.
inline constexpr double kMaxFitCoordinate = 1e9;

// The map as a 3x3 matrix on homogeneous pixels: (s, t, w) = H (x, y, 1),
// scaled so that w > 0 on the control points (w = 1 for similarity and affine).
class ImageToSketch {
public:
    ImageToSketch() = default;
    explicit ImageToSketch(const Eigen::Matrix3d& h) : h_(h) {}

    const Eigen::Matrix3d& matrix() const { return h_; }
    // Errc::degenerate for a point on or beyond the projective map's horizon.
    Result<Vec2> apply(const Vec2& pixel) const;
    // Errc::degenerate when the map is singular or st has no pixel in front of the camera.
    Result<Vec2> invert(const Vec2& st) const;

private:
    Eigen::Matrix3d h_ = Eigen::Matrix3d::Identity();
};

// s = s0 + m (x - x0), t = t0 - m (y - y0): the sketch's axes are the image's.
// Errc::invalid_argument for a non-positive or non-finite scale or non-finite points.
Result<ImageToSketch> scale_transform(double metres_per_pixel, const Vec2& reference_pixel, const Vec2& reference_st);

// metres / |b - a|: a drawn scale bar. Errc::invalid_argument for non-finite
// values, a non-positive length, or ends less than one pixel apart.
Result<double> scale_from_bar(const Vec2& a, const Vec2& b, double metres);

struct ControlPoint {
    Vec2 pixel = Vec2::Zero();
    Vec2 st = Vec2::Zero();  // the surveyed point in sketch-plane metres
};

struct ImageFit {
    ImageToSketch transform;
    std::vector<double> residuals;  // per control point: |fitted - surveyed| in metres
    double rms = 0.0;
    int redundancy = 0;  // control-point coordinates beyond the model's parameters: 0 = residuals prove nothing
};

// Least squares in sketch metres. Errors (Errc::degenerate unless said):
// fewer points than minimum_control_points (Errc::invalid_argument), repeated
// pixels, pixels or surveyed points on a line (affine, projective) or all in one
// spot (similarity), 3 of 4 projective points on a line, a similarity that would
// have to mirror the sketch, a projective fit whose horizon crosses the points,
// a singular solve (Errc::numerical), non-finite input or coordinates beyond
// kMaxFitCoordinate (Errc::invalid_argument).
Result<ImageFit> fit_image_to_sketch(std::span<const ControlPoint> points, FitModel model);

}  // namespace contour::georef
