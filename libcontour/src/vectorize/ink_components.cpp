// OpenCV translation unit (see opencv_bridge.hpp).
#include "ink_components.hpp"

#include "../opencv_bridge.hpp"

#include <opencv2/imgproc.hpp>

namespace contour::detail {

Result<InkComponents> label_ink_components(const Image& ink)
{
    if (ink.format() != PixelFormat::gray8 || ink.empty())
        return Status::error(Errc::invalid_argument, "components: needs a binary gray image");
    InkComponents result;
    CT_RETURN_IF_ERROR(guard_opencv("labelling ink components", [&] {
        result.labels.resize(static_cast<size_t>(ink.width()) * static_cast<size_t>(ink.height()));
        cv::Mat labels(ink.height(), ink.width(), CV_32SC1, result.labels.data());
        cv::Mat stats, centroids;
        const int n = cv::connectedComponentsWithStats(mat_view(ink.view()), labels, stats, centroids, 8, CV_32S);
        result.boxes.resize(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) {
            const int* s = stats.ptr<int>(i);
            result.boxes[static_cast<size_t>(i)] = {s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_WIDTH],
                                                    s[cv::CC_STAT_HEIGHT], s[cv::CC_STAT_AREA]};
        }
        return Status::success();
    }));
    return result;
}

}  // namespace contour::detail
