#include "contour/mesh/mesh_distance.hpp"

#include "contour/mesh/mesh_checks.hpp"
#include "triangle_grid.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace contour {
namespace {

using detail::TriangleGrid;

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
    return detail::max_surface_distance_to(from, TriangleGrid(to), options, stop_above);
}

double detail::max_surface_distance_to(const Mesh& from, const TriangleGrid& to, const DistanceOptions& options,
                                       double stop_above)
{
    double largest = 0;
    uint32_t previous = 0;  // the triangle that bounded the previous sample, usually near this one
    for_each_sample(from, to.mesh(), options, [&](const Vec3& p) {
        if (largest > stop_above || to.distance_to(p, previous) <= largest) return;
        const TriangleGrid::Nearest found = to.nearest(p, largest);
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
