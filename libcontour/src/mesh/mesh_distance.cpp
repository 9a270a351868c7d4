#include "contour/mesh/mesh_distance.hpp"

#include "contour/mesh/mesh_checks.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace contour {
namespace {

// Triangles of one mesh binned in a uniform grid, for nearest-surface queries.
class TriangleGrid {
public:
    explicit TriangleGrid(const Mesh& mesh) : mesh_(mesh)
    {
        Eigen::AlignedBox3d box;
        double edge_sum = 0;
        for (const auto& t : mesh.triangles) {
            for (uint32_t v : t) box.extend(mesh.vertices[v]);
            edge_sum += (mesh.vertices[t[1]] - mesh.vertices[t[0]]).norm();
        }
        box_ = box;
        // About two mean edge lengths per cell, doubled until the cells are not many more
        // than the triangles (a flat or needle-like mesh would otherwise ask for billions).
        const double mean_edge = edge_sum / static_cast<double>(mesh.triangles.size());
        cell_ = std::max(2 * mean_edge, 1e-9 * (1 + box.sizes().maxCoeff()));
        const double max_cells = std::clamp(4.0 * static_cast<double>(mesh.triangles.size()), 32768.0, 16777216.0);
        for (;;) {
            double total = 1;
            for (int a = 0; a < 3; ++a) total *= std::max(1.0, std::ceil(box.sizes()[a] / cell_));
            if (total <= max_cells) break;
            cell_ *= 2;
        }
        for (int a = 0; a < 3; ++a) dims_[static_cast<size_t>(a)] = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(box.sizes()[a] / cell_)));
        cells_.assign(static_cast<size_t>(dims_[0] * dims_[1] * dims_[2]) + 1, 0);
        // Counting sort of triangle ids into cells overlapped by their bounding boxes.
        for (int pass = 0; pass < 2; ++pass) {
            for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
                const auto& tri = mesh.triangles[t];
                Eigen::AlignedBox3d tb(mesh.vertices[tri[0]]);
                tb.extend(mesh.vertices[tri[1]]);
                tb.extend(mesh.vertices[tri[2]]);
                const auto lo = cell_of(tb.min());
                const auto hi = cell_of(tb.max());
                for (int64_t k = lo[2]; k <= hi[2]; ++k)
                    for (int64_t j = lo[1]; j <= hi[1]; ++j)
                        for (int64_t i = lo[0]; i <= hi[0]; ++i) {
                            const size_t c = linear(i, j, k);
                            if (pass == 0)
                                ++cells_[c + 1];
                            else
                                ids_[fill_[c]++] = t;
                        }
            }
            if (pass == 0) {
                for (size_t c = 1; c < cells_.size(); ++c) cells_[c] += cells_[c - 1];
                ids_.resize(cells_.back());
                fill_.assign(cells_.begin(), cells_.end() - 1);
            }
        }
    }

    struct Nearest {
        double distance = std::numeric_limits<double>::infinity();
        uint32_t triangle = 0;
    };

    // The nearest triangle to p (in the mesh's frame). With `enough`, the search may stop at
    // the first triangle within that distance (the caller only needs to know one exists).
    Nearest nearest(const Vec3& p, double enough = -1) const
    {
        // Rings of cells around the clamped point, until the best distance found is below the
        // distance to any cell not yet visited (measured from the clamped point: a point of the
        // box is no closer to it than to p, by the projection onto a convex set).
        const Vec3 clamped = p.cwiseMax(box_.min()).cwiseMin(box_.max());
        const auto centre = cell_of(clamped);
        const int64_t max_ring = std::max({dims_[0], dims_[1], dims_[2]});
        Nearest best;
        for (int64_t ring = 0; ring <= max_ring; ++ring) {
            for (int64_t k = centre[2] - ring; k <= centre[2] + ring; ++k)
                for (int64_t j = centre[1] - ring; j <= centre[1] + ring; ++j)
                    for (int64_t i = centre[0] - ring; i <= centre[0] + ring; ++i) {
                        const bool on_ring = std::max({std::abs(i - centre[0]), std::abs(j - centre[1]), std::abs(k - centre[2])}) == ring;
                        if (!on_ring || i < 0 || j < 0 || k < 0 || i >= dims_[0] || j >= dims_[1] || k >= dims_[2]) continue;
                        const size_t c = linear(i, j, k);
                        for (size_t n = cells_[c]; n < cells_[c + 1]; ++n) {
                            const double d = distance_to(p, ids_[n]);
                            if (d < best.distance) best = {d, ids_[n]};
                            if (best.distance <= enough) return best;
                        }
                    }
            // Cells beyond this ring lie outside the block of cells visited so far.
            double beyond = std::numeric_limits<double>::infinity();
            for (int a = 0; a < 3; ++a) {
                const size_t axis = static_cast<size_t>(a);
                const double low = box_.min()[a] + static_cast<double>(centre[axis] - ring) * cell_;
                const double high = box_.min()[a] + static_cast<double>(centre[axis] + ring + 1) * cell_;
                if (centre[axis] - ring > 0) beyond = std::min(beyond, clamped[a] - low);
                if (centre[axis] + ring + 1 < dims_[axis]) beyond = std::min(beyond, high - clamped[a]);
            }
            if (best.distance <= beyond) break;
        }
        return best;
    }

    double distance_to(const Vec3& p, uint32_t triangle) const
    {
        const auto& tri = mesh_.triangles[triangle];
        return point_triangle_distance(p, mesh_.vertices[tri[0]], mesh_.vertices[tri[1]], mesh_.vertices[tri[2]]);
    }

private:
    std::array<int64_t, 3> cell_of(const Vec3& p) const
    {
        std::array<int64_t, 3> c{};
        for (int a = 0; a < 3; ++a) {
            const double f = std::floor((p[a] - box_.min()[a]) / cell_);
            c[static_cast<size_t>(a)] = std::clamp<int64_t>(static_cast<int64_t>(f), 0, dims_[static_cast<size_t>(a)] - 1);
        }
        return c;
    }
    size_t linear(int64_t i, int64_t j, int64_t k) const { return static_cast<size_t>(i + dims_[0] * (j + dims_[1] * k)); }

    const Mesh& mesh_;
    Eigen::AlignedBox3d box_;
    double cell_ = 1;
    std::array<int64_t, 3> dims_{};
    std::vector<size_t> cells_;  // offsets into ids_
    std::vector<size_t> fill_;
    std::vector<uint32_t> ids_;
};

struct Accumulator {
    double max = 0, sum = 0, sum_squares = 0;
    size_t count = 0;
    void add(double d)
    {
        max = std::max(max, d);
        sum += d;
        sum_squares += d * d;
        ++count;
    }
};

Status check_input(const Mesh& mesh, const char* which)
{
    CT_RETURN_IF_ERROR(validate_mesh(mesh).with_context(which));
    if (mesh.triangles.empty()) return Status::error(Errc::invalid_argument, std::string(which) + ": mesh has no triangles");
    return Status::success();
}

// Calls visit(p) for every sample of `from`'s surface, in `to`'s frame: the used vertices, then
// a barycentric grid on each triangle (neighbouring samples follow each other).
template <class Visit>
void for_each_sample(const Mesh& from, const Mesh& to, const DistanceOptions& options, Visit&& visit)
{
    const Vec3 shift = from.origin - to.origin;
    std::vector<bool> used(from.vertices.size(), false);
    for (const auto& t : from.triangles)
        for (uint32_t v : t) used[v] = true;
    for (size_t v = 0; v < from.vertices.size(); ++v)
        if (used[v]) visit(from.vertices[v] + shift);
    for (const auto& t : from.triangles) {
        const Vec3 a = from.vertices[t[0]] + shift;
        const Vec3 b = from.vertices[t[1]] + shift;
        const Vec3 c = from.vertices[t[2]] + shift;
        int n = options.subdivisions;
        if (options.spacing > 0) {
            const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
            n = std::max(n, static_cast<int>(std::min(64.0, std::ceil(longest / options.spacing))));
        }
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                if ((i == n && j == 0) || (i == 0 && j == n) || (i == 0 && j == 0)) continue;  // the vertices
                const double u = static_cast<double>(i) / n;
                const double w = static_cast<double>(j) / n;
                visit(a + u * (b - a) + w * (c - a));
            }
    }
}

void one_sided(const Mesh& from, const Mesh& to, const DistanceOptions& options, Accumulator& acc)
{
    const TriangleGrid grid(to);
    for_each_sample(from, to, options, [&](const Vec3& p) { acc.add(grid.nearest(p).distance); });
}

Status check_options(const DistanceOptions& options)
{
    if (options.subdivisions < 1 || options.subdivisions > 64)
        return Status::error(Errc::invalid_argument, "distance subdivisions must be in 1..64");
    if (!std::isfinite(options.spacing) || options.spacing < 0)
        return Status::error(Errc::invalid_argument, "distance sample spacing must be a non-negative number");
    return Status::success();
}

SurfaceDistance summary(const Accumulator& acc)
{
    SurfaceDistance d;
    d.max = acc.max;
    d.samples = acc.count;
    if (acc.count > 0) {
        d.mean = acc.sum / static_cast<double>(acc.count);
        d.rms = std::sqrt(acc.sum_squares / static_cast<double>(acc.count));
    }
    return d;
}

}  // namespace

double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    // Closest point by Voronoi regions of the triangle (Ericson, Real-Time Collision Detection 5.1.5).
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return ap.norm();
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return bp.norm();
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return cp.norm();
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
    const double denominator = va + vb + vc;
    if (!(denominator > 0)) {  // a degenerate triangle: its three edges
        const auto segment = [&p](const Vec3& s, const Vec3& e) {
            const Vec3 d = e - s;
            const double len2 = d.squaredNorm();
            const double t = len2 > 0 ? std::clamp((p - s).dot(d) / len2, 0.0, 1.0) : 0.0;
            return (p - (s + t * d)).norm();
        };
        return std::min({segment(a, b), segment(b, c), segment(c, a)});
    }
    const double v = vb / denominator, w = vc / denominator;
    return (p - (a + ab * v + ac * w)).norm();
}

Result<SurfaceDistance> surface_distance(const Mesh& from, const Mesh& to, const DistanceOptions& options)
{
    CT_RETURN_IF_ERROR(check_input(from, "from"));
    CT_RETURN_IF_ERROR(check_input(to, "to"));
    CT_RETURN_IF_ERROR(check_options(options));
    Accumulator acc;
    one_sided(from, to, options, acc);
    return summary(acc);
}

Result<double> max_surface_distance(const Mesh& from, const Mesh& to, const DistanceOptions& options, double stop_above)
{
    CT_RETURN_IF_ERROR(check_input(from, "from"));
    CT_RETURN_IF_ERROR(check_input(to, "to"));
    CT_RETURN_IF_ERROR(check_options(options));
    if (std::isnan(stop_above)) return Status::error(Errc::invalid_argument, "distance: stop_above is NaN");
    const TriangleGrid grid(to);
    double largest = 0;
    uint32_t previous = 0;  // the triangle that bounded the previous sample, usually near this one
    for_each_sample(from, to, options, [&](const Vec3& p) {
        if (largest > stop_above || grid.distance_to(p, previous) <= largest) return;
        const TriangleGrid::Nearest found = grid.nearest(p, largest);
        previous = found.triangle;
        largest = std::max(largest, found.distance);
    });
    return largest;
}

Result<SurfaceDistance> hausdorff_distance(const Mesh& a, const Mesh& b, const DistanceOptions& options)
{
    CT_RETURN_IF_ERROR(check_input(a, "a"));
    CT_RETURN_IF_ERROR(check_input(b, "b"));
    CT_RETURN_IF_ERROR(check_options(options));
    Accumulator acc;
    one_sided(a, b, options, acc);
    one_sided(b, a, options, acc);
    return summary(acc);
}

}  // namespace contour
