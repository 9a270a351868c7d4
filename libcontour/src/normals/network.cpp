#include "network.hpp"

#include "contour/normals/network_bounds.hpp"

#include "segment_distance.hpp"
#include "scatter.hpp"
#include "segment_pairs.hpp"
#include "spatial_grid.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <span>
#include <string>

namespace contour::normals {
namespace {

std::string where(const Polyline3& line) { return "polyline " + std::to_string(line.id); }

// What the pass of clean_polyline learns on its way, so that no later step
// passes over the points again for it.
struct CleanPass {
    Vec3 input_sum = Vec3::Zero();  // every input point relative to the origin, added on in order
    Vec3 kept_sum = Vec3::Zero();   // the working points, in order
    bool any_long = false;          // a working segment longer than the limit
};

// Drops repeated vertices (and a repeated closing vertex), keeping the map
// from input vertices and segments to the working ones. Points are taken
// relative to `origin`. `pass.input_sum` goes on from where it is.
Result<WorkingPolyline> clean_polyline(const Polyline3& line, const Vec3& origin, double duplicate_distance,
                                       double max_length, CleanPass& pass)
{
    WorkingPolyline w;
    w.id = line.id;
    w.closed = line.closed;
    w.input_vertex_count = static_cast<int32_t>(line.points.size());
    if (line.points.size() < 2)
        return Status::error(Errc::invalid_argument, where(line) + " has " + std::to_string(line.points.size()) +
                                                         " vertex; at least two are needed");
    // Finiteness is checked once for all polylines by build_network.
    const size_t count = line.points.size();
    w.vertex_of_input.resize(count);
    // Room for the vertices that splits at crossings insert in place (a
    // section meets a few others, each once or twice).
    const size_t room = count + count / 4 + 8;
    w.points.reserve(room);
    w.segment_original.reserve(room);
    w.points.resize(count);  // filled by index below, then cut to what is kept
    w.segment_original.resize(count);
    Vec3* points = w.points.data();
    int32_t* original = w.segment_original.data();
    int32_t* vertex = w.vertex_of_input.data();
    const double duplicate_squared = duplicate_distance * duplicate_distance;
    const double max_squared = max_length * max_length;
    // The last kept point and segment are told apart: a repeated closing
    // vertex drops them. The kept points are summed in order, each once the
    // next is kept.
    bool long_before_last = false;
    bool last_long = false;
    Vec3 sum = pass.kept_sum;
    points[0] = line.points[0] - origin;
    pass.input_sum += points[0];
    vertex[0] = 0;
    size_t kept = 1;
    for (size_t i = 1; i < count; ++i) {
        const Vec3 p = line.points[i] - origin;
        pass.input_sum += p;
        const double squared = (p - points[kept - 1]).squaredNorm();
        if (squared <= duplicate_squared) {
            vertex[i] = static_cast<int32_t>(kept) - 1;
            continue;
        }
        long_before_last = long_before_last || last_long;
        last_long = squared > max_squared;
        // The working segment reaching this vertex lies on input segment i - 1.
        original[kept - 1] = static_cast<int32_t>(i) - 1;
        vertex[i] = static_cast<int32_t>(kept);
        sum += points[kept - 1];
        points[kept] = p;
        ++kept;
    }
    w.points.resize(kept);
    w.segment_original.resize(kept - 1);
    // The closing segment of a closed polyline is input segment n - 1, unless
    // the input repeated its first vertex at the end: then that repeat is
    // dropped and the segment reaching it closes the loop.
    int32_t closing_segment = w.input_vertex_count - 1;
    if (w.closed && w.points.size() > 1 && (w.points.back() - w.points.front()).squaredNorm() <= duplicate_squared) {
        const auto last = static_cast<int32_t>(w.points.size()) - 1;
        // Input vertices map to working ones in order: those on the last are at the end.
        for (size_t i = count; i-- > 0 && w.vertex_of_input[i] == last;) w.vertex_of_input[i] = 0;
        w.points.pop_back();
        closing_segment = w.segment_original.back();
        w.segment_original.pop_back();
        last_long = false;
    } else {
        sum += w.points.back();
    }
    pass.kept_sum = sum;
    pass.any_long = long_before_last || last_long ||
                    (w.closed && w.points.size() > 1 && (w.points.front() - w.points.back()).squaredNorm() > max_squared);
    if (w.points.size() < 2 || (w.closed && w.points.size() < 3))
        return Status::error(Errc::degenerate, where(line) + " has fewer distinct vertices than a " +
                                                   (w.closed ? "closed polyline needs (3)" : "polyline needs (2)"));
    if (w.closed) w.segment_original.push_back(closing_segment);
    return w;
}

// `sum`: of the points, in order.
void fit_plane(WorkingPolyline& w, const Vec3& sum)
{
    const Vec3 mean = sum / static_cast<double>(w.points.size());
    const Eigen::Matrix3d cov = scatter_about(w.points, mean);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(cov);
    const Eigen::Vector3d values = solver.eigenvalues().cwiseMax(0.0);
    w.plane_normal = solver.eigenvectors().col(0);
    // Planar and not straight: out-of-plane spread small against the second axis,
    // which itself is not negligible against the first.
    w.planar = values(1) > 1e-6 * values(2) && values(0) <= 1e-4 * values(1);
}

// `any_long`: whether a segment is longer than max_length (CleanPass::any_long).
void subdivide_long_segments(WorkingPolyline& w, double max_length, bool any_long)
{
    if (!any_long) return;  // the usual case for digitised sections: nothing to copy
    std::vector<Vec3> points;
    std::vector<int32_t> origin;
    points.reserve(w.points.size());
    origin.reserve(w.points.size());
    std::vector<int32_t> new_index(w.points.size());
    const int32_t segments = w.segment_count();
    for (int32_t s = 0; s < static_cast<int32_t>(w.points.size()); ++s) {
        new_index[static_cast<size_t>(s)] = static_cast<int32_t>(points.size());
        points.push_back(w.points[static_cast<size_t>(s)]);
        if (s >= segments) break;
        const Vec3& a = w.segment_start(s);
        const Vec3& b = w.segment_end(s);
        const int parts = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_length)));
        for (int k = 1; k < parts; ++k) {
            points.push_back(a + (b - a) * (static_cast<double>(k) / parts));
            origin.push_back(w.segment_original[static_cast<size_t>(s)]);
        }
        origin.push_back(w.segment_original[static_cast<size_t>(s)]);
    }
    for (int32_t& v : w.vertex_of_input) v = new_index[static_cast<size_t>(v)];
    w.points = std::move(points);
    w.segment_original = std::move(origin);
}

struct SegmentRef {
    int32_t polyline;
    int32_t segment;
};

struct Crossing {
    SegmentRef a, b;
    double sa, sb;  // parameters on the two segments
    Vec3 point;
};

std::vector<Crossing> find_crossings(const std::vector<WorkingPolyline>& lines, double tolerance)
{
    const std::vector<int32_t> first = first_segments(lines);
    const auto count = static_cast<uint64_t>(first.back());
    // In (i, j) order the last polyline found usually holds the next: i's
    // changes rarely, and j's mostly stays from one pair of polylines to the next.
    auto ref_of = [&](int32_t global, int32_t& last) {
        if (global < first[static_cast<size_t>(last)] || global >= first[static_cast<size_t>(last) + 1])
            last = static_cast<int32_t>(std::upper_bound(first.begin(), first.end(), global) - first.begin()) - 1;
        return SegmentRef{last, global - first[static_cast<size_t>(last)]};
    };
    int32_t last_a = 0;
    int32_t last_b = 0;
    const std::vector<std::pair<int32_t, int32_t>> candidates = candidate_segment_pairs(lines, tolerance);
    // Into (polyline, segment) order of both segments, whatever order the
    // search found them in (each pair comes once, with i < j), before they
    // are tested: the crossings then come out in that order.
    std::vector<std::pair<uint64_t, int32_t>> order(candidates.size());  // (i * count + j, candidate)
    for (size_t k = 0; k < candidates.size(); ++k)
        order[k] = {static_cast<uint64_t>(candidates[k].first) * count + static_cast<uint64_t>(candidates[k].second),
                    static_cast<int32_t>(k)};
    radix_sort_by_key(order, count * count);
    std::vector<Crossing> crossings;
    crossings.reserve(candidates.size());  // most candidates of crossing sections cross
    for (const auto& entry : order) {
        const auto [i, j] = candidates[static_cast<size_t>(entry.second)];
        const SegmentRef a = ref_of(i, last_a);
        const SegmentRef b = ref_of(j, last_b);
        const WorkingPolyline& la = lines[static_cast<size_t>(a.polyline)];
        const WorkingPolyline& lb = lines[static_cast<size_t>(b.polyline)];
        const SegmentClosest c = closest_points(la.segment_start(a.segment), la.segment_end(a.segment),
                                                lb.segment_start(b.segment), lb.segment_end(b.segment));
        if (c.distance > tolerance) continue;
        const Vec3 pa = la.segment_start(a.segment) + c.s * (la.segment_end(a.segment) - la.segment_start(a.segment));
        const Vec3 pb = lb.segment_start(b.segment) + c.t * (lb.segment_end(b.segment) - lb.segment_start(b.segment));
        crossings.push_back({a, b, c.s, c.t, 0.5 * (pa + pb)});
    }
    return crossings;
}

struct SplitRequest {
    int32_t segment;
    double t;
    int32_t node;
};

// Arc-length positions of the vertices of a working polyline (segments + 1
// of them), into `at`.
void cumulative_lengths(const WorkingPolyline& w, double* at)
{
    const auto segments = static_cast<size_t>(w.segment_count());
    const size_t n = w.points.size();
    at[0] = 0.0;
    for (size_t s = 0; s < segments; ++s) at[s + 1] = at[s] + (w.points[s + 1 < n ? s + 1 : 0] - w.points[s]).norm();
}

// Every polyline's vertex arc lengths in one array, polyline l's from first[l].
struct ArcTable {
    std::vector<size_t> first;
    std::unique_ptr<double[]> at;

    explicit ArcTable(const std::vector<WorkingPolyline>& lines) : first(lines.size() + 1, 0)
    {
        for (size_t l = 0; l < lines.size(); ++l) first[l + 1] = first[l] + static_cast<size_t>(lines[l].segment_count()) + 1;
        at = std::make_unique_for_overwrite<double[]>(first.back());  // every entry is written next
        for (size_t l = 0; l < lines.size(); ++l) cumulative_lengths(lines[l], at.get() + first[l]);
    }
    const double* of(int32_t polyline) const { return at.get() + first[static_cast<size_t>(polyline)]; }
    double length(int32_t polyline) const { return at[first[static_cast<size_t>(polyline) + 1] - 1]; }
    // Position of (segment, t) along the polyline.
    double position(int32_t polyline, int32_t segment, double t) const
    {
        const double* arc = of(polyline) + segment;
        return arc[0] + t * (arc[1] - arc[0]);
    }
};

// Where each polyline is split: per node and polyline, incidences within a
// short arc length of each other are one pass of the polyline through the
// node, and the one nearest the node is kept. The requests come polyline after
// polyline; polyline l's run from split_end[l] to split_end[l + 1].
std::vector<SplitRequest> split_requests(const Network& net, const std::vector<Crossing>& crossings,
                                         const std::vector<int32_t>& node_of, const std::vector<Vec3>& seeds,
                                         const ArcTable& arcs, std::vector<size_t>& split_end)
{
    struct Incidence {
        int32_t node, polyline, segment;
        double t, arc, distance;
    };
    // Incidence 2c + side is side `side` of crossing c. Ordered by
    // (polyline, node) in linear time first, then made in that order, then
    // sorted by arc within each (polyline, node) (a polyline passes a node once
    // or twice: tiny runs). A polyline's split requests then come together, in
    // node order.
    const auto node_count = static_cast<uint64_t>(seeds.size());
    std::vector<std::pair<uint64_t, int32_t>> order(2 * crossings.size());
    for (size_t c = 0; c < crossings.size(); ++c) {
        const auto node = static_cast<uint64_t>(node_of[c]);
        order[2 * c] = {static_cast<uint64_t>(crossings[c].a.polyline) * node_count + node, static_cast<int32_t>(2 * c)};
        order[2 * c + 1] = {static_cast<uint64_t>(crossings[c].b.polyline) * node_count + node, static_cast<int32_t>(2 * c + 1)};
    }
    radix_sort_by_key(order, std::max<uint64_t>(1, node_count * net.polylines.size()));
    std::vector<Incidence> incidences;
    incidences.reserve(order.size());
    for (const auto& entry : order) {
        const auto c = static_cast<size_t>(entry.second) / 2;
        const bool side_a = entry.second % 2 == 0;
        const Crossing& x = crossings[c];
        const SegmentRef ref = side_a ? x.a : x.b;
        const double t = side_a ? x.sa : x.sb;
        const WorkingPolyline& w = net.polylines[static_cast<size_t>(ref.polyline)];
        const double at = arcs.position(ref.polyline, ref.segment, t);
        const Vec3 p = w.segment_start(ref.segment) + t * (w.segment_end(ref.segment) - w.segment_start(ref.segment));
        incidences.push_back({node_of[c], ref.polyline, ref.segment, t, at, (p - seeds[static_cast<size_t>(node_of[c])]).norm()});
    }
    for (size_t i = 0; i < incidences.size();) {
        size_t j = i + 1;
        while (j < incidences.size() && incidences[j].node == incidences[i].node && incidences[j].polyline == incidences[i].polyline) ++j;
        if (j - i > 16) {
            std::sort(incidences.begin() + static_cast<std::ptrdiff_t>(i), incidences.begin() + static_cast<std::ptrdiff_t>(j),
                      [](const Incidence& x, const Incidence& y) { return x.arc < y.arc; });
        } else {
            // What std::sort does with so few (an insertion sort), without its call.
            for (size_t k = i + 1; k < j; ++k)
                for (size_t m = k; m > i && incidences[m].arc < incidences[m - 1].arc; --m) std::swap(incidences[m], incidences[m - 1]);
        }
        i = j;
    }
    std::vector<SplitRequest> splits;
    splits.reserve(incidences.size());
    split_end.assign(net.polylines.size() + 1, 0);
    for (size_t i = 0; i < incidences.size();) {
        size_t best = i;
        size_t j = i + 1;
        while (j < incidences.size() && incidences[j].node == incidences[i].node &&
               incidences[j].polyline == incidences[i].polyline &&
               incidences[j].arc - incidences[j - 1].arc <= 2.0 * net.tolerance) {
            if (incidences[j].distance < incidences[best].distance) best = j;
            ++j;
        }
        const Incidence& keep = incidences[best];
        splits.push_back({keep.segment, keep.t, keep.node});
        split_end[static_cast<size_t>(keep.polyline) + 1] = splits.size();
        i = j;
    }
    for (size_t l = 1; l < split_end.size(); ++l) split_end[l] = std::max(split_end[l], split_end[l - 1]);
    return splits;
}

// Two polylines that run along each other within the tolerance (a level and a
// longitudinal section both lying along a steep plate's face) meet in a long run
// of crossings whose directions are nearly parallel: every node there says
// nothing about the surface's dip, and a polyline cut into short pieces between
// such nodes takes their arbitrary normals. A run of crossings of the same two
// polylines over consecutive segments that spans more than `longest_run` of
// both is such a contact, not a crossing: it is dropped.
std::vector<Crossing> drop_tangential_runs(std::vector<Crossing> crossings, const std::vector<WorkingPolyline>& lines,
                                           const ArcTable& arcs, double longest_run)
{
    const size_t n = crossings.size();
    // On the same polyline, the same or the next segment either way (across a closed one's seam too).
    const auto adjacent = [&](const SegmentRef& x, const SegmentRef& y) {
        if (x.polyline != y.polyline) return false;
        const int32_t gap = std::abs(x.segment - y.segment);
        return gap <= 1 || (lines[static_cast<size_t>(x.polyline)].closed &&
                            gap == lines[static_cast<size_t>(x.polyline)].segment_count() - 1);
    };
    std::vector<int32_t> parent(n);
    const auto root = [&parent](int32_t x) {
        while (parent[static_cast<size_t>(x)] != x)
            x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
        return x;
    };
    const auto join = [&](size_t x, size_t y) {
        const int32_t rx = root(static_cast<int32_t>(x)), ry = root(static_cast<int32_t>(y));
        if (rx != ry) parent[static_cast<size_t>(std::max(rx, ry))] = std::min(rx, ry);
    };
    // The arc positions on a and on b of each group of at least three. The run a group covers is
    // the shortest arc holding them all (around the seam of a closed polyline); their extremes
    // bound it, so only groups whose extremes are far apart on both polylines are measured exactly.
    struct Extent {
        int32_t count = 0;
        double a_min = INFINITY, a_max = -INFINITY, b_min = INFINITY, b_max = -INFINITY;
    };
    const auto far_apart = [longest_run](const Extent& e) {
        return e.count > 2 && e.a_max - e.a_min > longest_run && e.b_max - e.b_min > longest_run;
    };
    const auto position = [&arcs](const SegmentRef& ref, double t) { return arcs.position(ref.polyline, ref.segment, t); };
    std::vector<Extent> extent(n);
    // Union-find over crossings of the same two polylines on neighbouring segments of both.
    // Crossings come sorted by (polyline a, segment a, polyline b, segment b), so a crossing's
    // neighbours on the next segment of a follow it closely; only a closed polyline's seam needs a
    // look back to the start of its run.
    std::iota(parent.begin(), parent.end(), 0);
    size_t polyline_start = 0;
    for (size_t c = 0; c < n; ++c) {
        const Crossing& x = crossings[c];
        if (crossings[polyline_start].a.polyline != x.a.polyline) polyline_start = c;
        for (size_t d = c + 1; d < n && crossings[d].a.polyline == x.a.polyline &&
                               crossings[d].a.segment <= x.a.segment + 1; ++d)
            if (adjacent(crossings[d].b, x.b)) join(c, d);
        const int32_t last = lines[static_cast<size_t>(x.a.polyline)].segment_count() - 1;
        if (lines[static_cast<size_t>(x.a.polyline)].closed && x.a.segment == last)
            for (size_t d = polyline_start; d < c && crossings[d].a.segment == 0; ++d)
                if (adjacent(crossings[d].b, x.b)) join(c, d);
    }
    bool any = false;
    for (size_t c = 0; c < n; ++c) {
        parent[c] = root(static_cast<int32_t>(c));
        any |= ++extent[static_cast<size_t>(parent[c])].count > 2;
    }
    if (!any) return crossings;  // no group of three
    any = false;
    for (size_t c = 0; c < n; ++c) {
        Extent& e = extent[static_cast<size_t>(parent[c])];
        if (e.count < 3) continue;
        const double pa = position(crossings[c].a, crossings[c].sa), pb = position(crossings[c].b, crossings[c].sb);
        e.a_min = std::min(e.a_min, pa), e.a_max = std::max(e.a_max, pa);
        e.b_min = std::min(e.b_min, pb), e.b_max = std::max(e.b_max, pb);
        any |= far_apart(e);
    }
    if (!any) return crossings;
    // The exact runs of those groups, from their positions sorted per group (in one sort, so a
    // network with many long contacts still costs n log n).
    const auto covered_run = [&](std::vector<std::pair<int32_t, double>>& at, bool side_b, std::vector<double>& run) {
        std::sort(at.begin(), at.end());
        for (size_t i = 0; i < at.size();) {
            const int32_t group = at[i].first;
            const Crossing& x = crossings[static_cast<size_t>(group)];
            const int32_t polyline = side_b ? x.b.polyline : x.a.polyline;
            size_t j = i + 1;
            double widest_gap = 0.0;
            for (; j < at.size() && at[j].first == group; ++j) widest_gap = std::max(widest_gap, at[j].second - at[j - 1].second);
            const double first = at[i].second, last = at[j - 1].second;
            const double perimeter = arcs.length(polyline);
            run[static_cast<size_t>(group)] = lines[static_cast<size_t>(polyline)].closed
                                                  ? perimeter - std::max(widest_gap, perimeter - last + first)
                                                  : last - first;
            i = j;
        }
    };
    std::vector<std::pair<int32_t, double>> on_a, on_b;
    for (size_t c = 0; c < n; ++c)
        if (far_apart(extent[static_cast<size_t>(parent[c])])) {
            on_a.emplace_back(parent[c], position(crossings[c].a, crossings[c].sa));
            on_b.emplace_back(parent[c], position(crossings[c].b, crossings[c].sb));
        }
    std::vector<double> run_a(n, 0.0), run_b(n, 0.0);
    covered_run(on_a, false, run_a);
    covered_run(on_b, true, run_b);
    // The others keep their order (the clustering's first-on-ties rule depends on it).
    size_t kept = 0;
    for (size_t c = 0; c < n; ++c) {
        const auto g = static_cast<size_t>(parent[c]);
        if (!(run_a[g] > longest_run && run_b[g] > longest_run)) crossings[kept++] = crossings[c];
    }
    crossings.resize(kept);
    return crossings;
}

// Greedy leader clustering: a crossing joins the nearest node seed within the
// tolerance (the first on ties) or seeds a node, so clusters cannot chain
// along near-tangent lines.
std::vector<int32_t> cluster_crossings(const std::vector<Crossing>& crossings, double tolerance,
                                       std::vector<Vec3>& seeds)
{
    PointGrid grid(tolerance, crossings.size());
    std::vector<int32_t> node_of(crossings.size(), -1);
    seeds.reserve(crossings.size());  // at most a node a crossing
    for (size_t c = 0; c < crossings.size(); ++c) {
        const int32_t near = grid.nearest_within(crossings[c].point, tolerance, seeds);
        if (near >= 0) {
            node_of[c] = near;
        } else {
            node_of[c] = static_cast<int32_t>(seeds.size());
            grid.insert(crossings[c].point, static_cast<int32_t>(seeds.size()));
            seeds.push_back(crossings[c].point);
        }
    }
    return node_of;
}

// Buffers of insert_splits, reused from polyline to polyline.
struct SplitScratch {
    std::vector<SplitRequest> interior;
    std::vector<std::pair<int32_t, int32_t>> on_vertex;  // (vertex, node)
    std::vector<int32_t> moved;
};

// Inserts the split vertices and records which vertex carries which node. A
// split within `snap` of a vertex is put on that vertex instead (the first
// request for a vertex wins).
void insert_splits(WorkingPolyline& w, std::span<const SplitRequest> requests, double snap, SplitScratch& scratch)
{
    const int32_t segments = w.segment_count();
    const auto n = static_cast<int32_t>(w.points.size());
    std::vector<SplitRequest>& interior = scratch.interior;
    std::vector<std::pair<int32_t, int32_t>>& on_vertex = scratch.on_vertex;
    interior.clear();
    on_vertex.clear();
    for (const SplitRequest& r : requests) {
        const double length = (w.segment_end(r.segment) - w.segment_start(r.segment)).norm();
        int32_t vertex = -1;
        if (r.t * length <= snap) vertex = r.segment;
        else if ((1.0 - r.t) * length <= snap) vertex = (r.segment + 1) % n;
        if (vertex < 0) interior.push_back(r);
        else on_vertex.emplace_back(vertex, r.node);
    }
    std::sort(interior.begin(), interior.end(),
              [](const SplitRequest& x, const SplitRequest& y) { return std::tie(x.segment, x.t) < std::tie(y.segment, y.t); });
    const auto extra = interior.size();
    w.node_of_vertex.assign(static_cast<size_t>(n) + extra, -1);
    if (extra == 0) {
        for (const auto& [vertex, node] : on_vertex) {
            int32_t& slot = w.node_of_vertex[static_cast<size_t>(vertex)];
            if (slot < 0) slot = node;
        }
        return;
    }
    // In place, from the back: a vertex only moves up, so each is read (and
    // kept for the segment before it) before its old slot is written.
    std::vector<int32_t>& moved = scratch.moved;  // per old vertex: its new index
    moved.resize(static_cast<size_t>(n));
    w.points.resize(static_cast<size_t>(n) + extra);
    w.segment_original.resize(static_cast<size_t>(segments) + extra);
    size_t filled = static_cast<size_t>(n) + extra;  // the last slot filled
    size_t next = extra;                           // interior[0, next): on the segments before v
    Vec3 end = w.points[0];                        // of segment v: vertex v + 1, or the first
    for (int32_t v = n - 1; v >= 0; --v) {
        const Vec3 start = w.points[static_cast<size_t>(v)];
        if (v < segments) {
            const int32_t from = w.segment_original[static_cast<size_t>(v)];
            for (; next > 0 && interior[next - 1].segment == v; --next) {
                --filled;
                w.node_of_vertex[filled] = interior[next - 1].node;
                w.points[filled] = start + interior[next - 1].t * (end - start);
                w.segment_original[filled] = from;
            }
            w.segment_original[filled - 1] = from;
        }
        --filled;
        w.points[filled] = start;
        moved[static_cast<size_t>(v)] = static_cast<int32_t>(filled);
        end = start;
    }
    for (int32_t& v : w.vertex_of_input) v = moved[static_cast<size_t>(v)];
    for (const auto& [vertex, node] : on_vertex) {
        int32_t& slot = w.node_of_vertex[static_cast<size_t>(moved[static_cast<size_t>(vertex)])];
        if (slot < 0) slot = node;
    }
}

void measure_segments(WorkingPolyline& w)
{
    const auto segments = static_cast<size_t>(w.segment_count());
    const size_t count = w.points.size();
    w.lengths.resize(segments);
    w.directions.resize(segments);
    for (size_t s = 0; s < segments; ++s) {
        const Vec3 d = w.points[s + 1 < count ? s + 1 : 0] - w.points[s];
        const double n = d.norm();
        w.lengths[s] = n;
        w.directions[s] = n > 0.0 ? Vec3(d * (1.0 / n)) : Vec3::UnitX();
    }
}

// `splits`: at least the number of vertices that carry a node.
void split_into_pieces(Network& net, size_t splits)
{
    std::vector<int32_t> cuts;  // of one polyline: vertices carrying a node
    net.pieces.reserve(splits + net.polylines.size());
    for (int32_t l = 0; l < static_cast<int32_t>(net.polylines.size()); ++l) {
        WorkingPolyline& w = net.polylines[static_cast<size_t>(l)];
        const int32_t segments = w.segment_count();
        const auto n = static_cast<int32_t>(w.points.size());
        w.piece_of_segment.assign(static_cast<size_t>(segments), -1);
        cuts.clear();
        for (int32_t v = 0; v < n; ++v)
            if (w.node_of_vertex[static_cast<size_t>(v)] >= 0) cuts.push_back(v);

        auto add_piece = [&](int32_t first_vertex, int32_t count) {
            if (count <= 0) return;
            Piece piece;
            piece.polyline = l;
            piece.first_segment = first_vertex % segments;
            piece.segment_count = count;
            piece.node_begin = w.node_of_vertex[static_cast<size_t>(first_vertex % n)];
            piece.node_end = w.node_of_vertex[static_cast<size_t>((first_vertex + count) % n)];
            // In two runs, the second after a closed polyline wraps to segment 0.
            const auto index = static_cast<int32_t>(net.pieces.size());
            const int32_t first_run = std::min(count, segments - piece.first_segment);
            for (int32_t s = piece.first_segment; s < piece.first_segment + first_run; ++s) {
                w.piece_of_segment[static_cast<size_t>(s)] = index;
                piece.length += w.segment_length(s);
            }
            for (int32_t s = 0; s < count - first_run; ++s) {
                w.piece_of_segment[static_cast<size_t>(s)] = index;
                piece.length += w.segment_length(s);
            }
            net.pieces.push_back(piece);
        };

        if (w.closed) {
            if (cuts.empty()) {
                add_piece(0, segments);
            } else {
                for (size_t c = 0; c < cuts.size(); ++c) {
                    const int32_t from = cuts[c];
                    const int32_t to = c + 1 < cuts.size() ? cuts[c + 1] : cuts[0] + n;
                    add_piece(from, to - from);
                }
            }
        } else {
            int32_t from = 0;
            for (int32_t cut : cuts) {
                add_piece(from, cut - from);
                from = cut;
            }
            add_piece(from, segments - from);
        }
    }
    // Each node's ends by counting: pieces come in ascending order, so every
    // node's run is sorted by (piece, at_begin) as filled, once a piece that
    // leaves and returns to one node files its end (false) first.
    std::vector<int32_t> filled(net.nodes.size() + 1, 0);
    for (const Piece& piece : net.pieces) {
        if (piece.node_begin >= 0) ++filled[static_cast<size_t>(piece.node_begin) + 1];
        if (piece.node_end >= 0) ++filled[static_cast<size_t>(piece.node_end) + 1];
    }
    for (size_t n = 1; n < filled.size(); ++n) filled[n] += filled[n - 1];
    net.node_ends.resize(static_cast<size_t>(filled.back()));
    for (size_t n = 0; n < net.nodes.size(); ++n)
        net.nodes[n].ends = {net.node_ends.data() + filled[n], static_cast<size_t>(filled[n + 1] - filled[n])};
    auto file = [&net, &filled](int32_t node, PieceEnd end) {
        net.node_ends[static_cast<size_t>(filled[static_cast<size_t>(node)]++)] = end;
    };
    for (int32_t p = 0; p < static_cast<int32_t>(net.pieces.size()); ++p) {
        const Piece& piece = net.pieces[static_cast<size_t>(p)];
        if (piece.node_end >= 0) file(piece.node_end, {p, false});
        if (piece.node_begin >= 0) file(piece.node_begin, {p, true});
    }
}

int32_t find_root(std::vector<int32_t>& parent, int32_t x)
{
    while (parent[static_cast<size_t>(x)] != x) {
        parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
        x = parent[static_cast<size_t>(x)];
    }
    return x;
}

void label_components(Network& net)
{
    // Union-find over pieces: pieces sharing a node are connected.
    std::vector<int32_t> parent(net.pieces.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (const Node& node : net.nodes)
        for (size_t e = 1; e < node.ends.size(); ++e) {
            const int32_t a = find_root(parent, node.ends[0].piece);
            const int32_t b = find_root(parent, node.ends[e].piece);
            if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
        }
    net.component_of_piece.assign(net.pieces.size(), -1);
    std::vector<int32_t> label(net.pieces.size(), -1);
    net.component_count = 0;
    for (size_t p = 0; p < net.pieces.size(); ++p) {
        const int32_t root = find_root(parent, static_cast<int32_t>(p));
        if (label[static_cast<size_t>(root)] < 0) label[static_cast<size_t>(root)] = net.component_count++;
        net.component_of_piece[p] = label[static_cast<size_t>(root)];
    }
}

}  // namespace

}  // namespace contour::normals

namespace contour {
namespace {

// The defaults of NormalOptions' distances, as parts of the data's diagonal.
constexpr double kCrossingFraction = 0.005;
constexpr double kSegmentFraction = 0.05;

}  // namespace

double polyline_diagonal(const std::vector<Polyline3>& polylines) { return normals::data_diagonal(polylines); }

NormalOptions with_default_scales(NormalOptions options, double diagonal)
{
    if (!(diagonal > 0.0)) return options;
    if (options.crossing_tolerance == 0.0) options.crossing_tolerance = kCrossingFraction * diagonal;
    if (options.max_segment_length == 0.0) options.max_segment_length = kSegmentFraction * diagonal;
    return options;
}

}  // namespace contour

namespace contour::normals {

int32_t polyline_of_id(const Network& net, int64_t id)
{
    const auto it = std::lower_bound(net.polyline_by_id.begin(), net.polyline_by_id.end(), std::pair<int64_t, int32_t>(id, -1));
    return it != net.polyline_by_id.end() && it->first == id ? it->second : -1;
}

double data_diagonal(const std::vector<Polyline3>& polylines)
{
    Eigen::AlignedBox3d box;
    for (const Polyline3& line : polylines)
        for (const Vec3& p : line.points)
            if (p.allFinite()) box.extend(p);
    return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

Result<Network> build_network(const std::vector<Polyline3>& polylines, const NetworkSettings& settings)
{
    if (polylines.empty()) return Status::error(Errc::invalid_argument, "no polylines");
    Network net;
    net.polyline_by_id.reserve(polylines.size());
    for (size_t l = 0; l < polylines.size(); ++l) net.polyline_by_id.emplace_back(polylines[l].id, static_cast<int32_t>(l));
    std::sort(net.polyline_by_id.begin(), net.polyline_by_id.end());
    {
        // Named as a scan in input order would: the first polyline whose id came before.
        int32_t repeat = -1;
        for (size_t k = 1; k < net.polyline_by_id.size(); ++k)
            if (net.polyline_by_id[k].first == net.polyline_by_id[k - 1].first &&
                (repeat < 0 || net.polyline_by_id[k].second < repeat))
                repeat = net.polyline_by_id[k].second;
        if (repeat >= 0)
            return Status::error(Errc::invalid_argument,
                                 "polyline id " + std::to_string(polylines[static_cast<size_t>(repeat)].id) + " is used twice");
    }
    // One pass checks every vertex and finds the data's box.
    Eigen::AlignedBox3d box;
    for (const Polyline3& line : polylines)
        for (size_t i = 0; i < line.points.size(); ++i) {
            if (!is_usable_point(line.points[i]))
                return Status::error(Errc::invalid_argument, "polyline " + std::to_string(line.id) + " vertex " +
                                                                 std::to_string(i) + " has a non-finite coordinate or one beyond 1e12");
            box.extend(line.points[i]);
        }
    net.diagonal = box.isEmpty() ? 0.0 : box.diagonal().norm();
    net.origin = box.isEmpty() ? Vec3::Zero() : Vec3(box.center());
    if (!(net.diagonal > 0.0)) return Status::error(Errc::degenerate, "all vertices coincide");
    if (settings.tolerance < 0.0 || !std::isfinite(settings.tolerance) || settings.max_segment_length < 0.0 ||
        !std::isfinite(settings.max_segment_length))
        return Status::error(Errc::invalid_argument, "tolerance and segment length must be finite and not negative");
    NormalOptions scales;
    scales.crossing_tolerance = settings.tolerance;
    scales.max_segment_length = settings.max_segment_length;
    scales = with_default_scales(scales, net.diagonal);
    net.tolerance = scales.crossing_tolerance;
    const double max_length = scales.max_segment_length;
    const double duplicate_distance = 1e-9 * net.diagonal;

    size_t vertex_count = 0;
    net.polylines.reserve(polylines.size());
    CleanPass pass;
    for (const Polyline3& line : polylines) {
        pass.kept_sum = Vec3::Zero();
        CT_ASSIGN_OR_RETURN(WorkingPolyline w, clean_polyline(line, net.origin, duplicate_distance, max_length, pass));
        fit_plane(w, pass.kept_sum);
        subdivide_long_segments(w, max_length, pass.any_long);
        vertex_count += line.points.size();
        net.polylines.push_back(std::move(w));
    }
    net.centroid = pass.input_sum / static_cast<double>(vertex_count);

    const ArcTable arcs(net.polylines);
    const std::vector<Crossing> crossings =
        drop_tangential_runs(find_crossings(net.polylines, net.tolerance), net.polylines, arcs, 10.0 * net.tolerance);
    std::vector<Vec3> seeds;
    const std::vector<int32_t> node_of = cluster_crossings(crossings, net.tolerance, seeds);

    std::vector<size_t> split_end;
    const std::vector<SplitRequest> splits = split_requests(net, crossings, node_of, seeds, arcs, split_end);

    // Nodes are numbered by seed; a seed whose incidences all collapsed onto
    // one polyline pass would be a node of degree < 2 and is dropped below.
    net.nodes.resize(seeds.size());
    for (size_t n = 0; n < seeds.size(); ++n) net.nodes[n].position = seeds[n];
    const double snap = 0.1 * net.tolerance;
    SplitScratch scratch;
    for (size_t l = 0; l < net.polylines.size(); ++l) {
        WorkingPolyline& w = net.polylines[l];
        if (split_end[l + 1] == split_end[l]) {
            w.node_of_vertex.assign(w.points.size(), -1);
            continue;
        }
        insert_splits(w, {splits.data() + split_end[l], split_end[l + 1] - split_end[l]}, snap, scratch);
    }
    for (WorkingPolyline& w : net.polylines) measure_segments(w);
    split_into_pieces(net, 2 * crossings.size());  // two incidences a crossing
    label_components(net);
    return net;
}

}  // namespace contour::normals
