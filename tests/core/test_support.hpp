// Test helpers: scratch directories, the shared data sets, readable Errc in failures.
#pragma once

#include "contour/status.hpp"

#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>

namespace contour::testing {

// A fresh directory for one test, under the build tree.
inline std::filesystem::path scratch_dir(const std::string& name)
{
    const char* root = std::getenv("CONTOUR_TEST_TMPDIR");
    std::filesystem::path dir = std::filesystem::path(root != nullptr ? root : "/tmp") / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// ../shared/data beside the project, or empty when absent (tests then skip).
inline std::filesystem::path shared_data_dir()
{
    const std::filesystem::path dir = CONTOUR_SHARED_DATA_DIR;
    return std::filesystem::is_directory(dir) ? dir : std::filesystem::path();
}

}  // namespace contour::testing

namespace contour {

// GoogleTest prints Errc by name instead of as raw bytes.
inline void PrintTo(Errc code, std::ostream* out) { *out << errc_name(code) << " (" << static_cast<int>(code) << ")"; }

}  // namespace contour
