// What every harness shares: the libFuzzer entry point's declaration, the
// input as text, and a check that turns a broken invariant into a crash
// libFuzzer (or the replay runner) reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace contour::fuzz {

// FUZZ_MAX_LEN comes from tests/fuzz/CMakeLists.txt, the same value as -max_len.
inline constexpr size_t kMaxLen = FUZZ_MAX_LEN;

inline std::string_view as_text(const uint8_t* data, size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

[[noreturn]] inline void invariant_failed(const char* what, const char* file, int line) {
    std::fprintf(stderr, "%s:%d: invariant broken: %s\n", file, line, what);
    std::abort();
}

}  // namespace contour::fuzz

#define FUZZ_CHECK(condition) \
    ((condition) ? static_cast<void>(0) : ::contour::fuzz::invariant_failed(#condition, __FILE__, __LINE__))
