#include "sharp_turn_split.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace contour::detail {
namespace {

// The point `distance` along the chain from vertex i, forwards (step 1) or
// backwards (step -1); an open chain's end stops the walk.
Vec2 walk(const std::vector<Vec2>& p, bool closed, size_t i, int step, double distance)
{
    const size_t n = p.size();
    size_t at = i;
    for (size_t k = 0; k < n; ++k) {  // at most once round a ring
        if (!closed && (step > 0 ? at + 1 == n : at == 0)) break;
        const size_t next = step > 0 ? (at + 1) % n : (at + n - 1) % n;
        const double length = (p[next] - p[at]).norm();
        if (length >= distance) return p[at] + (p[next] - p[at]) * (distance / length);
        distance -= length;
        at = next;
    }
    return p[at];
}

// Cosine of the turn at vertex i between the chords `window` long on each side.
double turn_cosine(const std::vector<Vec2>& p, bool closed, size_t i, double window)
{
    const Vec2 a = p[i] - walk(p, closed, i, -1, window), b = walk(p, closed, i, 1, window) - p[i];
    const double na = a.norm(), nb = b.norm();
    return na > 0.0 && nb > 0.0 ? a.dot(b) / (na * nb) : 1.0;
}

// Vertices turning by more than the limit, keeping only the sharpest of those
// within `window` of each other along the chain (the first of equals).
std::vector<size_t> sharp_vertices(const Chain& chain, double cos_limit, double window)
{
    const std::vector<Vec2>& p = chain.points;
    const size_t n = p.size();
    const size_t first = chain.closed ? 0 : 1, last = chain.closed ? n : n - 1;
    if (n < 3) return {};
    std::vector<double> along(n, 0.0);
    for (size_t i = 1; i < n; ++i) along[i] = along[i - 1] + (p[i] - p[i - 1]).norm();
    const double perimeter = along[n - 1] + (p[0] - p[n - 1]).norm();
    std::vector<std::pair<size_t, double>> candidates;
    for (size_t i = first; i < last; ++i) {
        const double c = turn_cosine(p, chain.closed, i, window);
        if (c < cos_limit) candidates.emplace_back(i, c);
    }
    std::vector<size_t> cuts;
    for (const auto& [i, c] : candidates) {
        bool sharpest = true;
        for (const auto& [j, d] : candidates) {
            double apart = std::abs(along[i] - along[j]);
            if (chain.closed) apart = std::min(apart, perimeter - apart);
            if (j != i && apart < window && (d < c || (d == c && j < i))) sharpest = false;
        }
        if (sharpest) cuts.push_back(i);
    }
    return cuts;
}

}  // namespace

std::vector<Chain> split_at_sharp_turns(const Chain& chain, double max_turn_degrees, double window)
{
    const double cos_limit = std::cos(max_turn_degrees * M_PI / 180.0);
    const std::vector<Vec2>& p = chain.points;
    const size_t n = p.size();
    std::vector<size_t> cuts = sharp_vertices(chain, cos_limit, window);
    if (cuts.empty()) return {chain};
    if (chain.closed) {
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
