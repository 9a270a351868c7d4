// Limits shared by the CSV formats of the `contour` program (docs/FILE_FORMATS.md).
#pragma once

#include <cstdint>

namespace contour::io {

// Files or buffers larger than this are refused with Errc::out_of_memory before
// they are parsed: parsing keeps at most about three times the text in memory.
inline constexpr int64_t kMaxCsvBytes = int64_t{1} << 30;  // 1 GiB

}  // namespace contour::io
