#include "contour/freed_memory.hpp"

#include <climits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace contour {

bool keep_freed_memory(size_t kept_bytes)
{
#if defined(__GLIBC__)
    // glibc's own ceiling for the threshold it raises by itself (DEFAULT_MMAP_THRESHOLD_MAX on
    // 64-bit): larger blocks still come from mmap and go back when freed.
    constexpr int kHeapBlocks = 32 << 20;
    const int kept = kept_bytes > static_cast<size_t>(INT_MAX) ? INT_MAX : static_cast<int>(kept_bytes);
    // Setting either turns off glibc's dynamic adjustment of both.
    return mallopt(M_MMAP_THRESHOLD, kHeapBlocks) == 1 && mallopt(M_TRIM_THRESHOLD, kept) == 1;
#else
    (void)kept_bytes;
    return false;
#endif
}

}  // namespace contour
