// Zhang-Suen thinning over a list of outline pixels (see thinning.hpp).
#include "contour/vectorize/thinning.hpp"

#include "neighbourhood.hpp"

#include <array>
#include <bit>
#include <vector>

namespace contour {
namespace {

using detail::kE;
using detail::kN;
using detail::kS;
using detail::kW;

// Zhang and Suen's deletion test for one sub-iteration, for every neighbourhood.
constexpr std::array<uint8_t, 256> deletion_table(int sub_iteration)
{
    std::array<uint8_t, 256> table{};
    for (uint32_t code = 0; code < 256; ++code) {
        const int b = std::popcount(code);
        int a = 0;  // 0 -> 1 transitions around the ring
        for (int i = 0; i < 8; ++i)
            if (!(code >> i & 1u) && (code >> ((i + 1) % 8) & 1u)) ++a;
        const bool n = code & kN, e = code & kE, s = code & kS, w = code & kW;
        const bool m1 = sub_iteration == 0 ? (n && e && s) : (n && e && w);
        const bool m2 = sub_iteration == 0 ? (e && s && w) : (n && s && w);
        table[code] = a == 1 && b >= 2 && b <= 6 && !m1 && !m2;
    }
    return table;
}

constexpr std::array<std::array<uint8_t, 256>, 2> kDeletable = {deletion_table(0), deletion_table(1)};

constexpr uint8_t kInk = 1;
constexpr uint8_t kListed = 2;  // already on the outline list

Status check_binary(const Image& image)
{
    if (image.format() != PixelFormat::gray8 || image.empty())
        return Status::error(Errc::invalid_argument, "thinning needs a non-empty gray8 image of 0 and 1");
    return Status::success();
}

}  // namespace

Status zhang_suen_thin(Image& image)
{
    CT_RETURN_IF_ERROR(check_binary(image));
    const int32_t w = image.width();
    const int32_t h = image.height();
    if (w < 3 || h < 3) return Status::success();  // no interior pixel: OpenCV changes nothing either
    const ptrdiff_t stride = image.stride();
    uint8_t* px = image.data();

    // Only ink with a background neighbour can be deleted (B <= 6): start from
    // the outline and add the neighbours of each deleted pixel as they appear.
    std::vector<int32_t> outline;
    for (int32_t y = 1; y < h - 1; ++y)
        for (int32_t x = 1; x < w - 1; ++x) {
            uint8_t* p = px + y * stride + x;
            if ((*p & kInk) && detail::neighbour_code(p, stride) != 0xFFu) {
                *p |= kListed;
                outline.push_back(static_cast<int32_t>(y * stride + x));
            }
        }

    std::vector<int32_t> marked;
    bool changed = true;
    while (changed) {
        changed = false;
        for (int sub = 0; sub < 2; ++sub) {
            // Both sub-iterations are parallel: decide every deletion on the
            // image as it was, then delete.
            marked.clear();
            const auto& table = kDeletable[sub];
            for (const int32_t i : outline)
                if (table[detail::neighbour_code(px + i, stride)]) marked.push_back(i);
            if (marked.empty()) continue;
            changed = true;
            for (const int32_t i : marked) px[i] = 0;
            for (const int32_t i : marked) {
                const int32_t y = i / static_cast<int32_t>(stride);
                const int32_t x = i - y * static_cast<int32_t>(stride);
                for (int k = 0; k < 8; ++k) {
                    const int32_t nx = x + detail::kNeighbourDx[k];
                    const int32_t ny = y + detail::kNeighbourDy[k];
                    if (nx < 1 || ny < 1 || nx >= w - 1 || ny >= h - 1) continue;
                    uint8_t& q = px[ny * stride + nx];
                    if (q == kInk) {
                        q |= kListed;
                        outline.push_back(static_cast<int32_t>(ny * stride + nx));
                    }
                }
            }
            std::erase_if(outline, [&](int32_t i) { return !(px[i] & kInk); });
        }
    }
    for (int32_t y = 0; y < h; ++y) {
        uint8_t* row = image.row(y);
        for (int32_t x = 0; x < w; ++x) row[x] &= kInk;
    }
    return Status::success();
}

}  // namespace contour
