#include "cube_polygonizer.hpp"

#include <cassert>
#include <cstddef>
#include <utility>

namespace contour::detail {

using std::size_t;
namespace {

int corner_bit(int corner, int axis) { return (corner >> axis) & 1; }

// The edge joining two corners that differ along exactly one axis.
int edge_between(int a, int b)
{
    const int diff = a ^ b;
    const int axis = diff == 1 ? 0 : (diff == 2 ? 1 : 2);
    const int low = a & b;
    return 4 * axis + corner_bit(low, (axis + 1) % 3) + 2 * corner_bit(low, (axis + 2) % 3);
}

using IVec = std::array<int, 3>;

// Positions doubled, so that edge midpoints and face centres are integers.
IVec corner_position2(int corner) { return {2 * corner_bit(corner, 0), 2 * corner_bit(corner, 1), 2 * corner_bit(corner, 2)}; }

IVec edge_midpoint2(int edge)
{
    const std::array<int, 2> ends = cell_edge_corners(edge);
    IVec p = corner_position2(ends[0]);
    p[static_cast<size_t>(edge / 4)] += 1;
    return p;
}

IVec cross(const IVec& a, const IVec& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

int dot(const IVec& a, const IVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

IVec sub(const IVec& a, const IVec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

struct Face {
    std::array<int, 4> corners;  // cyclic order
    IVec outward;                // the face's outward normal
    IVec centre2;
};

Face make_face(int axis, int side)
{
    const int b = (axis + 1) % 3;
    const int c = (axis + 2) % 3;
    const int base = side << axis;
    Face face{};
    face.corners = {base, base | (1 << b), base | (1 << b) | (1 << c), base | (1 << c)};
    face.outward = {0, 0, 0};
    face.outward[static_cast<size_t>(axis)] = side == 1 ? 1 : -1;
    face.centre2 = {1, 1, 1};
    face.centre2[static_cast<size_t>(axis)] = 2 * side;
    return face;
}

// Directs the segment a-b so that the surface's outward side (toward positive corners, given
// by `toward_outside` in the face plane) lies on its right seen from outside the cube: then
// loops chained from all faces run counter-clockwise around the outward normal.
void add_segment(std::array<int, 12>& next, int a, int b, const IVec& toward_outside, const IVec& face_outward)
{
    const IVec tangent = cross(toward_outside, face_outward);
    if (dot(sub(edge_midpoint2(b), edge_midpoint2(a)), tangent) < 0) std::swap(a, b);
    assert(next[static_cast<size_t>(a)] < 0);
    next[static_cast<size_t>(a)] = b;
}

// The segment that cuts corner `k` (index in the face's cyclic order) off the face.
void cut_corner(std::array<int, 12>& next, const Face& face, int k, bool corner_inside)
{
    const int corner = face.corners[static_cast<size_t>(k)];
    const int before = face.corners[static_cast<size_t>((k + 3) % 4)];
    const int after = face.corners[static_cast<size_t>((k + 1) % 4)];
    const IVec away = sub(face.centre2, corner_position2(corner));
    const IVec toward_outside = corner_inside ? away : IVec{-away[0], -away[1], -away[2]};
    add_segment(next, edge_between(before, corner), edge_between(corner, after), toward_outside, face.outward);
}

void face_segments(std::array<int, 12>& next, const Face& face, const std::array<double, 8>& values)
{
    std::array<double, 4> v{};
    std::array<bool, 4> inside{};
    int inside_count = 0;
    for (size_t k = 0; k < 4; ++k) {
        v[k] = values[static_cast<size_t>(face.corners[k])];
        inside[k] = is_inside(v[k]);
        inside_count += inside[k] ? 1 : 0;
    }
    if (inside_count == 0 || inside_count == 4) return;

    const bool ambiguous = inside[0] == inside[2] && inside[1] == inside[3] && inside[0] != inside[1];
    if (ambiguous) {
        // Asymptotic decider: the bilinear interpolant's saddle value has the sign of
        // p0 p1 - q0 q1 (p: the outside diagonal, q: the inside one); if it is outside, the
        // outside corners connect through the face centre and the inside ones are cut off.
        const size_t p = inside[0] ? 1 : 0;
        const double outside_product = v[p] * v[p + 2];
        const double inside_product = v[1 - p] * v[3 - p];
        const bool outside_connected = outside_product >= inside_product;
        for (int k = 0; k < 4; ++k) {
            const bool corner_inside = inside[static_cast<size_t>(k)];
            if (corner_inside == outside_connected) cut_corner(next, face, k, corner_inside);
        }
        return;
    }
    // One segment: it joins the two crossed edges; outside lies toward the outside corners.
    IVec toward_outside{0, 0, 0};
    int crossed[2] = {-1, -1};
    int found = 0;
    for (int k = 0; k < 4; ++k) {
        const IVec offset = sub(corner_position2(face.corners[static_cast<size_t>(k)]), face.centre2);
        const int sign = inside[static_cast<size_t>(k)] ? -1 : 1;
        for (size_t d = 0; d < 3; ++d) toward_outside[d] += sign * offset[d];
        const int k1 = (k + 1) % 4;
        if (inside[static_cast<size_t>(k)] != inside[static_cast<size_t>(k1)])
            crossed[found++] = edge_between(face.corners[static_cast<size_t>(k)], face.corners[static_cast<size_t>(k1)]);
    }
    assert(found == 2);
    add_segment(next, crossed[0], crossed[1], toward_outside, face.outward);
}

}  // namespace

std::array<int, 2> cell_edge_corners(int edge)
{
    const int axis = edge / 4;
    const int q = edge % 4;
    const int low = ((q & 1) << ((axis + 1) % 3)) | ((q >> 1) << ((axis + 2) % 3));
    return {low, low | (1 << axis)};
}

bool edges_share_face(int a, int b)
{
    // Edge e along axis x lies on the faces (x + 1, offset) and (x + 2, offset) (axes mod 3).
    const auto faces = [](int e) {
        const int axis = e / 4;
        const int q = e % 4;
        return std::array<int, 2>{2 * ((axis + 1) % 3) + (q & 1), 2 * ((axis + 2) % 3) + (q >> 1)};
    };
    const std::array<int, 2> fa = faces(a);
    const std::array<int, 2> fb = faces(b);
    return fa[0] == fb[0] || fa[0] == fb[1] || fa[1] == fb[0] || fa[1] == fb[1];
}

namespace {

// A triangulation of the loop whose diagonals never join two edges of one cube face, by
// dynamic programming over sub-polygons (a loop has at most 12 vertices). Returns false if
// none exists.
bool triangulate_loop(const uint8_t* loop, size_t n, CellPolygons& out)
{
    const auto allowed = [&](size_t i, size_t j) {
        return j == i + 1 || (i == 0 && j == n - 1) || !edges_share_face(loop[i], loop[j]);
    };
    // split[i][j]: the apex m of triangle (i, m, j) over side i-j, or 0 if i..j cannot be triangulated.
    std::array<std::array<uint8_t, 12>, 12> split{};
    std::array<std::array<bool, 12>, 12> done{};
    for (size_t i = 0; i + 1 < n; ++i) done[i][i + 1] = true;
    for (size_t span = 2; span < n; ++span)
        for (size_t i = 0; i + span < n; ++i) {
            const size_t j = i + span;
            if (!allowed(i, j)) continue;
            for (size_t m = i + 1; m < j && !done[i][j]; ++m)
                if (done[i][m] && done[m][j]) {
                    done[i][j] = true;
                    split[i][j] = static_cast<uint8_t>(m);
                }
        }
    if (!done[0][n - 1]) return false;
    std::array<std::array<uint8_t, 2>, 12> stack{};
    size_t depth = 0;
    stack[depth++] = {0, static_cast<uint8_t>(n - 1)};
    while (depth > 0) {
        const auto [i, j] = stack[--depth];
        if (j == i + 1) continue;
        const uint8_t m = split[i][j];
        out.triangles[static_cast<size_t>(out.triangle_count++)] = {loop[i], loop[m], loop[j]};
        stack[depth++] = {i, m};
        stack[depth++] = {m, j};
    }
    return true;
}

}  // namespace

CellPolygons polygonize_cell(const std::array<double, 8>& corner_values)
{
    std::array<int, 12> next{};
    next.fill(-1);
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) face_segments(next, make_face(axis, side), corner_values);

    CellPolygons loops;
    std::array<bool, 12> used{};
    size_t written = 0;
    for (int start = 0; start < 12; ++start) {
        if (next[static_cast<size_t>(start)] < 0 || used[static_cast<size_t>(start)]) continue;
        uint8_t length = 0;
        int edge = start;
        do {
            used[static_cast<size_t>(edge)] = true;
            loops.edges[written++] = static_cast<uint8_t>(edge);
            ++length;
            edge = next[static_cast<size_t>(edge)];
            assert(edge >= 0);
        } while (edge != start);
        loops.loop_length[static_cast<size_t>(loops.loop_count++)] = length;
        const uint8_t* loop = &loops.edges[written - length];
        if (!triangulate_loop(loop, length, loops)) {
            // Such a loop has at least seven vertices, so a cell holds at most one.
            assert(loops.centre_loop < 0);
            loops.centre_loop = loops.loop_count - 1;
            for (size_t k = 0; k < length; ++k)
                loops.triangles[static_cast<size_t>(loops.triangle_count++)] = {centre_vertex, loop[k], loop[(k + 1) % length]};
        }
    }
    return loops;
}

}  // namespace contour::detail
