// Distances between triangle meshes: how far a simplified or reconstructed surface strays
// from a reference. Points are sampled on the `from` surface (every vertex plus a barycentric
// grid on each triangle) and their distance to the nearest point of the `to` surface taken
// exactly, through a uniform grid of `to`'s triangles. Both meshes may have different origins.
#pragma once

#include "contour/mesh.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <limits>

namespace contour {

struct SurfaceDistance {
    double max = 0;   // metres
    double mean = 0;
    double rms = 0;
    size_t samples = 0;
};

// Samples per triangle side: 1 takes the vertices only, n > 1 adds the points (i/n, j/n).
// With a spacing, a triangle whose longest side exceeds it is subdivided finer, so that samples
// lie at most about `spacing` apart (at most 64 per side).
struct DistanceOptions {
    int subdivisions = 3;
    double spacing = 0;  // metres; 0: subdivisions alone
};

// One-sided: from the surface of `from` to the surface of `to`. Errors: invalid_argument
// (an invalid or empty mesh).
Result<SurfaceDistance> surface_distance(const Mesh& from, const Mesh& to, const DistanceOptions& options = {});

// surface_distance(from, to, options).max, computed faster: a sample that some triangle brings
// within the largest distance found so far cannot raise it, so its search stops there (the
// "early break" of Taha and Hanbury 2015). What checking a distance bound needs: with
// stop_above, the first distance found above it is returned instead of the maximum.
Result<double> max_surface_distance(const Mesh& from, const Mesh& to, const DistanceOptions& options = {},
                                    double stop_above = std::numeric_limits<double>::infinity());

// Symmetric Hausdorff distance: the larger of both one-sided maxima (mean and rms over both
// sample sets).
Result<SurfaceDistance> hausdorff_distance(const Mesh& a, const Mesh& b, const DistanceOptions& options = {});

// Distance from p to the triangle (a, b, c).
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace contour
