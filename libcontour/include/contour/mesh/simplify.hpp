// Simplification with meshoptimizer's edge-collapse simplifier (meshopt_simplify, quadric
// error), held to a distance the caller states and checked by measuring it.
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"

#include <cstddef>

namespace contour {

struct SimplifyOptions {
    // Metres: the simplified surface stays within this distance of the original (symmetric
    // Hausdorff, sampled as in mesh_distance.hpp). 0: no error limit (then a budget is needed).
    double max_error = 0;
    // Stop at this many triangles or fewer. 0: no budget (then an error limit is needed).
    size_t target_triangles = 0;
    // Keep the vertices of open borders in place. A closed mesh has no border.
    bool lock_border = false;
    // Threads for measuring the result's distance (0: every hardware thread).
    unsigned threads = 0;
};

struct SimplifyStats {
    size_t triangles_before = 0;
    size_t triangles_after = 0;
    double estimated_error = 0;  // meshoptimizer's own estimate, metres
    double measured_error = 0;   // Hausdorff between input and output, metres
    int attempts = 0;            // meshopt_simplify runs (a run that strays too far is redone tighter)
    size_t fins_removed = 0;     // back-to-back triangle pairs dropped from the returned run
    // A watertight manifold input gave a watertight manifold output of the same Euler characteristic.
    bool topology_kept = true;
};

// The result keeps the input's origin and has no unused vertices; normals are recomputed when
// the input had them. On a closed input, a run's fins (two triangles on the same three vertices,
// wound opposite ways: they cancel) are dropped first. If a run then breaks watertightness or
// manifoldness of a closed input, changes its Euler characteristic (a handle or a component
// lost), or strays beyond max_error, it is redone with a tighter error (lower by the overshoot,
// by 10 % after a broken topology); if no run satisfies all, the input is returned unchanged
// (attempts tells). So a closed input never comes back broken, on any platform: meshoptimizer's
// runs differ between them, the checks do not. Errors: invalid_argument.
Result<Mesh> simplify_mesh(const Mesh& mesh, const SimplifyOptions& options, SimplifyStats* stats = nullptr);

}  // namespace contour
