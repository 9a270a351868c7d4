// libcamera cameras ("libcamera:ID"), through Debian's libcamera 0.0.3:
// CameraManager, a configuration generated for the StillCapture or Viewfinder
// role and validated, buffers from a FrameBufferAllocator, and the request
// loop (requestCompleted hands finished requests to next_frame). Built only
// when pkg-config finds libcamera (CONTOUR_HAVE_LIBCAMERA).
#pragma once

#include "contour/capture/frame_source.hpp"

#include <memory>
#include <string>
#include <vector>

namespace contour::capture {

std::unique_ptr<FrameSource> make_libcamera_source(const std::string& camera_id);

// The ids of the cameras libcamera sees now (empty without cameras).
Result<std::vector<std::string>> list_libcamera_cameras();

}  // namespace contour::capture
