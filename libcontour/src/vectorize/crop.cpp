// OpenCV translation unit (see opencv_bridge.hpp).
#include "crop.hpp"

#include "../opencv_bridge.hpp"
#include "contour/image_io.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

namespace contour::detail {
namespace {

Status check_rectangle(const ImageView& image, const CropRegion& crop)
{
    const int64_t right = int64_t{crop.x} + crop.width;
    const int64_t bottom = int64_t{crop.y} + crop.height;
    if (crop.x < 0 || crop.y < 0 || crop.width <= 0 || crop.height <= 0 || right > image.width || bottom > image.height)
        return Status::error(Errc::invalid_argument, "crop " + std::to_string(crop.x) + "," + std::to_string(crop.y) +
                                                         "," + std::to_string(crop.width) + "," +
                                                         std::to_string(crop.height) + " does not lie inside the " +
                                                         std::to_string(image.width) + " x " +
                                                         std::to_string(image.height) + " image");
    return Status::success();
}

// The corners must lie in the image and go round the drawing clockwise on
// screen (top-left, top-right, bottom-right, bottom-left) as a convex shape.
Status check_corners(const ImageView& image, const std::array<Vec2, 4>& c)
{
    for (const Vec2& p : c)
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || p.x() < 0 || p.y() < 0 || p.x() > image.width - 1 ||
            p.y() > image.height - 1)
            return Status::error(Errc::invalid_argument, "a corner lies outside the " + std::to_string(image.width) +
                                                             " x " + std::to_string(image.height) + " image");
    for (int i = 0; i < 4; ++i) {
        const Vec2 a = c[(i + 1) % 4] - c[i];
        const Vec2 b = c[(i + 2) % 4] - c[(i + 1) % 4];
        if (a.x() * b.y() - a.y() * b.x() <= 0.0)
            return Status::error(Errc::invalid_argument,
                                 "corners must be a convex quadrilateral in the order top-left, top-right, "
                                 "bottom-right, bottom-left");
    }
    return Status::success();
}

}  // namespace

Vec2 to_input_pixels(const Eigen::Matrix3d& to_input, const Vec2& p)
{
    const Eigen::Vector3d q = to_input * Eigen::Vector3d(p.x(), p.y(), 1.0);
    return {q.x() / q.z(), q.y() / q.z()};
}

Result<Drawing> crop_to_gray(const ImageView& image, const CropRegion& crop)
{
    CT_RETURN_IF_ERROR(validate_image(image));
    Drawing drawing;
    drawing.to_input.setIdentity();
    if (crop.mode == CropRegion::Mode::whole) {
        CT_ASSIGN_OR_RETURN(drawing.gray, to_gray(image));
        return drawing;
    }
    if (crop.mode == CropRegion::Mode::rectangle) {
        CT_RETURN_IF_ERROR(check_rectangle(image, crop));
        ImageView part = image;
        part.data = image.row(crop.y) + static_cast<ptrdiff_t>(crop.x) * channel_count(image.format);
        part.width = crop.width;
        part.height = crop.height;
        CT_ASSIGN_OR_RETURN(drawing.gray, to_gray(part));
        drawing.to_input(0, 2) = crop.x;
        drawing.to_input(1, 2) = crop.y;
        return drawing;
    }
    const std::array<Vec2, 4>& c = crop.corners;
    CT_RETURN_IF_ERROR(check_corners(image, c));
    // The rectified drawing keeps the longer of each pair of opposite sides, so
    // no part of it is sampled below the photo's resolution.
    const double width = std::max((c[1] - c[0]).norm(), (c[2] - c[3]).norm());
    const double height = std::max((c[3] - c[0]).norm(), (c[2] - c[1]).norm());
    const auto w = static_cast<int32_t>(std::lround(width)) + 1;
    const auto h = static_cast<int32_t>(std::lround(height)) + 1;
    if (int64_t{w} * h > kMaxImagePixels)
        return Status::error(Errc::out_of_memory, "the rectified drawing would exceed the image size limit");
    CT_ASSIGN_OR_RETURN(const Image gray, to_gray(image));
    CT_ASSIGN_OR_RETURN(drawing.gray, Image::allocate(w, h, PixelFormat::gray8));
    CT_RETURN_IF_ERROR(guard_opencv("rectifying the drawing", [&] {
        const cv::Point2f from[4] = {{0.f, 0.f},
                                     {static_cast<float>(w - 1), 0.f},
                                     {static_cast<float>(w - 1), static_cast<float>(h - 1)},
                                     {0.f, static_cast<float>(h - 1)}};
        cv::Point2f to[4];
        for (int i = 0; i < 4; ++i) to[i] = cv::Point2f(static_cast<float>(c[i].x()), static_cast<float>(c[i].y()));
        const cv::Mat h_mat = cv::getPerspectiveTransform(from, to);  // working -> input, CV_64F
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) drawing.to_input(r, k) = h_mat.at<double>(r, k);
        cv::Mat out(h, w, CV_8UC1, drawing.gray.data());
        cv::warpPerspective(mat_view(gray.view()), out, h_mat, out.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                            cv::BORDER_REPLICATE);
        return Status::success();
    }));
    return drawing;
}

}  // namespace contour::detail
