// OpenCV translation unit (see opencv_bridge.hpp).
#include "otsu_threshold.hpp"

#include "../opencv_bridge.hpp"

#include <opencv2/imgproc.hpp>

namespace contour::detail {

Result<Binarized> otsu_threshold(const Image& gray, double max_threshold)
{
    if (gray.format() != PixelFormat::gray8 || gray.empty())
        return Status::error(Errc::invalid_argument, "threshold: needs a gray image");
    Binarized result;
    CT_ASSIGN_OR_RETURN(result.ink, Image::allocate(gray.width(), gray.height(), PixelFormat::gray8));
    CT_RETURN_IF_ERROR(guard_opencv("Otsu threshold", [&] {
        const cv::Mat src = mat_view(gray.view());
        cv::Mat dst(gray.height(), gray.width(), CV_8UC1, result.ink.data());
        result.threshold = cv::threshold(src, dst, 0, 1, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
        if (result.threshold > max_threshold) {
            result.threshold = max_threshold;
            cv::threshold(src, dst, result.threshold, 1, cv::THRESH_BINARY_INV);
        }
        return Status::success();
    }));
    return result;
}

}  // namespace contour::detail
