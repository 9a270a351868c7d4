// The implicit model on the analytic bodies of tools/synth sampled like a mine,
// against their true surfaces (issue 4: RMS <= 0.5 %, Hausdorff <= 2 % of the
// bounding-box diagonal), twice: the whole pipeline (estimated normals, RBF model,
// marching cubes, remeshing), and the model alone on the true normals, which
// tells a miss of the model from a miss of the normals.
//
// Where the comparison is made: the data say nothing beyond the outermost
// sections, so both surfaces are compared only inside the data's box in the
// drives' frame (along strike, across strike, RL): along strike as far as the
// levels' loops reach, in RL from the lowest to the highest point any section
// reaches. Inside that box every point of either surface counts, measured
// against the whole of the other surface (so a bulge or a hole near the box's
// walls still counts). Percentages are of the data's bounding-box diagonal in
// the mine grid, the size the pipeline scales its cell and eps by.
// docs/MODEL_QUALITY.md has the figures.
#include "contour/mesh/marching_cubes.hpp"
#include "contour/mesh/mesh_distance.hpp"
#include "contour/normals/network_bounds.hpp"
#include "contour/pipeline/model_pipeline.hpp"
#include "contour/synth/bodies.hpp"
#include "contour/synth/mesh_clip.hpp"
#include "contour/synth/mine_sections.hpp"
#include "contour/synth/noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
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
    const Eigen::Matrix3d& matrix() const { return rotation_; }

private:
    Eigen::Matrix3d rotation_;
};

struct Quality {
    double rms_percent = 0;
    double hausdorff_percent = 0;
};

// Levels 12 m, cross-cuts 15 m apart, a longitudinal section and a raise (the
// mine layout of tools/synth's defaults); vertices every metre, 5 cm tracing noise.
class MineSpacedBody : public ::testing::TestWithParam<const char*> {
protected:
    void SetUp() override
    {
        body_ = body_named(GetParam());
        ASSERT_NE(body_, nullptr);
        Result<std::vector<synth::SampledPolyline>> sampled = synth::mine_sections_of(*body_, layout_);
        ASSERT_TRUE(sampled.ok()) << sampled.status().to_string();
        ASSERT_TRUE(synth::add_digitisation_noise(*sampled, 0.05, 7).ok());
        sampled_ = std::move(sampled).value();
        for (const auto& s : sampled_) lines_.push_back(s.line);
        diagonal_ = polyline_diagonal(lines_);
    }

    // Against the body's surface, meshed finely enough (diagonal / 300) that its own error is negligible.
    Quality measure(const Mesh& model, const char* what) const
    {
        MarchingCubesOptions fine;
        fine.cell_size = diagonal_ / 300.0;
        fine.region = body_->bounds();
        fine.lipschitz = 1.5;  // the bodies' value() is close to a signed distance
        Result<Mesh> truth = marching_cubes(*body_, fine);
        EXPECT_TRUE(truth.ok()) << truth.status().to_string();
        if (!truth.ok()) return {};

        const DriveFrame frame(layout_.strike_azimuth_deg);
        Eigen::AlignedBox3d covered;
        for (const Polyline3& line : lines_)
            for (const Vec3& p : line.points) covered.extend(frame(p));
        const Mesh model_part = synth::clip_to_box(model, frame.matrix(), covered);
        const Mesh truth_part = synth::clip_to_box(*truth, frame.matrix(), covered);
        EXPECT_FALSE(model_part.empty());
        EXPECT_FALSE(truth_part.empty());
        if (model_part.empty() || truth_part.empty()) return {};

        DistanceOptions sampling;
        sampling.spacing = diagonal_ / 300.0;
        Result<SurfaceDistance> from_model = surface_distance(model_part, *truth, sampling);
        Result<SurfaceDistance> from_truth = surface_distance(truth_part, model, sampling);
        EXPECT_TRUE(from_model.ok()) << from_model.status().to_string();
        EXPECT_TRUE(from_truth.ok()) << from_truth.status().to_string();
        if (!from_model.ok() || !from_truth.ok()) return {};

        const double n_model = static_cast<double>(from_model->samples);
        const double n_truth = static_cast<double>(from_truth->samples);
        const double mean_square =
            (n_model * from_model->rms * from_model->rms + n_truth * from_truth->rms * from_truth->rms) /
            (n_model + n_truth);
        Quality q;
        q.rms_percent = 100.0 * std::sqrt(mean_square) / diagonal_;
        q.hausdorff_percent = 100.0 * std::max(from_model->max, from_truth->max) / diagonal_;
        std::printf(
            "%s, %s: RMS %.3f %%, Hausdorff %.3f %% (model to truth %.3f %%, truth to model %.3f %%) of %.1f m\n",
            GetParam(), what, q.rms_percent, q.hausdorff_percent, 100.0 * from_model->max / diagonal_,
            100.0 * from_truth->max / diagonal_, diagonal_);
        return q;
    }

    const synth::MineSectionOptions layout_{};
    std::unique_ptr<synth::Body> body_;
    std::vector<synth::SampledPolyline> sampled_;
    std::vector<Polyline3> lines_;
    double diagonal_ = 0;
};

class Pipeline : public MineSpacedBody {};
class ModelOnTrueNormals : public MineSpacedBody {};

TEST_P(Pipeline, MatchesTheTrueSurfaceWhereTheSectionsReach)
{
    Result<ModelPipelineResult> result = run_model_pipeline(lines_, {});
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    const Quality q = measure(result->mesh, "pipeline");
    EXPECT_LE(q.rms_percent, 0.5);
    EXPECT_LE(q.hausdorff_percent, 2.0);
}

// The same model options and cell as the pipeline, without remeshing.
TEST_P(ModelOnTrueNormals, MatchesTheTrueSurfaceWhereTheSectionsReach)
{
    std::vector<OrientedPolyline> oriented;
    for (const auto& s : sampled_) oriented.push_back({s.line, s.true_normals});
    Result<RbfModel> model = RbfModel::build(oriented, ModelPipelineOptions{}.model);
    ASSERT_TRUE(model.ok()) << model.status().to_string();
    MarchingCubesOptions cubes;
    cubes.cell_size = ModelPipelineOptions{}.cell_fraction * diagonal_;
    Result<Mesh> mesh = marching_cubes(*model, cubes);
    ASSERT_TRUE(mesh.ok()) << mesh.status().to_string();
    const Quality q = measure(*mesh, "true normals");
    EXPECT_LE(q.rms_percent, 0.5);
    EXPECT_LE(q.hausdorff_percent, 2.0);
}

// The partition of unity against the exact dense interpolant on the same mine-spaced data, meshed
// alike: measured 1.1 % apart (RMS 0.10 %), well inside the bounds on the truth; the bounds here
// leave room for noise in the cells' placement, not for a solver that goes its own way.
class SolversAgree : public MineSpacedBody {};

TEST_P(SolversAgree, PartitionOfUnityStaysNearTheDenseSurface)
{
    std::vector<OrientedPolyline> oriented;
    for (const auto& s : sampled_) oriented.push_back({s.line, s.true_normals});
    MarchingCubesOptions cubes;
    cubes.cell_size = ModelPipelineOptions{}.cell_fraction * diagonal_;
    std::vector<Mesh> meshes;
    for (RbfSolver solver : {RbfSolver::dense, RbfSolver::partition_of_unity}) {
        ModelOptions options;
        options.solve.solver = solver;
        Result<RbfModel> model = RbfModel::build(oriented, options);
        ASSERT_TRUE(model.ok()) << model.status().to_string();
        Result<Mesh> mesh = marching_cubes(*model, cubes);
        ASSERT_TRUE(mesh.ok()) << mesh.status().to_string();
        meshes.push_back(std::move(mesh).value());
    }
    DistanceOptions sampling;
    sampling.spacing = diagonal_ / 300.0;
    Result<SurfaceDistance> apart = hausdorff_distance(meshes[0], meshes[1], sampling);
    ASSERT_TRUE(apart.ok()) << apart.status().to_string();
    const double hausdorff = 100.0 * apart->max / diagonal_, rms = 100.0 * apart->rms / diagonal_;
    std::printf("%s: dense and partition of unity %.3f %% apart (RMS %.3f %%)\n", GetParam(), hausdorff, rms);
    EXPECT_LE(hausdorff, 1.5);
    EXPECT_LE(rms, 0.2);
}

std::string body_name(const ::testing::TestParamInfo<const char*>& param)
{
    return param.param;
}

INSTANTIATE_TEST_SUITE_P(Bodies, ModelOnTrueNormals,
                         ::testing::Values("ellipsoidal_lens", "folded_vein", "merged_lenses", "thin_steep_tabular",
                                           "bent_lens"),
                         body_name);
INSTANTIATE_TEST_SUITE_P(Bodies, Pipeline,
                         ::testing::Values("ellipsoidal_lens", "folded_vein", "merged_lenses", "thin_steep_tabular",
                                           "bent_lens"),
                         body_name);
// The smallest body (3 900 constraints) keeps the dense solve within its limit and the test short.
INSTANTIATE_TEST_SUITE_P(Bodies, SolversAgree, ::testing::Values("bent_lens"), body_name);

}  // namespace
}  // namespace contour
