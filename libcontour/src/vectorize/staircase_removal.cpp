// Rosenfeld-style post-processing of a thinned skeleton (see thinning.hpp).
#include "contour/vectorize/thinning.hpp"

#include "neighbourhood.hpp"

#include <array>
#include <bit>

namespace contour {
namespace {

using namespace detail;  // NOLINT(google-build-using-namespace): the neighbour bits

// Number of 8-connected groups of ink among the neighbours: two neighbours
// touch when they are at most one step apart.
constexpr int ink_groups(uint32_t code)
{
    int parent[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    auto find = [&](int i) {
        while (parent[i] != i) i = parent[i];
        return i;
    };
    for (int i = 0; i < 8; ++i)
        for (int j = i + 1; j < 8; ++j) {
            if (!(code >> i & 1u) || !(code >> j & 1u)) continue;
            const int dx = kNeighbourDx[i] - kNeighbourDx[j];
            const int dy = kNeighbourDy[i] - kNeighbourDy[j];
            if (dx >= -1 && dx <= 1 && dy >= -1 && dy <= 1) parent[find(i)] = find(j);
        }
    int groups = 0;
    for (int i = 0; i < 8; ++i)
        if ((code >> i & 1u) && find(i) == i) ++groups;
    return groups;
}

// A pixel is redundant when it joins two 4-neighbours that touch diagonally
// anyway (a stair step), is not an end, and its removal keeps the ink
// neighbours connected (one group) without opening a hole (a background
// 4-neighbour exists).
constexpr std::array<uint8_t, 256> redundant_table()
{
    std::array<uint8_t, 256> table{};
    for (uint32_t code = 0; code < 256; ++code) {
        const bool n = code & kN, e = code & kE, s = code & kS, w = code & kW;
        const bool step = (n && e) || (e && s) || (s && w) || (w && n);
        const bool open = !n || !e || !s || !w;
        table[code] = step && open && std::popcount(code) >= 2 && ink_groups(code) == 1;
    }
    return table;
}

constexpr std::array<uint8_t, 256> kRedundant = redundant_table();

}  // namespace

Status remove_staircase_pixels(Image& image)
{
    if (image.format() != PixelFormat::gray8 || image.empty())
        return Status::error(Errc::invalid_argument, "thinning needs a non-empty gray8 image of 0 and 1");
    const int32_t w = image.width();
    const int32_t h = image.height();
    const ptrdiff_t stride = image.stride();
    // One raster pass, deleting at once: every test sees the deletions before
    // it, so two pixels of one step are never both removed.
    for (int32_t y = 1; y < h - 1; ++y) {
        uint8_t* p = image.row(y);
        for_each_nonzero(p, 1, w - 1, [&](int32_t x) {
            if (kRedundant[neighbour_code(p + x, stride)]) p[x] = 0;
        });
    }
    return Status::success();
}

}  // namespace contour
