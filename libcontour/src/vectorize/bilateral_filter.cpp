// OpenCV translation unit (see opencv_bridge.hpp).
#include "bilateral_filter.hpp"

#include "../opencv_bridge.hpp"

#include <opencv2/imgproc.hpp>

namespace contour::detail {

Result<Image> bilateral_filter(const Image& gray, int32_t diameter, double sigma_color, double sigma_space)
{
    if (gray.format() != PixelFormat::gray8 || gray.empty() || diameter < 1 || !(sigma_color > 0) || !(sigma_space > 0))
        return Status::error(Errc::invalid_argument, "bilateral filter: needs a gray image and positive parameters");
    CT_ASSIGN_OR_RETURN(Image out, Image::allocate(gray.width(), gray.height(), PixelFormat::gray8));
    CT_RETURN_IF_ERROR(guard_opencv("bilateral filter", [&] {
        cv::Mat dst(out.height(), out.width(), CV_8UC1, out.data());
        cv::bilateralFilter(mat_view(gray.view()), dst, diameter, sigma_color, sigma_space, cv::BORDER_REPLICATE);
        return Status::success();
    }));
    return out;
}

}  // namespace contour::detail
