// Topology and orientation checks of a triangle mesh, for tests and for callers that must
// not export a broken surface.
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"

#include <cstdint>

namespace contour {

// Refuses what no check can interpret: an index out of range, a non-finite coordinate, a
// normals array of the wrong size.
Status validate_mesh(const Mesh& mesh);

struct MeshReport {
    int64_t vertices = 0;               // referenced by a triangle
    int64_t edges = 0;                  // undirected
    int64_t triangles = 0;
    int64_t boundary_edges = 0;         // in one triangle only
    int64_t non_manifold_edges = 0;     // in three or more triangles
    int64_t misoriented_edges = 0;      // two triangles traverse it in the same direction
    int64_t non_manifold_vertices = 0;  // the triangles around it form more than one fan
    int64_t degenerate_triangles = 0;   // a vertex index repeated
    int64_t components = 0;             // connected by shared vertices
    int64_t euler_characteristic = 0;   // V - E + F: 2 per sphere-like component, 0 for a torus
    double signed_volume = 0;           // m^3; positive when a closed mesh faces outward
    double area = 0;                    // m^2

    // Every edge in exactly two triangles.
    bool watertight() const { return triangles > 0 && boundary_edges == 0 && non_manifold_edges == 0; }
    // Edge- and vertex-manifold, consistently oriented, no degenerate triangle.
    bool manifold() const
    {
        return non_manifold_edges == 0 && non_manifold_vertices == 0 && misoriented_edges == 0 && degenerate_triangles == 0;
    }
    // Closed, manifold and enclosing a positive volume: triangles face out.
    bool outward() const { return watertight() && manifold() && signed_volume > 0; }
};

Result<MeshReport> check_mesh(const Mesh& mesh);

// Shorthands; false for a mesh that validate_mesh refuses.
bool is_watertight(const Mesh& mesh);
bool is_manifold(const Mesh& mesh);
bool is_outward(const Mesh& mesh);
Result<int64_t> euler_characteristic(const Mesh& mesh);

}  // namespace contour
