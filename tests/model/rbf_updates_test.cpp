#include "contour/model/rbf_model.hpp"

#include "../core/test_support.hpp"
#include "analytic_ellipsoid.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace contour {
namespace {

using testing::Ellipsoid;

const Ellipsoid kMineBody{Vec3(520000, 6700000, 1000), Vec3(75, 25, 12)};

ModelOptions options_for(RbfSolver solver)
{
    ModelOptions options;
    options.solve.solver = solver;
    options.constraints.spacing_fraction = 1.0 / 40;
    return options;
}

// max |a - b| over points near the surface, relative to max |b|.
double relative_difference(const RbfModel& a, const RbfModel& b)
{
    const auto points = testing::near_surface_points(kMineBody, 1500, 3.0);
    double worst = 0, scale = 0;
    for (const Vec3& p : points) {
        const double fb = b.value(p);
        worst = std::max(worst, std::abs(a.value(p) - fb));
        scale = std::max(scale, std::abs(fb));
    }
    return worst / scale;
}

// The same polylines solved from scratch in the updated model's frame.
RbfModel rebuild(const RbfModel& model, RbfSolver solver)
{
    ModelOptions options = options_for(solver);
    options.frame = model.frame();
    auto fresh = RbfModel::build(model.polylines(), options);
    EXPECT_TRUE(fresh.ok()) << fresh.status().to_string();
    return std::move(fresh).value();
}

class RbfUpdates : public ::testing::TestWithParam<RbfSolver> {};

TEST_P(RbfUpdates, AddingSectionsEqualsARebuild)
{
    const auto sections = testing::mine_sections(kMineBody, 12, 15, 160);
    const std::span<const OrientedPolyline> all(sections);
    auto model = RbfModel::build(all.first(sections.size() - 3), options_for(GetParam()));
    ASSERT_TRUE(model.ok()) << model.status().to_string();
    const size_t before = model->stats().constraints;

    ASSERT_TRUE(model->add_polylines(all.last(2)).ok());
    ASSERT_TRUE(model->add_polylines(all.subspan(sections.size() - 3, 1)).ok());
    const UpdateStats& update = model->stats().last_update;
    EXPECT_TRUE(update.incremental);
    EXPECT_GT(update.constraints_added, 0u);
    EXPECT_GT(model->stats().constraints, before);
    if (GetParam() == RbfSolver::partition_of_unity) {
        EXPECT_GT(update.cells_reused, update.cells_solved);
        // The cells the new section reaches border their kept factors.
        EXPECT_GT(update.cells_bordered, 0u);
        EXPECT_GT(model->stats().factor_bytes, 0u);
    }

    EXPECT_LT(relative_difference(*model, rebuild(*model, GetParam())), 1e-6);
}

TEST_P(RbfUpdates, ChangingNormalsEqualsARebuild)
{
    const auto sections = testing::mine_sections(kMineBody, 12, 15, 160);
    auto model = RbfModel::build(sections, options_for(GetParam()));
    ASSERT_TRUE(model.ok());
    // Tilt the normals of one cross-cut, as a re-estimation after a new pin would.
    const OrientedPolyline& target = sections[4];
    std::vector<Vec3> tilted;
    for (const Vec3& n : target.normals) tilted.push_back((n + Vec3(0.3, 0, 0.1)).normalized());
    ASSERT_TRUE(model->set_normals(target.line.id, tilted).ok());
    EXPECT_TRUE(model->stats().last_update.incremental);
    EXPECT_GT(model->stats().last_update.constraints_removed, 0u);
    EXPECT_EQ(model->polylines()[4].normals, tilted);

    EXPECT_LT(relative_difference(*model, rebuild(*model, GetParam())), 1e-6);
}

TEST_P(RbfUpdates, RemovingAPolylineEqualsARebuild)
{
    const auto sections = testing::mine_sections(kMineBody, 12, 15, 160);
    auto model = RbfModel::build(sections, options_for(GetParam()));
    ASSERT_TRUE(model.ok());
    ASSERT_TRUE(model->remove_polyline(sections[3].line.id).ok());
    EXPECT_EQ(model->polylines().size(), sections.size() - 1);
    EXPECT_LT(relative_difference(*model, rebuild(*model, GetParam())), 1e-6);
}

TEST_P(RbfUpdates, ReplacingThePolylinesEqualsARebuild)
{
    const auto sections = testing::mine_sections(kMineBody, 12, 15, 160);
    const std::span<const OrientedPolyline> all(sections);
    auto model = RbfModel::build(all.first(sections.size() - 1), options_for(GetParam()));
    ASSERT_TRUE(model.ok()) << model.status().to_string();
    // At once: one polyline gone, one new, one with new normals (a re-estimation after an edit).
    // The one gone is a cross-cut near the middle: the dense solver refits when an extreme point
    // it projects the polynomial on goes.
    ASSERT_NEAR(sections[7].line.points.front().x(), kMineBody.centre.x() + 7.5, 1e-6);
    std::vector<OrientedPolyline> next(sections.begin(), sections.end());
    next.erase(next.begin() + 7);
    for (Vec3& n : next[5].normals) n = (n + Vec3(0.2, 0, 0.1)).normalized();
    ASSERT_TRUE(model->replace_polylines(next).ok());
    const UpdateStats& update = model->stats().last_update;
    EXPECT_TRUE(update.incremental);
    EXPECT_GT(update.constraints_added, 0u);
    EXPECT_GT(update.constraints_removed, 0u);
    if (GetParam() == RbfSolver::partition_of_unity) {
        EXPECT_GT(update.cells_reused, 0u);
    }
    ASSERT_EQ(model->polylines().size(), next.size());
    EXPECT_EQ(model->polylines()[5].normals, next[5].normals);

    EXPECT_LT(relative_difference(*model, rebuild(*model, GetParam())), 1e-6);

    // Bad input leaves the model as it was.
    std::vector<OrientedPolyline> twice = next;
    twice.push_back(next.front());
    const double probe = model->value(kMineBody.centre);
    EXPECT_EQ(model->replace_polylines(twice).code(), Errc::invalid_argument);
    EXPECT_EQ(model->value(kMineBody.centre), probe);
    EXPECT_EQ(model->polylines().size(), next.size());
}

TEST_P(RbfUpdates, NormalsRoundedDifferentlyNeedNoNewSolve)
{
    const auto sections = testing::mine_sections(kMineBody, 12, 15, 160);
    auto model = RbfModel::build(sections, options_for(GetParam()));
    ASSERT_TRUE(model.ok()) << model.status().to_string();
    const auto tilted = [&](double by) {
        std::vector<OrientedPolyline> next = sections;
        for (OrientedPolyline& p : next)
            for (Vec3& n : p.normals) n = (n + Vec3(by, 0, 0)).normalized();
        return next;
    };
    // A re-estimate that moves the off-surface constraints by picometres: every cell stays.
    ASSERT_TRUE(model->replace_polylines(tilted(1e-11)).ok());
    const UpdateStats& update = model->stats().last_update;
    EXPECT_EQ(update.constraints_removed, 0u);
    EXPECT_EQ(update.cells_solved, 0u);
    EXPECT_LT(relative_difference(*model, rebuild(*model, GetParam())), 1e-6);
    // ...while a millionth is a change.
    ASSERT_TRUE(model->replace_polylines(tilted(1e-6)).ok());
    EXPECT_GT(model->stats().last_update.constraints_removed, 0u);
    EXPECT_LT(relative_difference(*model, rebuild(*model, GetParam())), 1e-6);
}

TEST(RbfUpdates, TurnedNormalsAreSolvedOnTheKeptFactors)
{
    const auto sections = testing::mine_sections(kMineBody, 12, 15, 160);
    auto model = RbfModel::build(sections, options_for(RbfSolver::partition_of_unity));
    ASSERT_TRUE(model.ok()) << model.status().to_string();
    // A re-estimate after a new section turns the normals of its neighbours a little: their
    // off-surface constraints move, the cells keep their factors and iterate on them.
    const auto turned = [&](double by) {
        std::vector<OrientedPolyline> next = sections;
        for (size_t p = 3; p < 6; ++p)
            for (Vec3& n : next[p].normals) n = (n + Vec3(by, 0, by)).normalized();
        return next;
    };
    for (double by : {0.02, 0.05}) {
        // The second turn moves the constraints again from the factor of the first build.
        ASSERT_TRUE(model->replace_polylines(turned(by)).ok());
        const UpdateStats& update = model->stats().last_update;
        EXPECT_GT(update.cells_moved, 0u) << by;
        EXPECT_LE(update.cells_moved, update.cells_bordered);
        EXPECT_GE(update.moved_iterations, update.cells_moved);
        EXPECT_LT(relative_difference(*model, rebuild(*model, RbfSolver::partition_of_unity)), 1e-6) << by;
    }
}

TEST_P(RbfUpdates, ACancelledUpdateLeavesTheModelUnchanged)
{
    const auto sections = testing::mine_sections(kMineBody, 12, 15, 160);
    const std::span<const OrientedPolyline> all(sections);
    auto model = RbfModel::build(all.first(sections.size() - 2), options_for(GetParam()));
    ASSERT_TRUE(model.ok());
    const Vec3 probe = kMineBody.centre + Vec3(40, 10, 3);
    const double before = model->value(probe);
    const size_t constraints = model->stats().constraints;

    const Status status = model->add_polylines(all.last(2), [](double) { return false; });
    EXPECT_EQ(status.code(), Errc::cancelled);
    EXPECT_EQ(model->value(probe), before);
    EXPECT_EQ(model->stats().constraints, constraints);
    EXPECT_EQ(model->polylines().size(), sections.size() - 2);

    // ...and still updates afterwards.
    ASSERT_TRUE(model->add_polylines(all.last(2)).ok());
    EXPECT_LT(relative_difference(*model, rebuild(*model, GetParam())), 1e-6);
}

std::string solver_name(const ::testing::TestParamInfo<RbfSolver>& param)
{
    return param.param == RbfSolver::dense ? "dense" : "partition";
}

INSTANTIATE_TEST_SUITE_P(Solvers, RbfUpdates, ::testing::Values(RbfSolver::dense, RbfSolver::partition_of_unity),
                         solver_name);

TEST(RbfUpdates, GrowingPastTheDenseSizeSwitchesToThePartition)
{
    const auto sections = testing::mine_sections(kMineBody, 12, 15, 160);
    const std::span<const OrientedPolyline> all(sections);
    ModelOptions options = options_for(RbfSolver::automatic);
    auto small = RbfModel::build(all.first(3), options);
    ASSERT_TRUE(small.ok());
    options.solve.automatic_dense_max = small->stats().constraints + 10;
    auto model = RbfModel::build(all.first(3), options);
    ASSERT_TRUE(model.ok());
    EXPECT_EQ(model->stats().solver, RbfSolver::dense);
    ASSERT_TRUE(model->add_polylines(all.subspan(3)).ok());
    EXPECT_EQ(model->stats().solver, RbfSolver::partition_of_unity);

    options.frame = model->frame();
    auto fresh = RbfModel::build(model->polylines(), options);
    ASSERT_TRUE(fresh.ok());
    EXPECT_LT(relative_difference(*model, *fresh), 1e-6);
}

// Without kept factors (a budget of 0) the changed cells are solved afresh: still an update, and
// still the rebuild.
TEST(RbfUpdates, WithoutKeptFactorsUpdatesStillEqualARebuild)
{
    const auto sections = testing::mine_sections(kMineBody, 12, 15, 160);
    const std::span<const OrientedPolyline> all(sections);
    ModelOptions options = options_for(RbfSolver::partition_of_unity);
    options.solve.partition.factor_budget = 0;
    auto model = RbfModel::build(all.first(sections.size() - 1), options);
    ASSERT_TRUE(model.ok()) << model.status().to_string();
    EXPECT_EQ(model->stats().factor_bytes, 0u);
    ASSERT_TRUE(model->add_polylines(all.last(1)).ok());
    const UpdateStats& update = model->stats().last_update;
    EXPECT_TRUE(update.incremental);
    EXPECT_GT(update.cells_solved, 0u);
    EXPECT_EQ(update.cells_bordered, 0u);

    options.frame = model->frame();
    auto fresh = RbfModel::build(model->polylines(), options);
    ASSERT_TRUE(fresh.ok());
    EXPECT_LT(relative_difference(*model, *fresh), 1e-6);
}

TEST(RbfUpdates, InvalidUpdatesAreRefused)
{
    const auto sections = testing::mine_sections(kMineBody, 12, 15, 160);
    auto model = RbfModel::build(sections, options_for(RbfSolver::dense));
    ASSERT_TRUE(model.ok());
    EXPECT_EQ(model->add_polylines(std::span(sections).first(1)).code(), Errc::invalid_argument);
    EXPECT_EQ(model->set_normals(9999, sections[0].normals).code(), Errc::not_found);
    const std::vector<Vec3> one_short(sections[1].normals.begin(), sections[1].normals.end() - 1);
    EXPECT_EQ(model->set_normals(sections[1].line.id, one_short).code(), Errc::invalid_argument);
    EXPECT_EQ(model->remove_polyline(9999).code(), Errc::not_found);
    std::vector<Vec3> zero(sections[2].normals.size(), Vec3::Zero());
    EXPECT_EQ(model->set_normals(sections[2].line.id, zero).code(), Errc::invalid_argument);
    EXPECT_EQ(model->polylines().size(), sections.size());
}

}  // namespace
}  // namespace contour
