// append_constraints: the constraints of polylines appended to a model, at the cost of what they add.
//
// Why the result equals a fresh sample_constraints bit for bit:
// - sampling is per polyline and a sample's position depends on the vertices alone, so the earlier
//   polylines' samples are where they were; those of a renormalled one get its new normals;
// - merging is greedy in input order and looks at positions only, so an earlier sample's fate
//   depends on earlier samples only; the appended ones are checked against everything before them,
//   as a fresh run does;
// - an off-surface point depends on its sample's normal and on the kept samples within eps of where
//   it is tried, which is within eps of its own sample: a kept sample whose normal stayed and whose
//   neighbourhood of 2 eps gained no new sample keeps its constraints; every other one is placed
//   again with the same arithmetic.
#include "constraint_sampling.hpp"

#include <cmath>

namespace contour::model_detail {

Result<SampledConstraints> append_constraints(const SampledConstraints& earlier,
                                              std::span<const OrientedPolyline> polylines, const ModelFrame& frame,
                                              std::span<const uint8_t> renormalled)
{
    if (earlier.polylines > polylines.size())
        return Status::error(Errc::internal, "appending to constraints of more polylines than given");
    if (!renormalled.empty() && renormalled.size() != earlier.polylines)
        return Status::error(Errc::internal, "renormalled flags and earlier polylines differ in number");
    CT_RETURN_IF_ERROR(check_constraint_inputs(polylines, frame));
    SampledConstraints next;
    next.polylines = polylines.size();
    next.samples = earlier.samples;
    next.first_sample.assign(earlier.first_sample.begin(), earlier.first_sample.end() - 1);
    std::vector<uint8_t> new_normal(earlier.samples.size(), 0);  // per earlier sample
    std::vector<Sample> resampled;
    for (size_t p = 0; p < renormalled.size(); ++p) {
        if (!renormalled[p]) continue;
        resampled.clear();
        sample_polyline(polylines[p], frame, resampled);
        const size_t first = earlier.first_sample[p];
        if (resampled.size() != earlier.first_sample[p + 1] - first)
            return Status::error(Errc::internal, "a renormalled polyline sampled differently");
        for (size_t j = 0; j < resampled.size(); ++j) next.samples[first + j].normal = resampled[j].normal;
        std::fill_n(new_normal.begin() + static_cast<std::ptrdiff_t>(first), resampled.size(), uint8_t{1});
    }
    for (const OrientedPolyline& polyline : polylines.subspan(earlier.polylines)) {
        next.first_sample.push_back(next.samples.size());
        sample_polyline(polyline, frame, next.samples);
    }
    next.first_sample.push_back(next.samples.size());
    const std::vector<Sample>& samples = next.samples;
    const size_t first_new = earlier.samples.size();
    ConstraintSet& set = next.set;
    set.stats.samples = samples.size();
    set.stats.merged = earlier.set.stats.merged;

    std::vector<Vec3> positions(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) positions[i] = samples[i].position;
    next.keep = earlier.keep;
    next.keep.resize(samples.size(), 1);
    set.stats.merged += merge_near_duplicates(positions, frame.merge_radius * frame.scale, first_new, next.keep);

    const size_t earlier_kept = earlier.kept_sample.size();
    next.kept_sample = earlier.kept_sample;
    for (size_t i = first_new; i < samples.size(); ++i)
        if (next.keep[i]) next.kept_sample.push_back(static_cast<uint32_t>(i));
    std::vector<Vec3> kept(next.kept_sample.size());
    for (size_t k = 0; k < kept.size(); ++k) kept[k] = positions[next.kept_sample[k]];

    // Earlier kept samples that a new one comes within reach of: a little over 2 eps, the margin
    // only ever placing one more again than needed.
    std::vector<uint8_t> again(kept.size(), 0);
    for (size_t k = 0; k < earlier_kept; ++k) again[k] = new_normal[next.kept_sample[k]];
    const double reach = 2 * frame.offset * frame.scale * (1 + 1e-6);
    // The searches all lie within reach of a new or renormalled sample (which are placed again,
    // with their neighbours), and placing one looks within 2 eps of it: a tree of the kept samples
    // in the box of those, widened by twice that, answers them all as a tree of every one would.
    Eigen::AlignedBox3d box;
    for (size_t k = 0; k < kept.size(); ++k)
        if (k >= earlier_kept || again[k]) box.extend(kept[k]);
    box.min().array() -= 2 * reach;
    box.max().array() += 2 * reach;
    const KdTree tree = tree_of_some(kept, [&](size_t k) { return box.contains(kept[k]); });
    std::vector<uint32_t> scratch;
    for (size_t k = earlier_kept; k < kept.size(); ++k) {
        again[k] = 1;
        scratch.clear();
        tree.within(kept[k], reach, scratch);
        for (uint32_t other : scratch) again[other] = 1;
    }

    set.constraints.reserve(earlier.set.constraints.size() + 3 * (kept.size() - earlier_kept));
    next.first_constraint.reserve(kept.size() + 1);
    for (size_t k = 0; k < kept.size(); ++k) {
        next.first_constraint.push_back(set.constraints.size());
        if (again[k]) {
            add_sample_constraints(tree, kept, static_cast<uint32_t>(k), samples[next.kept_sample[k]], frame, set,
                                   scratch);
            continue;
        }
        const auto from = earlier.set.constraints.begin() + static_cast<std::ptrdiff_t>(earlier.first_constraint[k]);
        const auto to = earlier.set.constraints.begin() + static_cast<std::ptrdiff_t>(earlier.first_constraint[k + 1]);
        set.constraints.insert(set.constraints.end(), from, to);
        const auto offsets = static_cast<size_t>(to - from) - 1;
        set.stats.offsets_dropped += 2 - offsets;
        for (auto c = from + 1; c != to; ++c) set.stats.offsets_shortened += std::abs(c->value) < frame.offset;
    }
    next.first_constraint.push_back(set.constraints.size());
    CT_RETURN_IF_ERROR(check_off_surface(next));
    return next;
}

}  // namespace contour::model_detail
