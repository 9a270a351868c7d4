// How the RBF interpolant is solved: kernel, solver, partition of unity, progress.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

namespace contour {

// Values are stable (they will cross the C ABI).
enum class RbfKernel : int32_t {
    cubic = 0,   // phi(r) = r^3, conditionally positive definite of order 2: smooth (C2) surfaces
    linear = 1,  // phi(r) = r, the 3D biharmonic spline of Carr et al.: C0 at the centres
};

enum class RbfSolver : int32_t {
    automatic = 0,           // dense up to SolveOptions::automatic_dense_max constraints, else partition of unity
    dense = 1,               // exact global interpolant; refuses more than SolveOptions::dense_limit constraints
    partition_of_unity = 2,  // local dense solves on overlapping spheres, blended with Wendland weights
};

// Called with the fraction of the work done, in [0, 1]; returning false cancels (Errc::cancelled).
using ProgressFn = std::function<bool(double fraction)>;

struct PartitionOptions {
    // A cell whose support sphere holds more constraints than this is split into eight. Larger cells
    // reach across the gaps between sections (levels 12 m apart) and blend less: 600 brings the
    // partition of unity within a few tenths of a percent of the dense interpolant (docs/MODEL_QUALITY.md).
    size_t max_points = 600;
    // A leaf's local interpolant uses every constraint in its support and, where that is fewer than
    // min_points or flat, the nearest ones beyond until it is neither. Flat: the spread across the
    // best-fit plane is below min_thickness times the smaller of the support radius and the data's
    // extent (one section alone leaves the linear polynomial undetermined across its plane).
    size_t min_points = 100;
    double min_thickness = 0.05;
    // Support radius over the cell's half diagonal; > 1 so that neighbouring supports overlap.
    double overlap = 1.2;
    // Bytes of Cholesky factors kept for updates, as estimated before solving (0: none). A leaf whose
    // constraints change a little then borders its factor (O(n^2 k)) instead of solving again
    // (O(n^3)). About 4 n^2 bytes per leaf of n constraints (the lower triangle), kept for the largest
    // leaves first. A bordered factor shares its kept rows with the old one; a refitted or trimmed
    // one is new, and the update holds both until it commits, so at most about twice this at its
    // peak (docs/MODEL_QUALITY.md).
    size_t factor_budget = size_t{128} << 20;
};

struct SolveOptions {
    RbfKernel kernel = RbfKernel::cubic;
    RbfSolver solver = RbfSolver::automatic;
    // The dense solver never builds a matrix for more constraints than this (Errc::out_of_memory beyond).
    size_t dense_limit = 4000;
    size_t automatic_dense_max = 1500;
    PartitionOptions partition;
    // A system whose estimated reciprocal condition number is below this is refused (Errc::numerical).
    double min_rcond = 1e-14;
    // Threads for the local solves of the partition of unity and for evaluating the field
    // (0: every hardware thread). The results do not depend on it, bit for bit.
    unsigned threads = 0;
    ProgressFn progress;
};

}  // namespace contour
