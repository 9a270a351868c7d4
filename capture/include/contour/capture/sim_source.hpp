// The simulated camera, "sim:DIR": plays the PNG and JPEG files in DIR in name
// order, over and over, as bgr8 frames paced at a set rate. For demos, the app
// without a camera, and the command-line tests.
#pragma once

#include "contour/capture/frame_source.hpp"

#include <chrono>
#include <memory>
#include <string>

namespace contour::capture {

struct SimOptions {
    std::chrono::nanoseconds frame_interval = std::chrono::milliseconds(100);  // 10 frames a second
};

std::unique_ptr<FrameSource> make_sim_source(const std::string& directory, SimOptions options = {});

}  // namespace contour::capture
