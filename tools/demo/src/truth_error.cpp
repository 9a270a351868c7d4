#include "contour/demo/truth_error.hpp"

#include "contour/mesh/marching_cubes.hpp"
#include "contour/mesh/mesh_distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace contour::demo {
namespace {

// Contact vertices hashed into cells of `reach`: a point is within reach of
// the data when a vertex in one of the 27 cells around it is that close.
class NearData {
public:
    NearData(std::span<const Polyline3> contacts, double reach, const Vec3& origin) : reach_(reach), origin_(origin)
    {
        for (const Polyline3& line : contacts)
            for (const Vec3& p : line.points) cells_[key(cell_of(p))].push_back(p);
    }

    bool near(const Vec3& p) const
    {
        const Eigen::Vector3i c = cell_of(p);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
                    if (it == cells_.end()) continue;
                    for (const Vec3& q : it->second)
                        if ((q - p).squaredNorm() <= reach_ * reach_) return true;
                }
        return false;
    }

private:
    Eigen::Vector3i cell_of(const Vec3& p) const { return ((p - origin_) / reach_).array().floor().cast<int>(); }
    static int64_t key(const Eigen::Vector3i& c)
    {
        return (static_cast<int64_t>(c.x()) * 73856093) ^ (static_cast<int64_t>(c.y()) * 19349663) ^
               (static_cast<int64_t>(c.z()) * 83492791);
    }

    double reach_;
    Vec3 origin_;
    std::unordered_map<int64_t, std::vector<Vec3>> cells_;  // hash collisions only add candidates
};

double triangle_area(const Mesh& m, const std::array<uint32_t, 3>& t)
{
    return 0.5 * (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
}

}  // namespace

Result<TruthError> error_against_truth(const Mesh& model, const synth::Body& body, double cell,
                                       std::span<const Polyline3> contacts, double reach)
{
    if (model.empty()) return Status::error(Errc::invalid_argument, "truth error: the model mesh is empty");
    if (!(cell > 0.0) || !(reach > 0.0))
        return Status::error(Errc::invalid_argument, "truth error: cell and reach must be positive");
    TruthError error;
    double sum = 0.0;
    for (size_t k = 0; k < model.vertices.size(); ++k) {
        const double d = synth::distance_to_surface(body, model.absolute(k));
        sum += d * d;
        error.model_max = std::max(error.model_max, d);
    }
    error.model_rms = std::sqrt(sum / static_cast<double>(model.vertices.size()));

    MarchingCubesOptions mc;
    mc.cell_size = cell;
    mc.vertex_normals = false;
    CT_ASSIGN_OR_RETURN(const Mesh truth, marching_cubes(body, mc));
    const NearData data(contacts, reach, truth.origin);
    Mesh covered;
    covered.origin = truth.origin;
    covered.vertices = truth.vertices;
    double covered_area = 0.0, area = 0.0;
    for (const auto& t : truth.triangles) {
        const double a = triangle_area(truth, t);
        area += a;
        const Vec3 centre = truth.origin + (truth.vertices[t[0]] + truth.vertices[t[1]] + truth.vertices[t[2]]) / 3.0;
        if (!data.near(centre)) continue;
        covered.triangles.push_back(t);
        covered_area += a;
    }
    if (covered.triangles.empty())
        return Status::error(Errc::invalid_argument, "truth error: no true surface within reach of the contacts");
    CT_ASSIGN_OR_RETURN(const SurfaceDistance back, surface_distance(covered, model));
    error.truth_max = back.max;
    error.truth_rms = back.rms;
    error.covered_share = area > 0.0 ? covered_area / area : 0.0;
    error.body_diagonal = body.bounds().diagonal().norm();
    return error;
}

}  // namespace contour::demo
