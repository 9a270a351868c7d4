#include "ellipsoid_sections.hpp"

#include <cmath>

namespace contour::testing {

Vec3 Ellipsoid::outward_normal(const Vec3& p) const
{
    const Vec3 q = p - centre;
    return Vec3(q.x() / (semi_axes.x() * semi_axes.x()), q.y() / (semi_axes.y() * semi_axes.y()),
                q.z() / (semi_axes.z() * semi_axes.z()))
        .normalized();
}

Polyline3 Ellipsoid::section(int axis, double offset, int vertices, int64_t id) const
{
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    const double shrink = std::sqrt(1.0 - (offset * offset) / (semi_axes[axis] * semi_axes[axis]));
    Polyline3 line;
    line.id = id;
    line.closed = true;
    for (int i = 0; i < vertices; ++i) {
        // A phase per section, so that no crossing falls exactly on a vertex
        // (digitised data never has such ties).
        const double angle = 2.0 * M_PI * i / vertices + 0.3 + 0.17 * static_cast<double>(id);
        Vec3 p = centre;
        p[axis] += offset;
        p[u] += semi_axes[u] * shrink * std::cos(angle);
        p[v] += semi_axes[v] * shrink * std::sin(angle);
        line.points.push_back(p);
    }
    return line;
}

std::vector<Polyline3> ellipsoid_sections(const Ellipsoid& e, const std::vector<double>& x_offsets,
                                          const std::vector<double>& y_offsets, const std::vector<double>& z_offsets,
                                          int vertices)
{
    std::vector<Polyline3> lines;
    int64_t id = 1;
    for (double o : x_offsets) lines.push_back(e.section(0, o, vertices, id++));
    for (double o : y_offsets) lines.push_back(e.section(1, o, vertices, id++));
    for (double o : z_offsets) lines.push_back(e.section(2, o, vertices, id++));
    return lines;
}

double fraction_within(const Ellipsoid& e, const std::vector<Polyline3>& lines,
                       const std::vector<std::vector<Vec3>>& vertex_normals, double max_degrees)
{
    const double min_cos = std::cos(max_degrees * M_PI / 180.0);
    size_t good = 0;
    size_t total = 0;
    for (size_t l = 0; l < lines.size(); ++l)
        for (size_t i = 0; i < lines[l].points.size(); ++i) {
            ++total;
            if (vertex_normals[l][i].dot(e.outward_normal(lines[l].points[i])) >= min_cos) ++good;
        }
    return total == 0 ? 0.0 : static_cast<double>(good) / static_cast<double>(total);
}

}  // namespace contour::testing
