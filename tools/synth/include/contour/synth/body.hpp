// Analytic orebodies whose true surface and outward normals are known exactly:
// the reference that normals, the implicit model, benchmarks and the demo are
// checked against. Test, benchmark and demo data; not part of the core.
#pragma once

#include "contour/model/scalar_field.hpp"
#include "contour/polyline.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace contour::synth {

// Where a body sits in the mine grid (x = Easting, y = Northing, z = RL).
// The body's local axes: x along strike, y in the body's plane pointing up dip,
// z = x cross y, the normal on the hanging-wall side. The azimuth is clockwise
// from grid north; dip 0 lays the body flat, 90 stands it vertical.
struct Placement {
    Vec3 origin = Vec3(520000.0, 6700000.0, 1000.0);  // large on purpose: precision must survive it
    double strike_azimuth_deg = 30.0;
    double dip_deg = 45.0;
};

// Columns: the local x, y, z axes in grid coordinates (a rotation).
Eigen::Matrix3d placement_rotation(const Placement& placement);

// Local body coordinates to the grid and back; the origin is subtracted first,
// so local coordinates keep full double precision.
Vec3 to_grid(const Placement& placement, const Vec3& local);
Vec3 to_local(const Placement& placement, const Vec3& grid);

// An analytic body. value() < 0 inside, > 0 outside, and approximately the
// signed distance in metres near the surface; gradient() points outward.
// Being a ScalarField, a body can be meshed like a model for comparisons.
class Body : public ScalarField {
public:
    ~Body() override;

    double value(const Vec3& point) const override = 0;

    // By default central differences with a step of 1e-5 of the bounds' diagonal;
    // the bodies of bodies.hpp override it with analytic gradients.
    virtual Vec3 gradient(const Vec3& point) const;

    // A box that contains the whole body (the surface lies strictly inside).
    Eigen::AlignedBox3d bounds() const override = 0;

    virtual const char* name() const = 0;
};

// The surface point nearest to `point`, found from it: Newton steps along the
// gradient onto the surface, then Newton's method on the conditions of the
// nearest point (a local search: the nearest point near that first foot).
// Returns `point` unchanged where the gradient vanishes (a body's centre).
Vec3 project_to_surface(const Body& body, const Vec3& point);

// |point - project_to_surface(body, point)|, for Hausdorff and RMS checks.
double distance_to_surface(const Body& body, const Vec3& point);

}  // namespace contour::synth
