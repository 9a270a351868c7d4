// Lookup-table thinning over a list of outline pixels (see thinning.hpp).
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

// Zhang and Suen's deletion test for one sub-iteration.
constexpr bool zhang_suen_deletes(uint32_t code, int sub_iteration)
{
    const int b = std::popcount(code);
    int a = 0;  // 0 -> 1 transitions around the ring
    for (int i = 0; i < 8; ++i)
        if (!(code >> i & 1u) && (code >> ((i + 1) % 8) & 1u)) ++a;
    const bool n = code & kN, e = code & kE, s = code & kS, w = code & kW;
    const bool m1 = sub_iteration == 0 ? (n && e && s) : (n && e && w);
    const bool m2 = sub_iteration == 0 ? (e && s && w) : (n && s && w);
    return a == 1 && b >= 2 && b <= 6 && !m1 && !m2;
}

// Guo and Hall's (1989, algorithm A1), as OpenCV's ximgproc writes it.
constexpr bool guo_hall_deletes(uint32_t code, int sub_iteration)
{
    auto p = [code](int k) { return static_cast<int>(code >> (k - 2) & 1u); };  // p(2) .. p(9)
    auto q = [&p](int k) { return 1 - p(k); };                                  // the complement, !p(k)
    const int c = (q(2) & (p(3) | p(4))) + (q(4) & (p(5) | p(6))) + (q(6) & (p(7) | p(8))) + (q(8) & (p(9) | p(2)));
    const int n1 = (p(9) | p(2)) + (p(3) | p(4)) + (p(5) | p(6)) + (p(7) | p(8));
    const int n2 = (p(2) | p(3)) + (p(4) | p(5)) + (p(6) | p(7)) + (p(8) | p(9));
    const int n = n1 < n2 ? n1 : n2;
    const int m = sub_iteration == 0 ? ((p(6) | p(7) | q(9)) & p(8)) : ((p(2) | p(3) | q(5)) & p(4));
    return c == 1 && n >= 2 && n <= 3 && m == 0;
}

using Table = std::array<uint8_t, 256>;

constexpr Table deletion_table(ThinningRule rule, int sub_iteration)
{
    Table table{};
    for (uint32_t code = 0; code < 256; ++code)
        table[code] = rule == ThinningRule::zhang_suen ? zhang_suen_deletes(code, sub_iteration)
                                                       : guo_hall_deletes(code, sub_iteration);
    return table;
}

constexpr std::array<Table, 2> kZhangSuen = {deletion_table(ThinningRule::zhang_suen, 0),
                                             deletion_table(ThinningRule::zhang_suen, 1)};
constexpr std::array<Table, 2> kGuoHall = {deletion_table(ThinningRule::guo_hall, 0),
                                           deletion_table(ThinningRule::guo_hall, 1)};

constexpr uint8_t kInk = 1;
constexpr uint8_t kListed = 2;  // already on the outline list

Status check_binary(const Image& image)
{
    if (image.format() != PixelFormat::gray8 || image.empty())
        return Status::error(Errc::invalid_argument, "thinning needs a non-empty gray8 image of 0 and 1");
    return Status::success();
}

}  // namespace

Status thin(Image& image, ThinningRule rule)
{
    const std::array<Table, 2>& tables = rule == ThinningRule::zhang_suen ? kZhangSuen : kGuoHall;
    CT_RETURN_IF_ERROR(check_binary(image));
    const int32_t w = image.width();
    const int32_t h = image.height();
    if (w < 3 || h < 3) return Status::success();  // no interior pixel: OpenCV changes nothing either
    const ptrdiff_t stride = image.stride();
    uint8_t* px = image.data();

    // Only ink with a background neighbour can be deleted: start from
    // the outline and add the neighbours of each deleted pixel as they appear.
    std::vector<int32_t> outline;
    for (int32_t y = 1; y < h - 1; ++y)
        detail::for_each_nonzero(px + y * stride, 1, w - 1, [&](int32_t x) {
            uint8_t* p = px + y * stride + x;
            if (detail::neighbour_code(p, stride) != 0xFFu) {
                *p |= kListed;
                outline.push_back(static_cast<int32_t>(y * stride + x));
            }
        });

    std::vector<int32_t> marked;
    bool changed = true;
    while (changed) {
        changed = false;
        for (int sub = 0; sub < 2; ++sub) {
            // Both sub-iterations are parallel: decide every deletion on the
            // image as it was, then delete.
            marked.clear();
            const Table& table = tables[static_cast<size_t>(sub)];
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
        detail::for_each_nonzero(row, 0, w, [&](int32_t x) { row[x] &= kInk; });
    }
    return Status::success();
}

}  // namespace contour
