#include "contour/freed_memory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#if defined(__SANITIZE_ADDRESS__)
#define CONTOUR_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CONTOUR_TEST_UNDER_ASAN 1
#endif
#endif

namespace contour {
namespace {

#if defined(__GLIBC__)
// Bytes glibc holds in mmapped blocks now.
size_t mapped_bytes()
{
    return mallinfo2().hblkhd;
}

// Whether a block of `bytes`, allocated and written now, is one of glibc's mmapped blocks.
bool mapped_when_allocated(size_t bytes)
{
    const size_t before = mapped_bytes();
    void* block = std::malloc(bytes);
    if (block == nullptr) return false;
    std::memset(block, 1, bytes);
    const bool mapped = mapped_bytes() >= before + bytes;
    std::free(block);
    return mapped;
}

TEST(FreedMemory, BlocksUpTo32MiBComeFromTheHeapAndLargerOnesAreStillMapped)
{
#if defined(CONTOUR_TEST_UNDER_ASAN)
    GTEST_SKIP() << "the sanitizer's allocator replaces glibc's";
#endif
    // glibc's default maps a 16 MiB block in a fresh process (ctest runs each test in its own: the
    // threshold starts at 128 KiB and grows only past blocks freed before), and gives it back to
    // the kernel when freed.
    ASSERT_TRUE(keep_freed_memory());
    EXPECT_FALSE(mapped_when_allocated(size_t{16} << 20));
    EXPECT_FALSE(mapped_when_allocated(size_t{31} << 20));
    EXPECT_TRUE(mapped_when_allocated(size_t{40} << 20));
}
#else
TEST(FreedMemory, ChangesNothingWithoutGlibc)
{
    EXPECT_FALSE(keep_freed_memory());
}
#endif

}  // namespace
}  // namespace contour
