// The whole modelling pipeline (normals, RBF model, marching cubes, remeshing)
// on the analytic bodies of tools/synth sampled like a mine, against their true
// surfaces (issue 4: RMS <= 0.5 %, Hausdorff <= 2 % of the bounding-box diagonal).
//
// Where the comparison is made: the data say nothing beyond the outermost
// sections, so both surfaces are compared only inside the data's box in the
// drives' frame (along strike, across strike, RL): the span between the first
// and last cross-cut along strike, between the lowest and highest level loop or
// cross-cut reach in RL, and across strike as far as any section reaches. Inside
// that box every point of either surface counts, measured against the whole of
// the other surface (so a bulge or a hole near the box's walls still counts).
// Percentages are of the data's bounding-box diagonal in the mine grid, the
// size the pipeline scales its cell and eps by. docs/MODEL_QUALITY.md has the figures.
#include "contour/mesh/marching_cubes.hpp"
#include "contour/mesh/mesh_distance.hpp"
#include "contour/normals/network_bounds.hpp"
#include "contour/pipeline/model_pipeline.hpp"
#include "contour/synth/bodies.hpp"
#include "contour/synth/mine_sections.hpp"
#include "contour/synth/noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <string>

namespace contour {
namespace {

std::unique_ptr<synth::Body> body_named(const std::string& name)
{
    for (auto& body : synth::standard_bodies())
        if (name == body->name()) return std::move(body);
    return nullptr;
}

// Mine grid to the drives' frame: x along strike, y across it (horizontal), z up.
class DriveFrame {
public:
    explicit DriveFrame(double strike_azimuth_deg)
    {
        const double a = strike_azimuth_deg * std::numbers::pi / 180.0;
        const Vec3 along(std::sin(a), std::cos(a), 0.0);  // azimuth clockwise from grid north (y)
        rotation_.row(0) = along.transpose();
        rotation_.row(1) = Vec3::UnitZ().cross(along).transpose();
        rotation_.row(2) = Vec3::UnitZ().transpose();
    }
    Vec3 operator()(const Vec3& grid) const { return rotation_ * grid; }

private:
    Eigen::Matrix3d rotation_;
};

// The triangles of `mesh` whose three vertices lie in `box` (in the drives' frame).
Mesh clipped(const Mesh& mesh, const DriveFrame& frame, const Eigen::AlignedBox3d& box)
{
    Mesh out;
    out.origin = mesh.origin;
    std::vector<int64_t> remap(mesh.vertices.size(), -1);
    for (const auto& t : mesh.triangles) {
        if (!std::all_of(t.begin(), t.end(), [&](uint32_t v) { return box.contains(frame(mesh.absolute(v))); }))
            continue;
        std::array<uint32_t, 3> kept{};
        for (size_t c = 0; c < 3; ++c) {
            if (remap[t[c]] < 0) {
                remap[t[c]] = static_cast<int64_t>(out.vertices.size());
                out.vertices.push_back(mesh.vertices[t[c]]);
            }
            kept[c] = static_cast<uint32_t>(remap[t[c]]);
        }
        out.triangles.push_back(kept);
    }
    return out;
}

struct Quality {
    double rms_percent = 0;
    double hausdorff_percent = 0;
    double model_to_truth_percent = 0;  // the larger one-sided maximum tells where a miss is
    double truth_to_model_percent = 0;
};

struct Case {
    const char* body;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.body; }

class MineSpacedBodies : public ::testing::TestWithParam<Case> {};

// Levels 12 m, cross-cuts 15 m apart, a longitudinal section and a raise (the
// mine layout of tools/synth's defaults); vertices every metre, 5 cm tracing noise.
TEST_P(MineSpacedBodies, ModelMatchesTheTrueSurfaceWhereTheSectionsReach)
{
    const auto body = body_named(GetParam().body);
    ASSERT_NE(body, nullptr);
    const synth::MineSectionOptions layout;
    Result<std::vector<synth::SampledPolyline>> sampled = synth::mine_sections_of(*body, layout);
    ASSERT_TRUE(sampled.ok()) << sampled.status().to_string();
    ASSERT_TRUE(synth::add_digitisation_noise(*sampled, 0.05, 7).ok());
    std::vector<Polyline3> lines;
    for (const auto& s : *sampled) lines.push_back(s.line);

    Result<ModelPipelineResult> result = run_model_pipeline(lines, {});
    ASSERT_TRUE(result.ok()) << result.status().to_string();

    const double diagonal = polyline_diagonal(lines);
    MarchingCubesOptions fine;
    fine.cell_size = diagonal / 500.0;
    fine.region = body->bounds();
    fine.lipschitz = 1.5;  // the bodies' value() is close to a signed distance
    Result<Mesh> truth = marching_cubes(*body, fine);
    ASSERT_TRUE(truth.ok()) << truth.status().to_string();

    const DriveFrame frame(layout.strike_azimuth_deg);
    Eigen::AlignedBox3d covered;
    for (const Polyline3& line : lines)
        for (const Vec3& p : line.points) covered.extend(frame(p));
    const Mesh model_part = clipped(result->mesh, frame, covered);
    const Mesh truth_part = clipped(*truth, frame, covered);
    ASSERT_FALSE(model_part.empty());
    ASSERT_FALSE(truth_part.empty());

    DistanceOptions sampling;
    sampling.spacing = diagonal / 300.0;
    Result<SurfaceDistance> from_model = surface_distance(model_part, *truth, sampling);
    Result<SurfaceDistance> from_truth = surface_distance(truth_part, result->mesh, sampling);
    ASSERT_TRUE(from_model.ok()) << from_model.status().to_string();
    ASSERT_TRUE(from_truth.ok()) << from_truth.status().to_string();

    Quality q;
    const double n_model = static_cast<double>(from_model->samples);
    const double n_truth = static_cast<double>(from_truth->samples);
    const double mean_square =
        (n_model * from_model->rms * from_model->rms + n_truth * from_truth->rms * from_truth->rms) /
        (n_model + n_truth);
    q.rms_percent = 100.0 * std::sqrt(mean_square) / diagonal;
    q.model_to_truth_percent = 100.0 * from_model->max / diagonal;
    q.truth_to_model_percent = 100.0 * from_truth->max / diagonal;
    q.hausdorff_percent = std::max(q.model_to_truth_percent, q.truth_to_model_percent);
    std::printf("%s: %zu constraints, RMS %.3f %%, Hausdorff %.3f %% (model->truth %.3f %%, truth->model %.3f %%) "
                "of %.1f m\n",
                GetParam().body, result->model.constraints, q.rms_percent, q.hausdorff_percent,
                q.model_to_truth_percent, q.truth_to_model_percent, diagonal);
    EXPECT_LE(q.rms_percent, 0.5);
    EXPECT_LE(q.hausdorff_percent, 2.0);
}

INSTANTIATE_TEST_SUITE_P(Bodies, MineSpacedBodies,
                         ::testing::Values(Case{"ellipsoidal_lens"}, Case{"folded_vein"}, Case{"merged_lenses"},
                                           Case{"thin_steep_tabular"}, Case{"bent_lens"}),
                         [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.body); });

}  // namespace
}  // namespace contour
