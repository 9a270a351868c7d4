// Exact sections of an ellipsoid by axis-aligned planes: small, analytic test
// data with known outward normals (the synthetic bodies of tools/synth cover
// the harder shapes).
#pragma once

#include "contour/polyline.hpp"

#include <vector>

namespace contour::testing {

struct Ellipsoid {
    Vec3 centre = Vec3::Zero();
    Vec3 semi_axes = Vec3(40.0, 20.0, 12.0);

    Vec3 outward_normal(const Vec3& p) const;
    // Closed section by the plane {axis coordinate = centre + offset}, `vertices` points.
    Polyline3 section(int axis, double offset, int vertices, int64_t id) const;
};

// Sections by planes of the three families at the given offsets from the centre.
std::vector<Polyline3> ellipsoid_sections(const Ellipsoid& e, const std::vector<double>& x_offsets,
                                          const std::vector<double>& y_offsets, const std::vector<double>& z_offsets,
                                          int vertices);

// Fraction of vertices whose normal lies within max_degrees of the truth.
double fraction_within(const Ellipsoid& e, const std::vector<Polyline3>& lines,
                       const std::vector<std::vector<Vec3>>& vertex_normals, double max_degrees);

}  // namespace contour::testing
