#include "sharp_turn_split.hpp"

#include <cmath>

namespace contour::detail {
namespace {

bool sharp(const Vec2& before, const Vec2& at, const Vec2& after, double cos_limit)
{
    const Vec2 a = at - before, b = after - at;
    const double na = a.norm(), nb = b.norm();
    return na > 0.0 && nb > 0.0 && a.dot(b) / (na * nb) < cos_limit;
}

}  // namespace

std::vector<Chain> split_at_sharp_turns(const Chain& chain, double max_turn_degrees)
{
    const double cos_limit = std::cos(max_turn_degrees * M_PI / 180.0);
    const std::vector<Vec2>& p = chain.points;
    const size_t n = p.size();
    std::vector<size_t> cuts;
    if (chain.closed) {
        for (size_t i = 0; i < n && n >= 3; ++i)
            if (sharp(p[(i + n - 1) % n], p[i], p[(i + 1) % n], cos_limit)) cuts.push_back(i);
        if (cuts.empty()) return {chain};
        // Open the ring at the first cut and walk it once round, back to that cut.
        std::vector<Vec2> ring;
        for (size_t k = 0; k <= n; ++k) ring.push_back(p[(cuts[0] + k) % n]);
        std::vector<size_t> ring_cuts;
        for (const size_t c : cuts) ring_cuts.push_back((c + n - cuts[0]) % n);
        ring_cuts.push_back(n);
        std::vector<Chain> pieces;
        for (size_t k = 0; k + 1 < ring_cuts.size(); ++k)
            pieces.push_back({std::vector<Vec2>(ring.begin() + static_cast<ptrdiff_t>(ring_cuts[k]),
                                                ring.begin() + static_cast<ptrdiff_t>(ring_cuts[k + 1]) + 1),
                              false});
        return pieces;
    }
    for (size_t i = 1; i + 1 < n; ++i)
        if (sharp(p[i - 1], p[i], p[i + 1], cos_limit)) cuts.push_back(i);
    if (cuts.empty()) return {chain};
    std::vector<Chain> pieces;
    size_t begin = 0;
    cuts.push_back(n - 1);
    for (const size_t c : cuts) {
        pieces.push_back(
            {std::vector<Vec2>(p.begin() + static_cast<ptrdiff_t>(begin), p.begin() + static_cast<ptrdiff_t>(c) + 1),
             false});
        begin = c;
    }
    return pieces;
}

}  // namespace contour::detail
