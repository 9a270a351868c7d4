// The only door to OpenCV. OpenCV reports errors by throwing cv::Exception;
// the core builds with -fno-exceptions, so every OpenCV call is made inside
// guard_opencv() in a translation unit listed in CONTOUR_OPENCV_SOURCES
// (libcontour/CMakeLists.txt), which alone is compiled with exceptions.
#pragma once

#if !defined(__cpp_exceptions) && !defined(__EXCEPTIONS)
#error "opencv_bridge.hpp needs exceptions: list this file in CONTOUR_OPENCV_SOURCES"
#endif

#include "contour/image.hpp"
#include "contour/status.hpp"

#include <opencv2/core.hpp>

#include <new>
#include <string>

namespace contour::detail {

inline Errc errc_from_opencv(int code)
{
    switch (code) {
    case cv::Error::StsNoMem: return Errc::out_of_memory;
    case cv::Error::StsError:  // what CV_Check* raise for an input they refuse
    case cv::Error::StsBadArg:
    case cv::Error::StsBadSize:
    case cv::Error::StsOutOfRange:
    case cv::Error::StsUnmatchedFormats:
    case cv::Error::StsUnmatchedSizes:
    case cv::Error::StsUnsupportedFormat:
    case cv::Error::BadNumChannels:
    case cv::Error::BadDepth:
    case cv::Error::StsAssert: return Errc::invalid_argument;
    default: return Errc::internal;
    }
}

// Runs body() (which returns Status) and turns anything it throws into a Status.
template <class Body>
Status guard_opencv(const char* operation, Body&& body) noexcept
{
    try {
        return body();
    } catch (const cv::Exception& e) {
        return Status::error(errc_from_opencv(e.code), std::string(operation) + ": OpenCV: " + e.err +
                                                           (e.func.empty() ? "" : " (in " + e.func + ")"));
    } catch (const std::bad_alloc&) {
        return Status::error(Errc::out_of_memory, std::string(operation) + ": out of memory");
    } catch (const std::exception& e) {
        return Status::error(Errc::internal, std::string(operation) + ": " + e.what());
    } catch (...) {
        return Status::error(Errc::internal, std::string(operation) + ": unknown exception");
    }
}

// A cv::Mat header over a validated view: no copy. OpenCV wants a non-const
// pointer even for inputs; the callers only read through it.
inline cv::Mat mat_view(const ImageView& view)
{
    return cv::Mat(view.height, view.width, CV_8UC(channel_count(view.format)), const_cast<uint8_t*>(view.data),
                   static_cast<size_t>(view.stride));
}

}  // namespace contour::detail
