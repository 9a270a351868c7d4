#include "contour/model/rbf_model.hpp"

#include "../core/test_support.hpp"
#include "analytic_ellipsoid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace contour {
namespace {

using testing::Ellipsoid;

const Ellipsoid kMineBody{Vec3(520000, 6700000, 1000), Vec3(75, 25, 12)};

// Levels 12 m apart and cross-cuts every `crosscut` metres through the ellipsoidal lens.
std::vector<OrientedPolyline> lens_sections(const Ellipsoid& body = kMineBody, double crosscut = 30)
{
    return testing::mine_sections(body, 12, crosscut, 160);
}

ModelOptions options_for(RbfSolver solver, RbfKernel kernel = RbfKernel::cubic, double spacing_fraction = 1.0 / 40)
{
    ModelOptions options;
    options.solve.solver = solver;
    options.solve.kernel = kernel;
    options.constraints.spacing_fraction = spacing_fraction;
    return options;
}

struct Variant {
    RbfSolver solver;
    RbfKernel kernel;
};

std::string variant_name(const ::testing::TestParamInfo<Variant>& param)
{
    return std::string(param.param.solver == RbfSolver::dense ? "dense" : "partition") +
           (param.param.kernel == RbfKernel::cubic ? "_cubic" : "_linear");
}

class RbfModelVariants : public ::testing::TestWithParam<Variant> {};

TEST_P(RbfModelVariants, HonoursItsConstraints)
{
    auto model = RbfModel::build(lens_sections(), options_for(GetParam().solver, GetParam().kernel));
    ASSERT_TRUE(model.ok()) << model.status().to_string();
    EXPECT_EQ(model->stats().solver, GetParam().solver);
    const double eps = model->frame().offset;
    double worst = 0;
    for (const Constraint& c : model->constraints())
        worst = std::max(worst, std::abs(model->value(model->frame().to_world(c.position)) - c.value));
    EXPECT_LT(worst, 1e-6 * eps);
}

TEST_P(RbfModelVariants, SeparatesInsideFromOutside)
{
    auto model = RbfModel::build(lens_sections(), options_for(GetParam().solver, GetParam().kernel));
    ASSERT_TRUE(model.ok()) << model.status().to_string();
    const Eigen::AlignedBox3d box = model->bounds();
    EXPECT_TRUE(box.contains(kMineBody.centre + kMineBody.axes) && box.contains(kMineBody.centre - kMineBody.axes));
    std::vector<Vec3> grid;
    for (int i = 0; i <= 30; ++i)
        for (int j = 0; j <= 20; ++j)
            for (int k = 0; k <= 12; ++k)
                grid.push_back(box.min() + box.sizes().cwiseProduct(Vec3(i / 30.0, j / 20.0, k / 12.0)));
    std::vector<double> f(grid.size());
    model->values(grid, f);
    int checked = 0, wrong = 0;
    for (size_t i = 0; i < grid.size(); ++i) {
        // Away from the surface by a fifth of the local size: there the sign is not a matter of accuracy.
        const double level = kMineBody.level(grid[i]);
        if (std::abs(level) < 0.2) continue;
        ++checked;
        wrong += (level < 0) != (f[i] < 0);
    }
    EXPECT_GT(checked, 5000);
    EXPECT_EQ(wrong, 0);
}

TEST_P(RbfModelVariants, BatchedValuesEqualSingleValues)
{
    auto model = RbfModel::build(lens_sections(), options_for(GetParam().solver, GetParam().kernel));
    ASSERT_TRUE(model.ok());
    const auto points = testing::near_surface_points(kMineBody, 300, 2.0);
    std::vector<double> f(points.size());
    model->values(points, f);
    for (size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(f[i], model->value(points[i]), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Solvers, RbfModelVariants,
                         ::testing::Values(Variant{RbfSolver::dense, RbfKernel::cubic},
                                           Variant{RbfSolver::dense, RbfKernel::linear},
                                           Variant{RbfSolver::partition_of_unity, RbfKernel::cubic},
                                           Variant{RbfSolver::partition_of_unity, RbfKernel::linear}),
                         variant_name);

TEST(RbfModel, RecoversAnEllipsoidSampledLikeAMine)
{
    // The quality bar for smooth bodies: RMS <= 0.5 %, Hausdorff <= 2 % of the diagonal.
    const auto sections = lens_sections(kMineBody, 15);
    auto model = RbfModel::build(sections, options_for(RbfSolver::partition_of_unity, RbfKernel::cubic, 1.0 / 60));
    ASSERT_TRUE(model.ok()) << model.status().to_string();
    const testing::SurfaceError error = testing::radial_surface_error(*model, kMineBody, 2000);
    const double diagonal = kMineBody.diagonal();
    RecordProperty("surface_rms_percent", std::to_string(100 * error.rms / diagonal));
    RecordProperty("surface_max_percent", std::to_string(100 * error.max / diagonal));
    EXPECT_EQ(error.missed, 0);
    EXPECT_LT(error.rms, 0.005 * diagonal);
    EXPECT_LT(error.max, 0.02 * diagonal);
}

TEST(RbfModel, PartitionOfUnityAgreesWithTheDenseSolution)
{
    const auto sections = lens_sections(kMineBody, 15);
    auto dense = RbfModel::build(sections, options_for(RbfSolver::dense));
    ModelOptions pu_options = options_for(RbfSolver::partition_of_unity);
    pu_options.frame = dense->frame();
    auto pu = RbfModel::build(sections, pu_options);
    ASSERT_TRUE(dense.ok() && pu.ok());
    ASSERT_EQ(dense->stats().constraints, pu->stats().constraints);
    EXPECT_GT(pu->stats().cells, 10u);

    const double eps = dense->frame().offset;
    const auto points = testing::near_surface_points(kMineBody, 2000, 2 * eps);
    std::vector<double> fd(points.size()), fp(points.size());
    dense->values(points, fd);
    pu->values(points, fp);
    double worst = 0, sum2 = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        worst = std::max(worst, std::abs(fd[i] - fp[i]));
        sum2 += (fd[i] - fp[i]) * (fd[i] - fp[i]);
    }
    const double rms = std::sqrt(sum2 / static_cast<double>(points.size()));
    RecordProperty("max_difference_over_eps", std::to_string(worst / eps));
    RecordProperty("rms_difference_over_eps", std::to_string(rms / eps));
    // f is in metres, about the signed distance near the data. Measured: max 0.96 eps, RMS 0.14 eps
    // (eps = 0.4 m), i.e. the surfaces lie centimetres to decimetres apart with sections 12-15 m apart.
    EXPECT_LT(worst, 2 * eps);
    EXPECT_LT(rms, 0.3 * eps);
}

TEST(RbfModel, MineGridCoordinatesGiveTheSameSurfaceAsTheOrigin)
{
    const Ellipsoid at_origin{Vec3::Zero(), kMineBody.axes};
    for (const RbfSolver solver : {RbfSolver::dense, RbfSolver::partition_of_unity}) {
        auto near = RbfModel::build(lens_sections(at_origin), options_for(solver));
        auto far = RbfModel::build(lens_sections(kMineBody), options_for(solver));
        ASSERT_TRUE(near.ok() && far.ok());
        const double eps = near->frame().offset;
        double worst = 0;
        for (const Vec3& p : testing::near_surface_points(at_origin, 500, eps))
            worst = std::max(worst, std::abs(near->value(p) - far->value(p + kMineBody.centre)));
        EXPECT_LT(worst, 1e-6 * eps) << (solver == RbfSolver::dense ? "dense" : "partition of unity");
    }
}

TEST(RbfModel, TheThreadCountChangesNoValue)
{
    // Mine-grid coordinates, both solvers, batches of several evaluation chunks.
    std::vector<Vec3> probes;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 20; ++j)
            for (int k = 0; k < 8; ++k) probes.push_back(kMineBody.centre + Vec3(-80 + 4.0 * i, -30 + 3.0 * j, -15 + 4.0 * k));
    for (RbfSolver solver : {RbfSolver::dense, RbfSolver::partition_of_unity}) {
        std::vector<double> reference;
        for (unsigned threads : {1u, 2u, 4u}) {
            ModelOptions options = options_for(solver);
            options.solve.threads = threads;
            auto model = RbfModel::build(lens_sections(), options);
            ASSERT_TRUE(model.ok()) << model.status().to_string();
            std::vector<double> f(probes.size());
            model->values(probes, f);
            if (reference.empty()) reference = f;
            for (size_t i = 0; i < f.size(); ++i) ASSERT_EQ(f[i], reference[i]) << threads << " threads, probe " << i;
        }
    }
}

TEST(RbfModel, AutomaticSolverSwitchesToThePartitionPastTheDenseSize)
{
    ModelOptions options = options_for(RbfSolver::automatic);
    options.solve.automatic_dense_max = 100000;
    auto small = RbfModel::build(lens_sections(), options);
    ASSERT_TRUE(small.ok());
    EXPECT_EQ(small->stats().solver, RbfSolver::dense);
    options.solve.automatic_dense_max = small->stats().constraints - 1;
    auto large = RbfModel::build(lens_sections(), options);
    ASSERT_TRUE(large.ok());
    EXPECT_EQ(large->stats().solver, RbfSolver::partition_of_unity);
}

TEST(RbfModel, TheDenseSolverRefusesSystemsPastItsLimit)
{
    ModelOptions options = options_for(RbfSolver::dense);
    options.solve.dense_limit = 200;
    auto model = RbfModel::build(lens_sections(), options);
    ASSERT_FALSE(model.ok());
    EXPECT_EQ(model.status().code(), Errc::out_of_memory);
}

TEST(RbfModel, ASingleFlatSectionIsRefusedNotGuessed)
{
    // One level with horizontal normals: nothing says how the body continues up or down.
    OrientedPolyline level = testing::ellipsoid_section(kMineBody, 2, 0, 80, 1).front();
    for (Vec3& n : level.normals) n = Vec3(n.x(), n.y(), 0).normalized();
    for (const RbfSolver solver : {RbfSolver::dense, RbfSolver::partition_of_unity}) {
        auto model = RbfModel::build(std::vector{level}, options_for(solver));
        ASSERT_FALSE(model.ok());
        EXPECT_EQ(model.status().code(), Errc::numerical) << model.status().to_string();
        EXPECT_NE(model.status().message().find("one plane"), std::string::npos) << model.status().to_string();
    }
}

TEST(RbfModel, BadInputIsRefused)
{
    auto sections = lens_sections();
    sections[2].normals[5].x() = std::numeric_limits<double>::quiet_NaN();
    auto model = RbfModel::build(sections);
    ASSERT_FALSE(model.ok());
    EXPECT_EQ(model.status().code(), Errc::invalid_argument);
    EXPECT_NE(model.status().message().find("vertex 5"), std::string::npos);

    EXPECT_EQ(RbfModel::build({}).status().code(), Errc::degenerate);

    ModelOptions bad;
    bad.bounds_padding = -1;
    EXPECT_EQ(RbfModel::build(lens_sections(), bad).status().code(), Errc::invalid_argument);
    bad = {};
    bad.solve.partition.overlap = 0.9;
    bad.solve.solver = RbfSolver::partition_of_unity;
    EXPECT_EQ(RbfModel::build(lens_sections(), bad).status().code(), Errc::invalid_argument);
}

TEST(RbfModel, ProgressReachesOneAndCancellationStops)
{
    for (const RbfSolver solver : {RbfSolver::dense, RbfSolver::partition_of_unity}) {
        ModelOptions options = options_for(solver);
        std::vector<double> fractions;
        options.solve.progress = [&](double f) {
            fractions.push_back(f);
            return true;
        };
        ASSERT_TRUE(RbfModel::build(lens_sections(), options).ok());
        ASSERT_FALSE(fractions.empty());
        EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
        EXPECT_NEAR(fractions.back(), 1.0, 1e-12);

        int calls = 0;
        options.solve.progress = [&](double) { return ++calls < 2; };
        auto cancelled = RbfModel::build(lens_sections(), options);
        ASSERT_FALSE(cancelled.ok());
        EXPECT_EQ(cancelled.status().code(), Errc::cancelled);
        EXPECT_EQ(calls, 2);
    }
}

}  // namespace
}  // namespace contour
