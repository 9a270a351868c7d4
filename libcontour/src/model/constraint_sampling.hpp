// The steps of make_constraints, and what they leave behind for the next
// update. A model keeps its SampledConstraints: when polylines are appended
// (and earlier ones given new normals, as re-estimated normals do),
// append_constraints then samples only the new ones and re-places only the
// off-surface points that a new sample comes near or whose normal changed,
// with the same arithmetic a fresh make_constraints does, so the two agree
// bit for bit.
#pragma once

#include "contour/model/constraints.hpp"
#include "kd_tree.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace contour::model_detail {

// An on-surface sample before merging, in the local frame.
struct Sample {
    Vec3 position;
    Vec3 normal;  // unit
    int64_t polyline_id;
    uint32_t index;
};

// Samples every vertex and, on segments longer than the spacing, evenly spaced points between.
void sample_polyline(const OrientedPolyline& polyline, const ModelFrame& frame, std::vector<Sample>& out);

// The number of samples sample_polyline would emit, computed before anything is allocated.
double sample_count(const OrientedPolyline& polyline, double spacing);

// The off-surface constraint of kept sample `self` on the side `sign` of its normal (Carr et al.'s
// rule: nearer to its own sample than to any other kept one, halving eps up to three times).
// False when even eps/8 is too far. `tree` holds `kept`.
bool place_offset(const KdTree& tree, std::span<const Vec3> kept, uint32_t self, const Vec3& normal, double sign,
                  const ModelFrame& frame, Vec3& position, double& value, std::vector<uint32_t>& scratch);

// The frame's distances positive and finite, the polylines valid, their samples within kMaxConstraintSamples.
Status check_constraint_inputs(std::span<const OrientedPolyline> polylines, const ModelFrame& frame);

// Appends kept sample k's constraints to `set`: on-surface, then outside and inside where placed.
void add_sample_constraints(const KdTree& kept_tree, std::span<const Vec3> kept, uint32_t k, const Sample& sample,
                            const ModelFrame& frame, ConstraintSet& set, std::vector<uint32_t>& scratch);

// Greedy in input order from `first` on: a sample within `radius` (local units) of an earlier kept
// one is dropped (keep[i] = 0), so earlier data always wins. Returns how many were dropped.
size_t merge_near_duplicates(std::span<const Vec3> positions, double radius, size_t first, std::vector<uint8_t>& keep);

struct SampledConstraints;
// Errc::degenerate when no off-surface constraint survived.
Status check_off_surface(const SampledConstraints& sampled);

struct SampledConstraints {
    ConstraintSet set;
    size_t polylines = 0;              // how many polylines, in order, these come from
    std::vector<Sample> samples;       // all of them, before merging
    std::vector<size_t> first_sample;  // per polyline: its first sample (and one past the end)
    std::vector<uint8_t> keep;         // per sample: not a near-duplicate of an earlier kept one
    std::vector<uint32_t> kept_sample;  // the kept samples, in order
    std::vector<size_t> first_constraint;  // per kept sample: its on-surface constraint in set (and one past the end)
};

// make_constraints, keeping its working.
Result<SampledConstraints> sample_constraints(std::span<const OrientedPolyline> polylines, const ModelFrame& frame);

// What sample_constraints(polylines, frame) gives, where `earlier` came from the first
// earlier.polylines of `polylines` in the same frame, with the same vertices, and with the same
// normals but where `renormalled` (empty, or one flag per earlier polyline) says otherwise: only the
// appended polylines are sampled, and only the offsets within reach of their samples or of a
// renormalled polyline placed again.
Result<SampledConstraints> append_constraints(const SampledConstraints& earlier,
                                              std::span<const OrientedPolyline> polylines, const ModelFrame& frame,
                                              std::span<const uint8_t> renormalled = {});

}  // namespace contour::model_detail
