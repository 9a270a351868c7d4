// OpenCV translation unit (see opencv_bridge.hpp).
#include "contour/image_io.hpp"

#include "contour/atomic_file.hpp"
#include "contour/image_header.hpp"
#include "opencv_bridge.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>

namespace contour {
namespace {

PixelFormat format_of(const cv::Mat& mat) { return mat.channels() == 1 ? PixelFormat::gray8 : PixelFormat::bgr8; }

Result<Image> image_from_mat(const cv::Mat& mat)
{
    CT_ASSIGN_OR_RETURN(Image image, Image::allocate(mat.cols, mat.rows, format_of(mat)));
    const size_t row_bytes = static_cast<size_t>(image.stride());
    for (int y = 0; y < mat.rows; ++y) std::memcpy(image.row(y), mat.ptr(y), row_bytes);
    return image;
}

}  // namespace

Result<Image> decode_image(std::span<const uint8_t> bytes, int64_t max_pixels)
{
    CT_ASSIGN_OR_RETURN(const ImageHeader header, read_image_header(bytes));
    if (header.width > kMaxImageSide || header.height > kMaxImageSide || header.width * header.height > max_pixels)
        return Status::error(Errc::out_of_memory, "image header claims " + std::to_string(header.width) + " x " +
                                                      std::to_string(header.height) +
                                                      " pixels, more than the limit of " + std::to_string(max_pixels));
    if (!header.complete) return Status::error(Errc::parse, "image data is truncated (the file ends before the image does)");
    if (static_cast<int64_t>(bytes.size()) < header.min_encoded_bytes)
        return Status::error(Errc::parse, "image data is truncated or its header forged: " + std::to_string(bytes.size()) +
                                              " bytes cannot hold " + std::to_string(header.width) + " x " +
                                              std::to_string(header.height) + " pixels (at least " +
                                              std::to_string(header.min_encoded_bytes) + " bytes)");

    cv::Mat decoded;
    CT_RETURN_IF_ERROR(detail::guard_opencv("decoding image", [&] {
        const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<uint8_t*>(bytes.data()));
        decoded = cv::imdecode(encoded, cv::IMREAD_ANYCOLOR);
        return Status::success();
    }));
    if (decoded.empty()) return Status::error(Errc::parse, "image data could not be decoded");
    if (decoded.depth() != CV_8U || (decoded.channels() != 1 && decoded.channels() != 3))
        return Status::error(Errc::unsupported, "decoded image is not 8-bit gray or colour");
    return image_from_mat(decoded);
}

Result<Image> load_image(const std::string& path, int64_t max_pixels)
{
    // Far above any real photo's size, yet bounded: an image file larger than
    // this is not something to read into memory on a tablet.
    constexpr int64_t kMaxEncodedBytes = int64_t{1} << 30;
    CT_ASSIGN_OR_RETURN(const std::string bytes, read_file(path, kMaxEncodedBytes));
    Result<Image> image = decode_image(std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), max_pixels);
    if (!image.ok()) return image.status().with_context(path);
    return image;
}

Status save_image(const std::string& path, const ImageView& image)
{
    CT_RETURN_IF_ERROR(validate_image(image));
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos) return Status::error(Errc::invalid_argument, path + ": no extension to choose a format");
    std::vector<uint8_t> encoded;
    CT_RETURN_IF_ERROR(detail::guard_opencv("encoding image", [&] {
        cv::Mat mat = detail::mat_view(image);
        cv::Mat bgr;
        if (image.format == PixelFormat::rgb8)
            cv::cvtColor(mat, bgr, cv::COLOR_RGB2BGR);
        else
            bgr = mat;
        if (!cv::imencode(path.substr(dot), bgr, encoded))
            return Status::error(Errc::unsupported, path + ": cannot encode this format");
        return Status::success();
    }));
    return write_file_atomically(path, std::span<const uint8_t>(encoded));
}

Result<Image> to_gray(const ImageView& image)
{
    CT_RETURN_IF_ERROR(validate_image(image));
    if (image.format == PixelFormat::gray8) return Image::copy_of(image);
    CT_ASSIGN_OR_RETURN(Image gray, Image::allocate(image.width, image.height, PixelFormat::gray8));
    CT_RETURN_IF_ERROR(detail::guard_opencv("converting to gray", [&] {
        cv::Mat out(gray.height(), gray.width(), CV_8UC1, gray.data());
        const int code = image.format == PixelFormat::bgr8   ? cv::COLOR_BGR2GRAY
                         : image.format == PixelFormat::rgb8 ? cv::COLOR_RGB2GRAY
                                                             : cv::COLOR_BGRA2GRAY;
        cv::cvtColor(detail::mat_view(image), out, code);
        return Status::success();
    }));
    return gray;
}

}  // namespace contour
