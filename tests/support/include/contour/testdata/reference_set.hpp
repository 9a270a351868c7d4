// Cross-section data sets made by others (../shared/data), read into one shape
// for tests and development: polylines with the TRUE outward direction of every
// segment, which the file formats carry (labels, holes, stratigraphic order).
#pragma once

#include "contour/polyline.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace contour::testdata {

// A measured orientation: a point and the unit normal of the surface there.
struct OrientationRecord {
    Vec3 position = Vec3::Zero();
    Vec3 normal = Vec3::Zero();
};

struct ReferenceSet {
    std::string name;  // file stem ("liver", "Horsers") or "claudius"

    // Polyline i has id i. Closed where the curve closes.
    std::vector<Polyline3> polylines;

    // Per polyline, per segment (segment j runs from vertex j to j + 1; the last
    // segment of a closed polyline back to vertex 0): a unit vector in the
    // polyline's plane, perpendicular to the segment, pointing to the outside of
    // the body. For open surfaces (Claudius): to the younger, upper side.
    std::vector<std::vector<Vec3>> outward_in_plane;

    std::vector<Vec3> plane_normal;        // per polyline: unit normal of its plane
    std::vector<int32_t> plane_index;      // per polyline: 0-based plane (section) in the source
    std::vector<std::string> description;  // per polyline: where it came from, for messages
    std::vector<double> horizon_value;     // per polyline: Claudius's Strati (larger = older); empty otherwise

    std::vector<OrientationRecord> orientations;  // Claudius's dips; empty otherwise
};

}  // namespace contour::testdata
