#include "orientation.hpp"

#include <algorithm>
#include <deque>

namespace contour::normals {
namespace {

// Root of x and the sign of x relative to it, with path halving.
int32_t find(std::vector<int32_t>& parent, std::vector<int8_t>& parity, int32_t x, int8_t& sign)
{
    sign = 1;
    int32_t root = x;
    while (parent[static_cast<size_t>(root)] != root) {
        sign = static_cast<int8_t>(sign * parity[static_cast<size_t>(root)]);
        root = parent[static_cast<size_t>(root)];
    }
    // Compress: point everything on the path straight at the root.
    int8_t remaining = sign;
    while (parent[static_cast<size_t>(x)] != x) {
        const int32_t next = parent[static_cast<size_t>(x)];
        const int8_t own = parity[static_cast<size_t>(x)];
        parent[static_cast<size_t>(x)] = root;
        parity[static_cast<size_t>(x)] = remaining;
        remaining = static_cast<int8_t>(remaining * own);
        x = next;
    }
    return root;
}

}  // namespace

void orient_by_confidence(const std::vector<int32_t>& variables, const std::vector<Relation>& sorted,
                          std::vector<int32_t>& parent, std::vector<int8_t>& parity, OrientationOutcome& out)
{
    for (int32_t v : variables) {
        parent[static_cast<size_t>(v)] = v;
        parity[static_cast<size_t>(v)] = 1;
    }
    for (size_t r = 0; r < sorted.size(); ++r) {
        const Relation& rel = sorted[r];
        int8_t sa = 1;
        int8_t sb = 1;
        const int32_t ra = find(parent, parity, rel.a, sa);
        const int32_t rb = find(parent, parity, rel.b, sb);
        if (ra == rb) continue;  // a cycle: the stronger relations decided
        // Attach the higher root under the lower one: deterministic, and the
        // root of a tree is its lowest variable.
        const int32_t low = std::min(ra, rb);
        const int32_t high = std::max(ra, rb);
        parent[static_cast<size_t>(high)] = low;
        parity[static_cast<size_t>(high)] = static_cast<int8_t>(sa * sb * rel.sign);
    }
    for (int32_t v : variables) {
        int8_t s = 1;
        find(parent, parity, v, s);
        out.sign[static_cast<size_t>(v)] = s;
    }
}

void orient_breadth_first(const std::vector<int32_t>& variables, const std::vector<Relation>& relations,
                          size_t variable_count, OrientationOutcome& out)
{
    std::vector<std::vector<int32_t>> incident(variable_count);
    for (size_t r = 0; r < relations.size(); ++r) {
        incident[static_cast<size_t>(relations[r].a)].push_back(static_cast<int32_t>(r));
        incident[static_cast<size_t>(relations[r].b)].push_back(static_cast<int32_t>(r));
    }
    std::vector<int32_t> sorted_variables = variables;
    std::sort(sorted_variables.begin(), sorted_variables.end());
    std::vector<char> seen(variable_count, 0);
    std::vector<char> used(relations.size(), 0);
    for (int32_t start : sorted_variables) {
        if (seen[static_cast<size_t>(start)]) continue;
        seen[static_cast<size_t>(start)] = 1;
        out.sign[static_cast<size_t>(start)] = 1;
        std::deque<int32_t> queue{start};
        while (!queue.empty()) {
            const int32_t v = queue.front();
            queue.pop_front();
            for (int32_t r : incident[static_cast<size_t>(v)]) {
                if (used[static_cast<size_t>(r)]) continue;
                used[static_cast<size_t>(r)] = 1;
                const Relation& rel = relations[static_cast<size_t>(r)];
                const int32_t other = rel.a == v ? rel.b : rel.a;
                const auto expected = static_cast<int8_t>(out.sign[static_cast<size_t>(v)] * rel.sign);
                if (seen[static_cast<size_t>(other)]) continue;  // first reach decides
                seen[static_cast<size_t>(other)] = 1;
                out.sign[static_cast<size_t>(other)] = expected;
                queue.push_back(other);
            }
        }
    }
}

}  // namespace contour::normals
