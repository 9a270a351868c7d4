// Writing files so that a crash or a failed write never leaves a partial file
// under the final name: write a temporary beside it, fsync, rename, fsync the
// directory.
#pragma once

#include "contour/status.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace contour {

Status write_file_atomically(const std::string& path, std::span<const uint8_t> bytes);
Status write_file_atomically(const std::string& path, std::string_view text);

// Reads a whole file, refusing files larger than max_bytes.
Result<std::string> read_file(const std::string& path, int64_t max_bytes = int64_t{1} << 31);

}  // namespace contour
