// Still photos in a folder standing in for the camera until capture/'s
// FrameSource exists: the Capture screen previews them in turn and "snap"
// takes the file's bytes as they are.
#pragma once

#include "contour/status.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace contour::tablet {

class StillSource {
public:
    // The .png/.jpg/.jpeg/.bmp files of dir, sorted by name.
    static Result<StillSource> open(const std::string& dir);
    const std::vector<std::string>& files() const { return files_; }
    const std::string& dir() const { return dir_; }
    // A file of the folder by name (or the preview's index as a number).
    Result<std::string> path_of(const std::string& name) const;

private:
    std::string dir_;
    std::vector<std::string> files_;
};

Result<std::vector<uint8_t>> read_bytes(const std::string& path);

}  // namespace contour::tablet
