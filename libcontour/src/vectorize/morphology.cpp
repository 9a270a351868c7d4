// OpenCV translation unit (see opencv_bridge.hpp).
#include "morphology.hpp"

#include "../opencv_bridge.hpp"

#include <opencv2/imgproc.hpp>

namespace contour::detail {

Status erode_and_dilate_page(Image& ink, int32_t size)
{
    if (ink.format() != PixelFormat::gray8 || ink.empty())
        return Status::error(Errc::invalid_argument, "morphology: needs a binary gray image");
    if (size < 1 || size > 31 || size % 2 == 0)
        return Status::error(Errc::invalid_argument, "morphology: the square's side must be odd, 1 to 31");
    return guard_opencv("erosion and dilation", [&] {
        cv::Mat m(ink.height(), ink.width(), CV_8UC1, ink.data());
        const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {size, size});
        // Eroding the page is dilating the ink, and the reverse.
        cv::dilate(m, m, kernel, {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
        cv::erode(m, m, kernel, {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
        return Status::success();
    });
}

}  // namespace contour::detail
