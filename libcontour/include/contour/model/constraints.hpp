// Interpolation constraints of the implicit model (paper section 3.2).
//
// Oriented polylines become on-surface samples (f = 0), resampled along each
// polyline, and off-surface samples at +-eps along the outward normal
// (f = +-eps). Everything is computed in a local frame (origin subtracted,
// optionally scaled) so that mine-grid coordinates lose nothing.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <compare>
#include <cstdint>
#include <span>
#include <vector>

namespace contour {

// A polyline with one outward normal per vertex: what the normals stage hands the model.
struct OrientedPolyline {
    Polyline3 line;             // mine grid
    std::vector<Vec3> normals;  // normals[i] belongs to line.points[i]; pointing out of the body (normalised here)
};

struct ConstraintOptions {
    // Metres between on-surface samples along a polyline; 0: spacing_fraction of the data's box diagonal.
    double spacing = 0;
    double spacing_fraction = 1.0 / 100;
    // eps, the distance of the off-surface samples from the surface, metres; 0: offset_fraction of the diagonal.
    double offset = 0;
    // 1/600 (a tenth of the default spacing) fits mine-spaced bodies best (docs/MODEL_QUALITY.md).
    double offset_fraction = 1.0 / 600;
    // A sample closer than merge_fraction * spacing to an earlier kept sample is a near-duplicate and dropped.
    double merge_fraction = 0.5;
    // Scale local coordinates so that the data's diagonal is 2: better conditioned kernel matrices.
    bool normalize_scale = true;
    // Round the frame so that data added within the body leaves it unchanged: the diagonal the
    // fractions apply to goes to the nearest quarter octave, the origin to a lattice of half that
    // diagonal. What a model kept and updated in place needs to equal a fresh build of the same data.
    bool stable_frame = false;
};

// Where a model works: local = (world - origin) * scale. Resolved once when a model is created and
// kept by its updates, so that an updated model and a rebuild from the same data agree.
struct ModelFrame {
    Vec3 origin = Vec3::Zero();  // mine grid, metres
    double scale = 1;            // local units per metre
    double spacing = 0;          // metres between on-surface samples
    double offset = 0;           // metres: eps of the off-surface samples
    double merge_radius = 0;     // metres
    double coarsest_cell = 0;    // metres: side of the top-level cells of the partition of unity

    Vec3 to_local(const Vec3& world) const { return (world - origin) * scale; }
    Vec3 to_world(const Vec3& local) const { return origin + local / scale; }
};

enum class ConstraintKind : int8_t {
    on_surface = 0,  // f = 0
    outside = 1,     // sample + eps * normal, f = +eps
    inside = 2,      // sample - eps * normal, f = -eps
};

// Identifies a constraint across updates: the sample index counts along its polyline.
struct ConstraintKey {
    int64_t polyline_id = 0;
    uint32_t sample = 0;
    ConstraintKind kind = ConstraintKind::on_surface;

    auto operator<=>(const ConstraintKey&) const = default;
};

struct Constraint {
    Vec3 position = Vec3::Zero();  // local frame (ModelFrame::to_world gives mine-grid coordinates)
    double value = 0;              // metres: 0 on the surface, +-eps off it (less where another surface is nearer)
    ConstraintKey key;
};

struct ConstraintStats {
    size_t samples = 0;            // on-surface samples before merging
    size_t merged = 0;             // near-duplicates dropped
    size_t offsets_shortened = 0;  // off-surface samples moved closer because another surface was nearer than eps
    size_t offsets_dropped = 0;    // ... and dropped when even eps/8 was too far
};

struct ConstraintSet {
    std::vector<Constraint> constraints;  // per kept sample: on-surface, then outside, then inside
    ConstraintStats stats;
};

// At most this many on-surface samples: beyond it make_constraints answers Errc::out_of_memory.
inline constexpr size_t kMaxConstraintSamples = 2'000'000;

// Every vertex and normal finite, every normal non-zero, one normal per vertex, ids unique.
Status validate_oriented_polylines(std::span<const OrientedPolyline> polylines);

// The frame for new data: origin at the vertices' centroid (options.stable_frame: rounded as said
// there), distances resolved from the options.
Result<ModelFrame> make_model_frame(std::span<const OrientedPolyline> polylines, const ConstraintOptions& options);

// A data diagonal rounded to the nearest quarter octave (within 9 %): what stable_frame applies the
// fractions to, and what other data-relative distances of a model that is kept and updated (the
// normals' tolerances) should scale with, so that data added within the body leaves them be.
double stable_diagonal(double diagonal);

// Deterministic in the order of `polylines`: appending polylines never changes the samples of earlier
// ones (only, possibly, their eps where a new surface comes near), which is what model updates rely on.
Result<ConstraintSet> make_constraints(std::span<const OrientedPolyline> polylines, const ModelFrame& frame);

}  // namespace contour
