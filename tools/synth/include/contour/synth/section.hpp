// Sections of an analytic body by rectangular plane windows: the contact as a
// geologist would map it on a face, rib, back or section, with the true
// outward normal at every vertex.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"
#include "contour/synth/body.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace contour::synth {

// The window origin + s u + t v, |s| <= half_u, |t| <= half_v. u and v are
// orthonormal; the plane's normal is u x v.
struct SectionPlane {
    Vec3 origin = Vec3::Zero();
    Vec3 u = Vec3::UnitX();
    Vec3 v = Vec3::UnitY();
    double half_u = 0.0;
    double half_v = 0.0;
    std::string name{};

    Vec3 normal() const { return u.cross(v); }
    Vec3 at(double s, double t) const { return origin + s * u + t * v; }
};

struct SampledPolyline {
    Polyline3 line;
    std::vector<Vec3> true_normals;  // per vertex of line.points: the body's unit outward normal there
    SectionPlane plane;              // the window the line was cut from
};

struct SliceOptions {
    double spacing = 1.0;   // metres between consecutive vertices
    int64_t first_id = 1;   // ids of the returned polylines count up from here
    int64_t sketch_id = 0;  // copied to every line's Provenance.sketch_id
    std::string station{};  // copied to Provenance.station
};

// The body's section by the window. The zero set of value() is traced by
// marching squares on a grid of about `spacing`, crossings refined to 1e-10 of the
// body's diagonal, then resampled every `spacing` metres and put back on the
// surface. Closed loops where the section lies inside the window (each vertex
// once, closed = true); open arcs, with both ends on the window border, where
// the window clips it. Every line runs with the body on its left, seen from
// the side the plane's normal points to. kind = LineKind::contact.
// Errors: invalid_argument for a non-positive spacing or extent, non-orthonormal
// u, v or non-finite input; out_of_memory if the grid would exceed 2^24 nodes.
Result<std::vector<SampledPolyline>> slice_body(const Body& body, const SectionPlane& plane,
                                                const SliceOptions& options = {});

// Slices every plane in turn: ids continue across planes from options.first_id,
// sketch_id is the plane's index and station its name.
Result<std::vector<SampledPolyline>> slice_planes(const Body& body, std::span<const SectionPlane> planes,
                                                  const SliceOptions& options = {});

}  // namespace contour::synth
