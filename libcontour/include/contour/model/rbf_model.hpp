// The implicit orebody model: an RBF interpolant of oriented polylines
// (paper section 3) that updates in place as new sections arrive.
//
//   auto model = contour::RbfModel::build(polylines);       // Result<RbfModel>
//   model->add_polylines(new_section);                       // incremental where the maths allows
//   double f = model->value(p);                              // < 0 inside, > 0 outside
//
// f is in metres: it approximates the signed distance near the data
// (f = +-eps at the off-surface constraints).
#pragma once

#include "contour/model/constraints.hpp"
#include "contour/model/rbf_options.hpp"
#include "contour/model/scalar_field.hpp"
#include "contour/status.hpp"

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace contour {

struct ModelOptions {
    ConstraintOptions constraints;
    SolveOptions solve;
    // Use this frame instead of deriving one from the data: a rebuild with an updated model's frame()
    // produces the same constraints, cells and surface as the updated model.
    std::optional<ModelFrame> frame;
    // bounds() is the constraints' box grown on every side by this fraction of its diagonal.
    double bounds_padding = 0.1;
};

struct UpdateStats {
    bool incremental = false;  // false: solved from scratch
    size_t constraints_added = 0;
    size_t constraints_removed = 0;
    size_t cells_solved = 0;    // partition of unity: local systems solved...
    size_t cells_reused = 0;    // ...and kept from before the update
    size_t cells_bordered = 0;  // of the solved: by bordering a kept factor instead of afresh
    size_t cells_moved = 0;     // of the bordered: moved constraints solved iteratively on the factor
    size_t moved_iterations = 0;  // the conjugate-gradient iterations of those, in all
};

struct ModelStats {
    RbfSolver solver = RbfSolver::dense;  // the one in use (never automatic)
    size_t polylines = 0;
    size_t constraints = 0;
    size_t on_surface = 0;
    ConstraintStats constraint_stats;
    size_t cells = 0;         // partition of unity: leaf spheres
    size_t largest_cell = 0;  // constraints in the largest local system
    double mean_cell = 0;
    double rcond = 0;         // estimated reciprocal condition number (the smallest over cells)
    size_t factor_bytes = 0;  // memory of the Cholesky factors kept for the next update
    UpdateStats last_update;  // of build() or the latest update
};

class RbfModel final : public ScalarField {
public:
    // Errc::invalid_argument for bad input (NaN, zero normals, duplicate ids, bad options),
    // Errc::degenerate for too little data, Errc::numerical for a system that cannot be trusted
    // (coplanar data, conflicting constraints), Errc::out_of_memory past the documented limits,
    // Errc::cancelled when options.solve.progress returns false.
    static Result<RbfModel> build(std::span<const OrientedPolyline> polylines, const ModelOptions& options = {});

    RbfModel(RbfModel&&) noexcept;
    RbfModel& operator=(RbfModel&&) noexcept;
    ~RbfModel() override;

    // Updates keep the frame (origin, spacing, eps) and equal a rebuild with it. On any failure,
    // cancellation included, the model is unchanged.
    Status add_polylines(std::span<const OrientedPolyline> polylines, const ProgressFn& progress = {});
    // New per-vertex normals for one polyline (a pin changed, the normals were re-estimated).
    Status set_normals(int64_t polyline_id, std::span<const Vec3> normals, const ProgressFn& progress = {});
    Status remove_polyline(int64_t polyline_id, const ProgressFn& progress = {});
    // All of the above at once: the model's polylines become these (new ids added, missing ones
    // removed, the others with their vertices and normals as given), solved again only where their
    // constraints changed. What a caller that re-estimates every normal after an edit needs.
    Status replace_polylines(std::span<const OrientedPolyline> polylines, const ProgressFn& progress = {});

    // Thread-safe: evaluation reads only.
    double value(const Vec3& point) const override;
    void values(std::span<const Vec3> points, std::span<double> out) const override;
    Eigen::AlignedBox3d bounds() const override;

    const ModelFrame& frame() const;
    std::span<const OrientedPolyline> polylines() const;
    std::span<const Constraint> constraints() const;  // positions in frame() local coordinates
    const ModelStats& stats() const;

private:
    struct State;
    explicit RbfModel(std::unique_ptr<State> state);
    // Solves for `polylines`; `incremental` reuses what the model holds. Commits only on success.
    Status solve(std::vector<OrientedPolyline> polylines, bool incremental, const ProgressFn* progress);

    std::unique_ptr<State> state_;
};

}  // namespace contour
