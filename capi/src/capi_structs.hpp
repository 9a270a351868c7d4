// Versioned structs across the C ABI: the caller's struct_size says how much
// of a struct its header knows. Older callers pass smaller structs; fields
// beyond their size keep their defaults (inputs) or are not written (outputs).
#pragma once

#include "contour.h"
#include "contour/status.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>

namespace contour::capi {

// The smallest size a struct ever had: the first published one.
template <class T>
inline constexpr size_t kFirstSize = sizeof(T);
// Structs that grew since: the size of their first published version.
template <>
inline constexpr size_t kFirstSize<ct_model_options> = offsetof(ct_model_options, threads);
template <>
inline constexpr size_t kFirstSize<ct_model_stats> = offsetof(ct_model_stats, update_incremental);

// Reads a caller's input struct over the defaults.
template <class T>
Status read_versioned(const T* in, T& out, const char* name)
{
    if (in == nullptr) return Status::success();  // defaults
    if (in->struct_size < kFirstSize<T>)
        return Status::error(Errc::invalid_argument,
                             std::string(name) + ".struct_size is " + std::to_string(in->struct_size) +
                                 "; set it with the _INIT macro or the _init() function");
    std::memcpy(&out, in, std::min<size_t>(in->struct_size, sizeof(T)));
    out.struct_size = sizeof(T);
    return Status::success();
}

// Writes an output struct into as much of the caller's as it knows.
template <class T>
Status write_versioned(const T& value, T* out, const char* name)
{
    if (out == nullptr) return Status::error(Errc::invalid_argument, std::string(name) + " is NULL");
    if (out->struct_size < kFirstSize<T>)
        return Status::error(Errc::invalid_argument,
                             std::string(name) + ".struct_size is " + std::to_string(out->struct_size) +
                                 "; set it with the _INIT macro");
    const uint32_t caller_size = out->struct_size;
    std::memcpy(out, &value, std::min<size_t>(caller_size, sizeof(T)));
    out->struct_size = caller_size;
    return Status::success();
}

}  // namespace contour::capi
