// The measurement of issue 4's "Hermite constraints as an alternative: measure
// which is better": the Hermite RBF and the off-surface RBF (the model's method,
// dense, phi = r^3) fitted to the same on-surface points of an analytic body, meshed
// alike and compared with the body's true surface. docs/HERMITE.md has the figures.
#pragma once

#include "dense_rbf.hpp"
#include "hermite_rbf.hpp"
#include "rbf_terms.hpp"

#include "contour/mesh/marching_cubes.hpp"
#include "contour/mesh/mesh_distance.hpp"
#include "contour/synth/body.hpp"
#include "contour/synth/mesh_clip.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

namespace contour::hermite_study {

struct OrientedPoints {
    std::vector<Vec3> points, normals;
    size_t size() const { return points.size(); }
};

// Vertices along each line about `spacing` metres apart (by arc length), skipping any within half
// the spacing of one already taken (where sections cross), as the model's constraints do.
inline OrientedPoints resample(const std::vector<Polyline3>& lines, const std::vector<std::vector<Vec3>>& normals,
                               double spacing)
{
    OrientedPoints out;
    const double merge2 = 0.25 * spacing * spacing;
    auto near_taken = [&](const Vec3& p) {
        return std::any_of(out.points.begin(), out.points.end(),
                           [&](const Vec3& q) { return (p - q).squaredNorm() < merge2; });
    };
    for (size_t l = 0; l < lines.size(); ++l) {
        double since = spacing;  // take the first vertex
        for (size_t i = 0; i < lines[l].points.size(); ++i) {
            if (i > 0) since += (lines[l].points[i] - lines[l].points[i - 1]).norm();
            if (since < spacing || near_taken(lines[l].points[i])) continue;
            out.points.push_back(lines[l].points[i]);
            out.normals.push_back(normals[l][i].normalized());
            since = 0;
        }
    }
    return out;
}

// The frame both methods solve in: centred on the points' box, its diagonal 2.
struct LocalFrame {
    Vec3 origin = Vec3::Zero();
    double scale = 1;
    Eigen::AlignedBox3d padded;  // the box plus a tenth of its diagonal: where both are meshed

    explicit LocalFrame(std::span<const Vec3> points)
    {
        Eigen::AlignedBox3d box;
        for (const Vec3& p : points) box.extend(p);
        origin = box.center();
        scale = 2 / box.diagonal().norm();
        const double pad = 0.1 * box.diagonal().norm();
        padded = Eigen::AlignedBox3d(box.min().array() - pad, box.max().array() + pad);
    }
    Vec3 local(const Vec3& world) const { return (world - origin) * scale; }
};

// The off-surface interpolant as a field in metres: f(x +- eps n) = +-eps, f(x) = 0.
class OffSurfaceField final : public ScalarField {
public:
    OffSurfaceField(const LocalFrame& frame, model_detail::RbfTerms terms) : frame_(frame), terms_(std::move(terms)) {}
    double value(const Vec3& point) const override
    {
        return model_detail::evaluate_terms(terms_, frame_.local(point)) / frame_.scale;
    }
    void values(std::span<const Vec3> points, std::span<double> out) const override
    {
        std::vector<double> x(points.size()), y(points.size()), z(points.size());
        for (size_t i = 0; i < points.size(); ++i) {
            const Vec3 p = frame_.local(points[i]);
            x[i] = p.x(), y[i] = p.y(), z[i] = p.z();
        }
        model_detail::evaluate_terms(terms_, x.data(), y.data(), z.data(), points.size(), out.data());
        for (double& v : out) v /= frame_.scale;
    }
    Eigen::AlignedBox3d bounds() const override { return frame_.padded; }

private:
    LocalFrame frame_;
    model_detail::RbfTerms terms_;
};

struct Fitted {
    std::unique_ptr<ScalarField> field;
    size_t unknowns = 0;
    double rcond = 0;   // Eigen's PartialPivLU estimate for the full system in the local frame
    double seconds = 0; // the fit, wall clock (context only: the machine is shared)
    Status status = Status::success();
};

inline double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline Fitted fit_hermite(const OrientedPoints& data)
{
    Fitted out;
    const auto start = std::chrono::steady_clock::now();
    model_detail::HermiteOptions options;
    Result<model_detail::HermiteRbf> rbf = model_detail::HermiteRbf::fit(data.points, data.normals, options);
    out.seconds = seconds_since(start);
    if (!rbf.ok()) {
        out.status = rbf.status();
        return out;
    }
    out.unknowns = rbf->unknowns();
    out.rcond = rbf->rcond();
    out.field = std::make_unique<model_detail::HermiteRbf>(std::move(rbf).value());
    return out;
}

// The saddle-point system [A P; P^T 0] of the off-surface constraints, for its condition estimate
// in the same terms as the Hermite system's (DenseRbf's own estimate is of the projected system).
inline double off_surface_rcond(std::span<const Vec3> local)
{
    const Eigen::Index n = static_cast<Eigen::Index>(local.size()), size = n + 4;
    Eigen::MatrixXd system = Eigen::MatrixXd::Zero(size, size);
    for (Eigen::Index j = 0; j < n; ++j) {
        const Vec3& pj = local[static_cast<size_t>(j)];
        for (Eigen::Index i = 0; i < n; ++i) system(i, j) = model_detail::hermite_phi(local[static_cast<size_t>(i)] - pj);
        system(j, n) = system(n, j) = 1;
        system.block<1, 3>(j, n + 1) = pj.transpose();
        system.block<3, 1>(n + 1, j) = pj;
    }
    return Eigen::PartialPivLU<Eigen::MatrixXd>(system).rcond();
}

// Off-surface points at +-eps (metres) along the normals, with the model's dense solver.
inline Fitted fit_off_surface(const OrientedPoints& data, double eps)
{
    Fitted out;
    const LocalFrame frame(data.points);
    std::vector<Vec3> local;
    std::vector<double> values;
    for (size_t i = 0; i < data.size(); ++i) {
        const Vec3 p = frame.local(data.points[i]), n = data.normals[i];
        const double e = eps * frame.scale;
        local.insert(local.end(), {p, p + e * n, p - e * n});
        values.insert(values.end(), {0.0, e, -e});
    }
    const auto start = std::chrono::steady_clock::now();
    model_detail::DenseRbf::Options options;
    options.max_points = local.size();
    Result<model_detail::DenseRbf> rbf = model_detail::DenseRbf::fit(local, values, {}, options);
    out.seconds = seconds_since(start);
    if (!rbf.ok()) {
        out.status = rbf.status();
        return out;
    }
    out.unknowns = local.size() + 4;
    out.rcond = off_surface_rcond(local);
    out.field = std::make_unique<OffSurfaceField>(frame, rbf->terms());
    return out;
}

struct Quality {
    double rms_percent = 0;        // of the data's diagonal, both ways inside the data's box
    double hausdorff_percent = 0;  // the larger one-sided maximum
    double wrong_sign_inside = 0;  // fraction of probes in the data's box, >= 2 % of the diagonal off the surface
    double wrong_sign_beyond = 0;  // the same beyond the data's box, within the meshed region
    bool ok = false;
};

// Drive frame: x along strike, y across it, z up (the frame the data's box is taken in).
inline Eigen::Matrix3d drive_frame(double strike_azimuth_deg)
{
    const double a = strike_azimuth_deg * std::numbers::pi / 180.0;
    const Vec3 along(std::sin(a), std::cos(a), 0.0);
    Eigen::Matrix3d rotation;
    rotation.row(0) = along.transpose();
    rotation.row(1) = Vec3::UnitZ().cross(along).transpose();
    rotation.row(2) = Vec3::UnitZ().transpose();
    return rotation;
}

struct Truth {
    const synth::Body* body = nullptr;
    Mesh mesh;                   // the body's surface, finer than the models' cell
    Eigen::Matrix3d to_frame;    // mine grid to the drives' frame
    Eigen::AlignedBox3d covered; // the data's box in that frame
    Eigen::AlignedBox3d region;  // where the models are meshed (mine grid)
    double diagonal = 0;         // of the data's box in the mine grid
};

inline Quality measure(const ScalarField& field, const Truth& truth)
{
    Quality q;
    MarchingCubesOptions cubes;
    cubes.cell_size = truth.diagonal / 150.0;  // the pipeline's default cell
    cubes.region = truth.region;
    Result<Mesh> mesh = marching_cubes(field, cubes);
    if (!mesh.ok() || mesh->empty()) return q;
    const Mesh model_part = synth::clip_to_box(*mesh, truth.to_frame, truth.covered);
    const Mesh truth_part = synth::clip_to_box(truth.mesh, truth.to_frame, truth.covered);
    if (model_part.empty() || truth_part.empty()) return q;
    DistanceOptions sampling;
    sampling.spacing = truth.diagonal / 300.0;
    Result<SurfaceDistance> from_model = surface_distance(model_part, truth.mesh, sampling);
    Result<SurfaceDistance> from_truth = surface_distance(truth_part, *mesh, sampling);
    if (!from_model.ok() || !from_truth.ok()) return q;
    const double n_model = static_cast<double>(from_model->samples), n_truth = static_cast<double>(from_truth->samples);
    const double mean_square = (n_model * from_model->rms * from_model->rms + n_truth * from_truth->rms * from_truth->rms) /
                               (n_model + n_truth);
    q.rms_percent = 100.0 * std::sqrt(mean_square) / truth.diagonal;
    q.hausdorff_percent = 100.0 * std::max(from_model->max, from_truth->max) / truth.diagonal;

    // Signs on a lattice over the meshed region, away from the true surface (its value() is close
    // to a signed distance there): a wrong sign is a spurious sheet or a missing piece.
    const int steps = 40;
    const Vec3 lo = truth.region.min(), extent = truth.region.sizes();
    size_t inside = 0, inside_wrong = 0, beyond = 0, beyond_wrong = 0;
    for (int i = 0; i <= steps; ++i)
        for (int j = 0; j <= steps; ++j)
            for (int k = 0; k <= steps; ++k) {
                const Vec3 p = lo + extent.cwiseProduct(Vec3(i, j, k) / steps);
                const double t = truth.body->value(p);
                if (std::abs(t) < 0.02 * truth.diagonal) continue;
                const bool wrong = (field.value(p) < 0) != (t < 0);
                if (truth.covered.contains(truth.to_frame * p))
                    ++inside, inside_wrong += wrong;
                else
                    ++beyond, beyond_wrong += wrong;
            }
    q.wrong_sign_inside = inside ? static_cast<double>(inside_wrong) / static_cast<double>(inside) : 0;
    q.wrong_sign_beyond = beyond ? static_cast<double>(beyond_wrong) / static_cast<double>(beyond) : 0;
    q.ok = true;
    return q;
}

}  // namespace contour::hermite_study
