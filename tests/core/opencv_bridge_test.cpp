// The bridge is what keeps OpenCV's exceptions from reaching -fno-exceptions
// code: every kind of throw must come back as a Status.
#include "opencv_bridge.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace contour {
namespace {

TEST(OpenCvBridge, RealOpenCvFailureBecomesInvalidArgument)
{
    const Status status = detail::guard_opencv("test conversion", [] {
        const cv::Mat two_channels(4, 4, CV_8UC2, cv::Scalar::all(0));
        cv::Mat out;
        cv::cvtColor(two_channels, out, cv::COLOR_BGR2GRAY);  // needs 3 channels: throws
        return Status::success();
    });
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.code(), Errc::invalid_argument);
    EXPECT_EQ(status.message().rfind("test conversion: OpenCV: ", 0), 0u) << status.message();
}

TEST(OpenCvBridge, OtherExceptionsAreCaughtToo)
{
    EXPECT_EQ(detail::guard_opencv("alloc", []() -> Status { throw std::bad_alloc(); }).code(), Errc::out_of_memory);
    EXPECT_EQ(detail::guard_opencv("std", []() -> Status { throw std::runtime_error("x"); }).code(), Errc::internal);
    EXPECT_EQ(detail::guard_opencv("int", []() -> Status { throw 42; }).code(), Errc::internal);
    EXPECT_TRUE(detail::guard_opencv("fine", [] { return Status::success(); }).ok());
}

TEST(OpenCvBridge, MatViewSharesPixels)
{
    uint8_t pixels[12] = {};
    const ImageView view{pixels, 2, 2, 6, PixelFormat::bgr8};
    cv::Mat mat = detail::mat_view(view);
    mat.at<cv::Vec3b>(1, 1) = cv::Vec3b(1, 2, 3);
    EXPECT_EQ(pixels[9], 1);
    EXPECT_EQ(pixels[11], 3);
}

}  // namespace
}  // namespace contour
