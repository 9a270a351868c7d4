// How a program keeps the memory its work frees, for the next piece of work.
//
// glibc returns large freed blocks to the kernel (each one above a threshold it
// raises as it goes, and the top of the heap beyond another), and taking them
// back costs a page fault per 4 KiB touched. The model's stages free and
// allocate blocks of 1-30 MB in turn: on the virtual machines this project is
// measured on a page fault costs about 8 us, and the paper-size pipeline spent
// 13 % of its time taking memory back (docs/BENCHMARKS.md). The library never
// changes the allocator itself (it lives in other programs' processes); the
// programs built here (contour, the tablet app, the benchmarks) call this at
// start. A program using the C ABI can do the same with glibc's tunables:
//   GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=67108864
#pragma once

#include <cstddef>

namespace contour {

// Serves blocks up to 32 MiB from the heap and keeps up to `kept_bytes` of freed memory at its
// top. Returns false where the C library has no such settings (or refuses them): nothing changes.
bool keep_freed_memory(size_t kept_bytes = size_t{64} << 20);

}  // namespace contour
