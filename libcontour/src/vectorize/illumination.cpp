// OpenCV translation unit (see opencv_bridge.hpp).
#include "illumination.hpp"

#include "../opencv_bridge.hpp"

#include <opencv2/imgproc.hpp>

namespace contour::detail {

Status flatten_illumination(Image& gray, int32_t cell)
{
    if (gray.format() != PixelFormat::gray8 || gray.empty() || cell < 1)
        return Status::error(Errc::invalid_argument, "illumination: needs a gray image and a positive cell");
    return guard_opencv("flattening illumination", [&] {
        cv::Mat image(gray.height(), gray.width(), CV_8UC1, gray.data());
        const cv::Size coarse(std::max(1, gray.width() / cell), std::max(1, gray.height() / cell));
        cv::Mat background;
        cv::resize(image, background, coarse, 0, 0, cv::INTER_AREA);
        // A cell's average still darkens under dense ink: a closing (maximum,
        // then minimum, over the neighbouring cells) lifts such dips to the
        // paper beside them but keeps the step at a shadow's edge.
        cv::morphologyEx(background, background, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}),
                         {-1, -1}, 1, cv::BORDER_REPLICATE);
        cv::resize(background, background, image.size(), 0, 0, cv::INTER_LINEAR);
        cv::max(background, 1, background);
        cv::divide(image, background, image, 255.0);
        return Status::success();
    });
}

}  // namespace contour::detail
