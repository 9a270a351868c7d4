// The 8-neighbourhood of a pixel as one byte, the index of every lookup table
// of the thinning and tracing steps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace contour::detail {

// Bit i is neighbour i in Zhang and Suen's order, clockwise from north:
// N, NE, E, SE, S, SW, W, NW (their P2 ... P9).
enum NeighbourBit : uint32_t { kN = 1, kNE = 2, kE = 4, kSE = 8, kS = 16, kSW = 32, kW = 64, kNW = 128 };

inline constexpr int kNeighbourDx[8] = {0, 1, 1, 1, 0, -1, -1, -1};
inline constexpr int kNeighbourDy[8] = {-1, -1, 0, 1, 1, 1, 0, -1};

// p points at an interior pixel of a row-major image with `stride` bytes per
// row; only bit 0 of each byte is ink (the other bits are free for marks).
inline uint32_t neighbour_code(const uint8_t* p, ptrdiff_t stride)
{
    return (p[-stride] & 1u) | (p[-stride + 1] & 1u) << 1 | (p[1] & 1u) << 2 | (p[stride + 1] & 1u) << 3 |
           (p[stride] & 1u) << 4 | (p[stride - 1] & 1u) << 5 | (p[-1] & 1u) << 6 | (p[-stride - 1] & 1u) << 7;
}

// Calls visit(x) for each non-zero byte of row[begin, end), skipping zeros
// eight at a time: a skeleton covers well under one per cent of a page.
template <class Visit>
inline void for_each_nonzero(const uint8_t* row, int32_t begin, int32_t end, Visit&& visit)
{
    int32_t x = begin;
    while (x < end) {
        if (x + 8 <= end) {
            uint64_t word;
            std::memcpy(&word, row + x, 8);
            if (word == 0) {
                x += 8;
                continue;
            }
        }
        if (row[x]) visit(x);
        ++x;
    }
}

}  // namespace contour::detail
