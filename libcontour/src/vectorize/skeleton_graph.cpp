#include "skeleton_graph.hpp"

#include "neighbourhood.hpp"

#include <bit>
#include <numeric>
#include <set>
#include <unordered_map>

namespace contour::detail {
namespace {

constexpr uint8_t kInk = 1;
constexpr uint8_t kVisited = 2;

class Tracer {
public:
    explicit Tracer(Image& skeleton)
        : px_(skeleton.data()), stride_(skeleton.stride()), w_(skeleton.width()), h_(skeleton.height())
    {
    }

    SkeletonGraph run()
    {
        find_nodes();
        for (const int32_t q : node_pixels_)
            for (int k = 0; k < 8; ++k) {
                const int32_t r = q + offset(k);
                if (!(px_[r] & kInk)) continue;
                const auto other = node_of_.find(r);
                if (other != node_of_.end()) {
                    const int32_t a = node_of_.at(q), b = other->second;
                    if (a < b && joined_.insert({a, b}).second)
                        graph_.edges.push_back({a, b, {graph_.nodes[a], graph_.nodes[b]}});
                } else if (!(px_[r] & kVisited)) {
                    walk(q, r);
                }
            }
        trace_loops();
        for (int32_t y = 0; y < h_; ++y) {
            uint8_t* row = px_ + y * stride_;
            for_each_nonzero(row, 0, w_, [&](int32_t x) { row[x] &= kInk; });
        }
        return std::move(graph_);
    }

private:
    int32_t offset(int k) const { return kNeighbourDy[k] * static_cast<int32_t>(stride_) + kNeighbourDx[k]; }
    int degree(int32_t i) const { return std::popcount(neighbour_code(px_ + i, stride_)); }
    Vec2 position(int32_t i) const
    {
        const int32_t y = i / static_cast<int32_t>(stride_);
        return {static_cast<double>(i - y * static_cast<int32_t>(stride_)), static_cast<double>(y)};
    }

    // Ends (one neighbour) are nodes of their own; junction pixels (three or
    // more) that touch are merged into one node at their mean position.
    void find_nodes()
    {
        std::vector<int32_t> junctions;
        for (int32_t y = 1; y < h_ - 1; ++y)
            for_each_nonzero(px_ + y * stride_, 1, w_ - 1, [&](int32_t x) {
                const int32_t i = y * static_cast<int32_t>(stride_) + x;
                const int d = degree(i);
                if (d == 0)
                    px_[i] = 0;  // a lone pixel is no line
                else if (d == 1) {
                    node_of_[i] = static_cast<int32_t>(graph_.nodes.size());
                    graph_.nodes.push_back(position(i));
                    node_pixels_.push_back(i);
                } else if (d >= 3) {
                    junctions.push_back(i);
                }
            });
        std::unordered_map<int32_t, int32_t> index;
        for (size_t k = 0; k < junctions.size(); ++k) index[junctions[k]] = static_cast<int32_t>(k);
        std::vector<int32_t> parent(junctions.size());
        std::iota(parent.begin(), parent.end(), 0);
        auto find = [&](int32_t k) {
            while (parent[static_cast<size_t>(k)] != k) k = parent[static_cast<size_t>(k)];
            return k;
        };
        for (size_t k = 0; k < junctions.size(); ++k)
            for (int n = 0; n < 8; ++n) {
                const auto it = index.find(junctions[k] + offset(n));
                if (it != index.end()) parent[static_cast<size_t>(find(static_cast<int32_t>(k)))] = find(it->second);
            }
        std::unordered_map<int32_t, int32_t> node_of_root;
        std::vector<int32_t> members;
        const size_t first_junction = graph_.nodes.size();
        for (size_t k = 0; k < junctions.size(); ++k) {
            const int32_t root = find(static_cast<int32_t>(k));
            auto [it, fresh] = node_of_root.try_emplace(root, static_cast<int32_t>(graph_.nodes.size()));
            if (fresh) {
                graph_.nodes.push_back(Vec2::Zero());
                members.push_back(0);
            }
            graph_.nodes[static_cast<size_t>(it->second)] += position(junctions[k]);
            ++members[static_cast<size_t>(it->second) - first_junction];
            node_of_[junctions[k]] = it->second;
            node_pixels_.push_back(junctions[k]);
        }
        for (size_t m = 0; m < members.size(); ++m) graph_.nodes[first_junction + m] /= members[m];
    }

    // Follows line pixels from node pixel q through r to the next node.
    void walk(int32_t q, int32_t r)
    {
        SkeletonGraph::Edge edge;
        edge.from = node_of_.at(q);
        edge.points.push_back(graph_.nodes[static_cast<size_t>(edge.from)]);
        int32_t prev = q, cur = r;
        while (true) {
            px_[cur] |= kVisited;
            edge.points.push_back(position(cur));
            int32_t next = -1;
            for (int k = 0; k < 8 && next < 0; ++k) {
                const int32_t n = cur + offset(k);
                if (n == prev || !(px_[n] & kInk)) continue;
                if (node_of_.count(n) != 0 || !(px_[n] & kVisited)) next = n;
            }
            if (next < 0) {  // cannot happen on a clean skeleton; end the line here
                edge.to = static_cast<int32_t>(graph_.nodes.size());
                graph_.nodes.push_back(position(cur));
                break;
            }
            const auto node = node_of_.find(next);
            if (node != node_of_.end()) {
                edge.to = node->second;
                edge.points.push_back(graph_.nodes[static_cast<size_t>(edge.to)]);
                break;
            }
            prev = cur;
            cur = next;
        }
        graph_.edges.push_back(std::move(edge));
    }

    // What is left unvisited are closed curves without ends or junctions.
    void trace_loops()
    {
        for (int32_t y = 1; y < h_ - 1; ++y)
            for_each_nonzero(px_ + y * stride_, 1, w_ - 1, [&](int32_t x) {
                const int32_t start = y * static_cast<int32_t>(stride_) + x;
                if (px_[start] != kInk) return;
                SkeletonGraph::Edge loop;
                int32_t prev = -1, cur = start;
                while (cur >= 0) {
                    px_[cur] |= kVisited;
                    loop.points.push_back(position(cur));
                    int32_t next = -1;
                    for (int k = 0; k < 8 && next < 0; ++k) {
                        const int32_t n = cur + offset(k);
                        if (n != prev && px_[n] == kInk) next = n;
                    }
                    prev = cur;
                    cur = next;
                }
                if (loop.points.size() >= 3) graph_.edges.push_back(std::move(loop));
            });
    }

    uint8_t* px_;
    ptrdiff_t stride_;
    int32_t w_, h_;
    SkeletonGraph graph_;
    std::unordered_map<int32_t, int32_t> node_of_;  // node pixel -> node
    std::vector<int32_t> node_pixels_;
    std::set<std::pair<int32_t, int32_t>> joined_;
};

}  // namespace

SkeletonGraph trace_skeleton(Image& skeleton)
{
    if (skeleton.width() < 3 || skeleton.height() < 3) return {};
    return Tracer(skeleton).run();
}

}  // namespace contour::detail
