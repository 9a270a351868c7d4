// Checks every reference set must pass, whatever file it came from.
#pragma once

#include "contour/testdata/reference_set.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace contour::testdata {

// Largest distance of a polyline's vertices from the plane through its first
// vertex with the set's plane normal.
inline double distance_from_plane(const ReferenceSet& set, size_t i)
{
    double worst = 0.0;
    for (const Vec3& p : set.polylines[i].points) {
        worst = std::max(worst, std::abs(set.plane_normal[i].dot(p - set.polylines[i].points[0])));
    }
    return worst;
}

inline double extent(const ReferenceSet& set)
{
    Eigen::AlignedBox3d box;
    for (const Polyline3& polyline : set.polylines) {
        for (const Vec3& p : polyline.points) box.extend(p);
    }
    return box.diagonal().norm();
}

// Which side of each segment the outward direction is on: +1 left (n x t), -1 right.
inline std::vector<int> outward_sides(const ReferenceSet& set, size_t i)
{
    const Polyline3& polyline = set.polylines[i];
    std::vector<int> sides;
    for (size_t j = 0; j < polyline.segment_count(); ++j) {
        const Vec3 t = polyline.points[(j + 1) % polyline.points.size()] - polyline.points[j];
        sides.push_back(set.plane_normal[i].cross(t).dot(set.outward_in_plane[i][j]) > 0 ? 1 : -1);
    }
    return sides;
}

// Shape, planarity, and an outward direction that is a unit in-plane
// perpendicular, on one side of the curve all along it.
inline void expect_well_formed(const ReferenceSet& set, double planarity_fraction)
{
    const size_t n = set.polylines.size();
    ASSERT_EQ(set.outward_in_plane.size(), n);
    ASSERT_EQ(set.plane_normal.size(), n);
    ASSERT_EQ(set.plane_index.size(), n);
    ASSERT_EQ(set.description.size(), n);
    const double tolerance = planarity_fraction * extent(set);
    for (size_t i = 0; i < n; ++i) {
        const Polyline3& polyline = set.polylines[i];
        SCOPED_TRACE(set.description[i]);
        EXPECT_EQ(polyline.id, static_cast<int64_t>(i));
        ASSERT_GE(polyline.points.size(), polyline.closed ? 3u : 2u);
        ASSERT_EQ(set.outward_in_plane[i].size(), polyline.segment_count());
        EXPECT_NEAR(set.plane_normal[i].norm(), 1.0, 1e-12);
        EXPECT_LE(distance_from_plane(set, i), tolerance);
        for (size_t j = 0; j < polyline.segment_count(); ++j) {
            const Vec3& outward = set.outward_in_plane[i][j];
            const Vec3 t = (polyline.points[(j + 1) % polyline.points.size()] - polyline.points[j]).normalized();
            EXPECT_NEAR(outward.norm(), 1.0, 1e-12);
            EXPECT_NEAR(outward.dot(t), 0.0, 1e-9);
            EXPECT_NEAR(outward.dot(set.plane_normal[i]), 0.0, 1e-9);
        }
        const std::vector<int> sides = outward_sides(set, i);
        EXPECT_TRUE(std::all_of(sides.begin(), sides.end(), [&](int side) { return side == sides[0]; }))
            << "the outside switches sides along one curve";
    }
}

// 2D coordinates in the plane of `normal`.
inline Eigen::Vector2d in_plane(const Vec3& p, const Vec3& normal)
{
    const Vec3 u = normal.unitOrthogonal();
    return {p.dot(u), p.dot(normal.cross(u))};
}

inline bool inside_loop(const Vec3& point, const Polyline3& loop, const Vec3& normal)
{
    const Eigen::Vector2d q = in_plane(point, normal);
    bool inside = false;
    for (size_t a = 0, b = loop.points.size() - 1; a < loop.points.size(); b = a++) {
        const Eigen::Vector2d pa = in_plane(loop.points[a], normal);
        const Eigen::Vector2d pb = in_plane(loop.points[b], normal);
        if ((pa.y() > q.y()) != (pb.y() > q.y()) &&
            q.x() < (pb.x() - pa.x()) * (q.y() - pa.y()) / (pb.y() - pa.y()) + pa.x()) {
            inside = !inside;
        }
    }
    return inside;
}

inline double loop_area(const Polyline3& loop, const Vec3& normal)
{
    double twice = 0.0;
    for (size_t j = 0; j < loop.points.size(); ++j) {
        twice += normal.dot(
            (loop.points[j] - loop.points[0]).cross(loop.points[(j + 1) % loop.points.size()] - loop.points[0]));
    }
    return 0.5 * twice;
}

// For every closed curve: the outward direction points away from the loop's
// interior (by its signed area) when the loop is nested in an even number of
// other loops of its plane, into it when odd (a hole). Returns the holes found.
inline int expect_outward_by_nesting(const ReferenceSet& set)
{
    int holes = 0;
    for (size_t i = 0; i < set.polylines.size(); ++i) {
        const Polyline3& loop = set.polylines[i];
        if (!loop.closed) continue;
        SCOPED_TRACE(set.description[i]);
        const Vec3 probe = 0.5 * (loop.points[0] + loop.points[1]);
        int depth = 0;
        for (size_t k = 0; k < set.polylines.size(); ++k) {
            if (k != i && set.polylines[k].closed && set.plane_index[k] == set.plane_index[i] &&
                inside_loop(probe, set.polylines[k], set.plane_normal[i])) {
                ++depth;
            }
        }
        const bool hole = depth % 2 == 1;
        holes += hole ? 1 : 0;
        const int interior_side = loop_area(loop, set.plane_normal[i]) > 0 ? 1 : -1;  // +1: interior on the left
        const int expected_side = hole ? interior_side : -interior_side;
        EXPECT_EQ(outward_sides(set, i)[0], expected_side) << (hole ? "hole" : "outer loop") << ", depth " << depth;
    }
    return holes;
}

inline size_t segment_total(const ReferenceSet& set)
{
    size_t total = 0;
    for (const Polyline3& polyline : set.polylines) total += polyline.segment_count();
    return total;
}

}  // namespace contour::testdata
