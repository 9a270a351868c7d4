#include "contour/model/constraints.hpp"

#include "constraint_sampling.hpp"
#include "kd_tree.hpp"

#include <cmath>
#include <string>
#include <unordered_set>

namespace contour {
namespace {

std::string polyline_name(const OrientedPolyline& polyline)
{
    return "polyline " + std::to_string(polyline.line.id);
}

bool finite(const Vec3& v)
{
    return v.allFinite();
}

Vec3 blend_normals(const Vec3& a, const Vec3& b, double t)
{
    const Vec3 n = (1 - t) * a + t * b;
    const double length = n.norm();
    // Opposite vertex normals (a bad input, not ours to fix) give no direction: take the nearer one.
    if (length < 1e-6) return t < 0.5 ? a : b;
    return n / length;
}

}  // namespace

namespace model_detail {

void sample_polyline(const OrientedPolyline& polyline, const ModelFrame& frame, std::vector<Sample>& out)
{
    const auto& points = polyline.line.points;
    const size_t count = points.size();
    uint32_t index = 0;
    auto emit = [&](const Vec3& local, const Vec3& normal) {
        out.push_back({local, normal, polyline.line.id, index++});
    };
    auto vertex = [&](size_t i) { return frame.to_local(points[i]); };
    auto normal = [&](size_t i) -> Vec3 { return polyline.normals[i].normalized(); };

    const size_t segments = polyline.line.segment_count();
    if (segments == 0) {
        emit(vertex(0), normal(0));
        return;
    }
    for (size_t s = 0; s < segments; ++s) {
        const size_t a = s, b = (s + 1) % count;
        const Vec3 pa = vertex(a), pb = vertex(b);
        const Vec3 na = normal(a), nb = normal(b);
        emit(pa, na);
        const double length = (points[b] - points[a]).norm();
        const auto pieces = static_cast<size_t>(std::ceil(length / frame.spacing));
        for (size_t j = 1; j < pieces; ++j) {
            const double t = static_cast<double>(j) / static_cast<double>(pieces);
            emit(pa + t * (pb - pa), blend_normals(na, nb, t));
        }
    }
    if (!polyline.line.closed) emit(vertex(count - 1), normal(count - 1));
}

double sample_count(const OrientedPolyline& polyline, double spacing)
{
    const auto& points = polyline.line.points;
    const size_t segments = polyline.line.segment_count();
    double count = polyline.line.closed ? 0 : 1;
    for (size_t s = 0; s < segments; ++s) {
        const double length = (points[(s + 1) % points.size()] - points[s]).norm();
        count += std::max(1.0, std::ceil(length / spacing));
    }
    return count;
}

// Carr et al.'s rule: an off-surface point must be nearer to its own sample than to any other, or
// it lands on the wrong side of a neighbouring surface. Halve eps until it is, at most three times.
bool place_offset(const KdTree& tree, std::span<const Vec3> kept, uint32_t self, const Vec3& normal, double sign,
                  const ModelFrame& frame, Vec3& position, double& value, std::vector<uint32_t>& scratch)
{
    double eps = frame.offset;
    for (int attempt = 0; attempt < 4; ++attempt, eps *= 0.5) {
        const double local_eps = eps * frame.scale;
        const Vec3 candidate = kept[self] + sign * local_eps * normal;
        scratch.clear();
        tree.within(candidate, local_eps, scratch);
        bool nearer_surface = false;
        for (uint32_t other : scratch)
            if (other != self && (kept[other] - candidate).norm() < local_eps * (1 - 1e-9)) nearer_surface = true;
        if (!nearer_surface) {
            position = candidate;
            value = sign * eps;
            return true;
        }
    }
    return false;
}

Status check_constraint_inputs(std::span<const OrientedPolyline> polylines, const ModelFrame& frame)
{
    if (!(frame.scale > 0) || !(frame.spacing > 0) || !(frame.offset > 0) || !(frame.merge_radius >= 0) ||
        !std::isfinite(frame.scale * frame.spacing * frame.offset * frame.merge_radius) || !frame.origin.allFinite())
        return Status::error(Errc::invalid_argument, "model frame has a non-positive or non-finite distance");
    CT_RETURN_IF_ERROR(validate_oriented_polylines(polylines));
    double expected = 0;
    for (const OrientedPolyline& polyline : polylines) expected += sample_count(polyline, frame.spacing);
    if (expected > static_cast<double>(kMaxConstraintSamples))
        return Status::error(Errc::out_of_memory, "a spacing of " + std::to_string(frame.spacing) + " m gives " +
                                                      std::to_string(static_cast<size_t>(expected)) +
                                                      " samples, more than the limit of " +
                                                      std::to_string(kMaxConstraintSamples));
    return Status::success();
}

void add_sample_constraints(const KdTree& kept_tree, std::span<const Vec3> kept, uint32_t k, const Sample& sample,
                            const ModelFrame& frame, ConstraintSet& set, std::vector<uint32_t>& scratch)
{
    set.constraints.push_back({kept[k], 0.0, {sample.polyline_id, sample.index, ConstraintKind::on_surface}});
    for (const auto kind : {ConstraintKind::outside, ConstraintKind::inside}) {
        const double sign = kind == ConstraintKind::outside ? 1.0 : -1.0;
        Vec3 position;
        double value = 0;
        if (!place_offset(kept_tree, kept, k, sample.normal, sign, frame, position, value, scratch)) {
            ++set.stats.offsets_dropped;
            continue;
        }
        if (std::abs(value) < frame.offset) ++set.stats.offsets_shortened;
        set.constraints.push_back({position, value, {sample.polyline_id, sample.index, kind}});
    }
}

size_t merge_near_duplicates(std::span<const Vec3> positions, double radius, size_t first, std::vector<uint8_t>& keep)
{
    // Only those within radius of [first, end) can merge one of them: the kept ones before first
    // in the box of those, widened by radius, and all of those themselves (each one's fate is
    // decided in order).
    Eigen::AlignedBox3d box;
    for (size_t i = first; i < positions.size(); ++i) box.extend(positions[i]);
    box.min().array() -= radius;
    box.max().array() += radius;
    const KdTree tree =
        tree_of_some(positions, [&](size_t i) { return i >= first || (keep[i] && box.contains(positions[i])); });
    std::vector<uint32_t> near;
    size_t merged = 0;
    for (size_t i = first; i < positions.size(); ++i) {
        near.clear();
        tree.within(positions[i], radius, near);
        for (uint32_t j : near)
            if (j < i && keep[j]) {
                keep[i] = 0;
                ++merged;
                break;
            }
    }
    return merged;
}

Status check_off_surface(const SampledConstraints& sampled)
{
    if (sampled.set.constraints.size() == sampled.kept_sample.size())
        return Status::error(Errc::degenerate,
                             "no off-surface constraint survived: every normal points into "
                             "another surface closer than eps/8");
    return Status::success();
}

}  // namespace model_detail

Status validate_oriented_polylines(std::span<const OrientedPolyline> polylines)
{
    std::unordered_set<int64_t> ids;
    for (const OrientedPolyline& polyline : polylines) {
        const auto& points = polyline.line.points;
        if (points.empty()) return Status::error(Errc::invalid_argument, polyline_name(polyline) + " has no vertices");
        if (polyline.normals.size() != points.size())
            return Status::error(Errc::invalid_argument, polyline_name(polyline) + " has " +
                                                             std::to_string(points.size()) + " vertices but " +
                                                             std::to_string(polyline.normals.size()) + " normals");
        for (size_t i = 0; i < points.size(); ++i) {
            // The location is spelled out only for an error: this runs over every vertex of every update.
            const char* problem = !finite(points[i])               ? ": coordinate is not finite"
                                  : !finite(polyline.normals[i])   ? ": normal is not finite"
                                  : polyline.normals[i].norm() < 1e-12 ? ": normal has zero length"
                                                                       : nullptr;
            if (problem != nullptr)
                return Status::error(Errc::invalid_argument,
                                     polyline_name(polyline) + " vertex " + std::to_string(i) + problem);
        }
        if (!ids.insert(polyline.line.id).second)
            return Status::error(Errc::invalid_argument,
                                 "polyline id " + std::to_string(polyline.line.id) + " appears more than once");
    }
    return Status::success();
}

double stable_diagonal(double diagonal)
{
    return std::exp2(std::round(4 * std::log2(diagonal)) / 4);
}

Result<ModelFrame> make_model_frame(std::span<const OrientedPolyline> polylines, const ConstraintOptions& options)
{
    auto positive = [](double v) { return std::isfinite(v) && v > 0; };
    auto non_negative = [](double v) { return std::isfinite(v) && v >= 0; };
    if (!non_negative(options.spacing) || !positive(options.spacing_fraction))
        return Status::error(Errc::invalid_argument, "constraint spacing must be positive (or 0 for the default)");
    if (!non_negative(options.offset) || !positive(options.offset_fraction))
        return Status::error(Errc::invalid_argument, "constraint offset must be positive (or 0 for the default)");
    if (!std::isfinite(options.merge_fraction) || options.merge_fraction < 0 || options.merge_fraction >= 1)
        return Status::error(Errc::invalid_argument, "merge_fraction must lie in [0, 1)");
    CT_RETURN_IF_ERROR(validate_oriented_polylines(polylines));
    if (polylines.empty()) return Status::error(Errc::degenerate, "no polylines to model");

    // Relative to the first vertex, so that sums of mine-grid coordinates lose no digits.
    const Vec3 reference = polylines.front().line.points.front();
    Eigen::AlignedBox3d box;
    Vec3 sum = Vec3::Zero();
    size_t count = 0;
    for (const OrientedPolyline& polyline : polylines)
        for (const Vec3& p : polyline.line.points) {
            box.extend(p - reference);
            sum += p - reference;
            ++count;
        }
    double diagonal = box.diagonal().norm();
    if (!(diagonal > 0)) return Status::error(Errc::degenerate, "all polyline vertices coincide");

    ModelFrame frame;
    frame.origin = reference + sum / static_cast<double>(count);
    if (options.stable_frame) {
        // Spacing and eps stay within 9 % of the tuned fractions of the true diagonal; the origin
        // lies within a quarter of the rounded diagonal of the box's centre on each axis.
        diagonal = stable_diagonal(diagonal);
        const double step = diagonal / 2;
        const Vec3 centre = reference + box.center();
        frame.origin = (centre / step).array().round().matrix() * step;
    }
    frame.scale = options.normalize_scale ? 2 / diagonal : 1;
    frame.spacing = options.spacing > 0 ? options.spacing : options.spacing_fraction * diagonal;
    frame.offset = options.offset > 0 ? options.offset : options.offset_fraction * diagonal;
    frame.merge_radius = options.merge_fraction * frame.spacing;
    frame.coarsest_cell = diagonal / 2;
    return frame;
}

namespace model_detail {

Result<SampledConstraints> sample_constraints(std::span<const OrientedPolyline> polylines, const ModelFrame& frame)
{
    CT_RETURN_IF_ERROR(check_constraint_inputs(polylines, frame));
    SampledConstraints sampled;
    sampled.polylines = polylines.size();
    std::vector<Sample>& samples = sampled.samples;
    double expected = 0;
    for (const OrientedPolyline& polyline : polylines) expected += sample_count(polyline, frame.spacing);
    samples.reserve(static_cast<size_t>(expected));
    for (const OrientedPolyline& polyline : polylines) {
        sampled.first_sample.push_back(samples.size());
        sample_polyline(polyline, frame, samples);
    }
    sampled.first_sample.push_back(samples.size());
    ConstraintSet& set = sampled.set;
    set.stats.samples = samples.size();

    // Greedy in input order: a sample near an earlier kept one is dropped, so earlier data always wins.
    std::vector<Vec3> positions(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) positions[i] = samples[i].position;
    sampled.keep.assign(samples.size(), 1);
    set.stats.merged = merge_near_duplicates(positions, frame.merge_radius * frame.scale, 0, sampled.keep);

    std::vector<Vec3> kept;
    for (size_t i = 0; i < samples.size(); ++i)
        if (sampled.keep[i]) {
            kept.push_back(positions[i]);
            sampled.kept_sample.push_back(static_cast<uint32_t>(i));
        }

    const KdTree tree(kept);
    std::vector<uint32_t> scratch;
    set.constraints.reserve(3 * kept.size());
    sampled.first_constraint.reserve(kept.size() + 1);
    for (size_t k = 0; k < kept.size(); ++k) {
        sampled.first_constraint.push_back(set.constraints.size());
        add_sample_constraints(tree, kept, static_cast<uint32_t>(k), samples[sampled.kept_sample[k]], frame, set,
                               scratch);
    }
    sampled.first_constraint.push_back(set.constraints.size());
    CT_RETURN_IF_ERROR(check_off_surface(sampled));
    return sampled;
}

}  // namespace model_detail

Result<ConstraintSet> make_constraints(std::span<const OrientedPolyline> polylines, const ModelFrame& frame)
{
    CT_ASSIGN_OR_RETURN(model_detail::SampledConstraints sampled, model_detail::sample_constraints(polylines, frame));
    return std::move(sampled.set);
}

}  // namespace contour
