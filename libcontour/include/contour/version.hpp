#pragma once

namespace contour {

// "0.1.0"; the C ABI's version is ct_abi_version() in capi/include/contour.h.
const char* version_string() noexcept;

}  // namespace contour
