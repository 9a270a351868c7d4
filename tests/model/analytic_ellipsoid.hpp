// An ellipsoid and its planar sections with exact outward normals: data whose
// true surface is known, sampled the way a mine samples an orebody.
#pragma once

#include "contour/model/constraints.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace contour::testing {

struct Ellipsoid {
    Vec3 centre = Vec3::Zero();
    Vec3 axes = Vec3(75, 25, 12);  // semi-axes along x (strike), y, z (metres)

    Vec3 outward_normal(const Vec3& p) const
    {
        const Vec3 q = p - centre;
        return q.cwiseQuotient(axes.cwiseProduct(axes)).normalized();
    }
    // < 0 inside, > 0 outside; not a distance, only a sign.
    double level(const Vec3& p) const { return (p - centre).cwiseQuotient(axes).norm() - 1; }
    // Where the ray from the centre along unit `direction` leaves the ellipsoid.
    double radius_along(const Vec3& direction) const { return 1 / direction.cwiseQuotient(axes).norm(); }
    double diagonal() const { return 2 * axes.norm(); }
};

// The closed section of the ellipsoid by the plane {p : p[axis] = centre[axis] + offset}, as a polyline
// of about `vertices` vertices with exact normals; empty if the plane misses the body.
inline std::vector<OrientedPolyline> ellipsoid_section(const Ellipsoid& body, int axis, double offset, int vertices,
                                                       int64_t id)
{
    const double t = offset / body.axes[axis];
    if (std::abs(t) >= 1) return {};
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double shrink = std::sqrt(1 - t * t);
    OrientedPolyline section;
    section.line.id = id;
    section.line.closed = true;
    section.line.kind = LineKind::contact;
    for (int i = 0; i < vertices; ++i) {
        const double angle = 2 * std::numbers::pi * i / vertices;
        Vec3 p = body.centre;
        p[axis] += offset;
        p[u] += body.axes[u] * shrink * std::cos(angle);
        p[v] += body.axes[v] * shrink * std::sin(angle);
        section.line.points.push_back(p);
        section.normals.push_back(body.outward_normal(p));
    }
    return {section};
}

// Horizontal levels every `level_spacing` metres and vertical cross-cuts (planes x = const) every
// `crosscut_spacing` metres, as a mine would map them; planes sit half a spacing off the centre.
inline std::vector<OrientedPolyline> mine_sections(const Ellipsoid& body, double level_spacing, double crosscut_spacing,
                                                   int vertices, int64_t first_id = 1)
{
    std::vector<OrientedPolyline> all;
    int64_t id = first_id;
    auto add = [&](int axis, double spacing) {
        const int n = static_cast<int>(std::ceil(body.axes[axis] / spacing));
        for (int i = -n; i < n; ++i)
            for (auto& s : ellipsoid_section(body, axis, (i + 0.5) * spacing, vertices, id))
                all.push_back(std::move(s)), ++id;
    };
    add(2, level_spacing);
    add(0, crosscut_spacing);
    return all;
}

}  // namespace contour::testing

namespace contour::testing {

// Directions spread over the sphere (a Fibonacci lattice), for probing a model along rays.
inline std::vector<Vec3> sphere_directions(int count)
{
    std::vector<Vec3> directions;
    const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double z = 1 - 2 * (i + 0.5) / count;
        const double r = std::sqrt(1 - z * z);
        directions.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    return directions;
}

// Points on the true surface and at +-offset along its normal: where models must agree.
inline std::vector<Vec3> near_surface_points(const Ellipsoid& body, int count, double offset)
{
    std::vector<Vec3> points;
    for (const Vec3& d : sphere_directions(count)) {
        const Vec3 p = body.centre + body.radius_along(d) * d;
        const Vec3 n = body.outward_normal(p);
        for (const double s : {-1.0, 0.0, 1.0}) points.push_back(p + s * offset * n);
    }
    return points;
}

struct SurfaceError {
    double max = 0;  // metres
    double rms = 0;
    int missed = 0;  // rays along which the model has no sign change
};

// Radial distance between the model's zero set and the true surface along rays from the centre
// (an upper bound on the true distance, tight where the surface faces the centre).
template <class Field>
SurfaceError radial_surface_error(const Field& field, const Ellipsoid& body, int rays)
{
    SurfaceError error;
    double sum2 = 0;
    for (const Vec3& d : sphere_directions(rays)) {
        const double truth = body.radius_along(d);
        double inner = 0.3 * truth, outer = 1.7 * truth;
        if (!(field.value(body.centre + inner * d) < 0 && field.value(body.centre + outer * d) > 0)) {
            ++error.missed;
            continue;
        }
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (inner + outer);
            (field.value(body.centre + mid * d) < 0 ? inner : outer) = mid;
        }
        const double e = std::abs(0.5 * (inner + outer) - truth);
        error.max = std::max(error.max, e);
        sum2 += e * e;
    }
    error.rms = std::sqrt(sum2 / rays);
    return error;
}

}  // namespace contour::testing
