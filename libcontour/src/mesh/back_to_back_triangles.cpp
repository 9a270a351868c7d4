#include "back_to_back_triangles.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>

namespace contour::detail {
namespace {

// A triangle's vertices in ascending order and whether its winding is that order's rotation:
// two triangles cancel when their vertices match and their windings differ.
struct TriangleKey {
    std::array<unsigned int, 3> sorted;
    bool even;
    uint32_t triangle;

    auto tied() const { return std::tie(sorted, even, triangle); }
    bool operator<(const TriangleKey& other) const { return tied() < other.tied(); }
};

TriangleKey key_of(const unsigned int* t, uint32_t triangle)
{
    TriangleKey key{{t[0], t[1], t[2]}, true, triangle};
    // A three-element sort; each swap flips the permutation's parity.
    const auto order = [&key](size_t a, size_t b) {
        if (key.sorted[a] <= key.sorted[b]) return;
        std::swap(key.sorted[a], key.sorted[b]);
        key.even = !key.even;
    };
    order(0, 1);
    order(1, 2);
    order(0, 1);
    return key;
}

}  // namespace

size_t remove_back_to_back_triangles(std::vector<unsigned int>& indices)
{
    const size_t count = indices.size() / 3;
    std::vector<TriangleKey> keys;
    keys.reserve(count);
    for (size_t t = 0; t < count; ++t) keys.push_back(key_of(&indices[3 * t], static_cast<uint32_t>(t)));
    std::sort(keys.begin(), keys.end());

    // Within a run of one vertex triple the odd windings sort before the even ones: pair them off.
    std::vector<bool> removed(count, false);
    size_t pairs = 0;
    for (size_t begin = 0; begin < keys.size();) {
        size_t end = begin;
        while (end < keys.size() && keys[end].sorted == keys[begin].sorted) ++end;
        const size_t odd = static_cast<size_t>(std::count_if(keys.begin() + static_cast<std::ptrdiff_t>(begin),
                                                             keys.begin() + static_cast<std::ptrdiff_t>(end),
                                                             [](const TriangleKey& k) { return !k.even; }));
        const size_t cancelled = std::min(odd, end - begin - odd);
        for (size_t k = 0; k < cancelled; ++k) {
            removed[keys[begin + k].triangle] = true;
            removed[keys[begin + odd + k].triangle] = true;
        }
        pairs += cancelled;
        begin = end;
    }
    if (pairs == 0) return 0;

    size_t kept = 0;
    for (size_t t = 0; t < count; ++t) {
        if (removed[t]) continue;
        for (size_t k = 0; k < 3; ++k) indices[3 * kept + k] = indices[3 * t + k];
        ++kept;
    }
    indices.resize(3 * kept);
    return pairs;
}

}  // namespace contour::detail
