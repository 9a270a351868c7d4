// Limits shared by the CSV formats of the `contour` program (docs/FILE_FORMATS.md).
#pragma once

#include <cstdint>

namespace contour::io {

// Files or buffers larger than this are refused with Errc::out_of_memory before
// they are parsed. Parsing needs up to about 7 times the text on top of it
// (measured: 6.5x for a file of two-vertex polylines, 2.6x for one long
// polyline), so this keeps a worst case under 2 GiB; a mine's logging data is
// a few megabytes.
inline constexpr int64_t kMaxCsvBytes = int64_t{256} << 20;  // 256 MiB

}  // namespace contour::io
