#include "dense_rbf.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <random>

namespace contour::model_detail {
namespace {

std::vector<Vec3> random_points(size_t n, unsigned seed, const Vec3& scale = Vec3::Ones())
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Vec3> points(n);
    for (auto& p : points) p = Vec3(u(rng), u(rng), u(rng)).cwiseProduct(scale);
    return points;
}

std::vector<double> smooth_values(const std::vector<Vec3>& points)
{
    std::vector<double> values;
    for (const Vec3& p : points) values.push_back(std::sin(3 * p.x()) * std::cos(2 * p.y()) + p.z() * p.z());
    return values;
}

// The textbook solve: PartialPivLU of the whole saddle-point system [A P; P^T 0].
RbfTerms reference_solve(const std::vector<Vec3>& points, const std::vector<double>& values, RbfKernel kernel)
{
    const auto n = static_cast<Eigen::Index>(points.size());
    Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 4, n + 4);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 4);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Vec3& p = points[static_cast<size_t>(i)];
        for (Eigen::Index j = 0; j < n; ++j)
            system(i, j) = kernel_of_squared(kernel, (p - points[static_cast<size_t>(j)]).squaredNorm());
        const Eigen::Vector4d row(1, p.x(), p.y(), p.z());
        system.block(i, n, 1, 4) = row.transpose();
        system.block(n, i, 4, 1) = row;
        rhs[i] = values[static_cast<size_t>(i)];
    }
    const Eigen::VectorXd solution = system.partialPivLu().solve(rhs);
    RbfTerms terms;
    terms.kernel = kernel;
    for (Eigen::Index i = 0; i < n; ++i) terms.push(points[static_cast<size_t>(i)], solution[i]);
    terms.poly = solution.tail<4>();
    return terms;
}

double max_difference(const RbfTerms& a, const RbfTerms& b, const std::vector<Vec3>& at)
{
    double worst = 0;
    for (const Vec3& p : at) worst = std::max(worst, std::abs(evaluate_terms(a, p) - evaluate_terms(b, p)));
    return worst;
}

DenseRbf::Options options_for(RbfKernel kernel)
{
    DenseRbf::Options options;
    options.kernel = kernel;
    return options;
}

class DenseRbfKernels : public ::testing::TestWithParam<RbfKernel> {};

TEST_P(DenseRbfKernels, MatchesTheFullSaddlePointSolveAndInterpolates)
{
    const auto points = random_points(300, 1);
    const auto values = smooth_values(points);
    auto rbf = DenseRbf::fit(points, values, {}, options_for(GetParam()));
    ASSERT_TRUE(rbf.ok()) << rbf.status().to_string();
    for (size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(evaluate_terms(rbf->terms(), points[i]), values[i], 1e-9);
    const auto probes = random_points(200, 2);
    EXPECT_LT(max_difference(rbf->terms(), reference_solve(points, values, GetParam()), probes), 1e-8);
    EXPECT_GT(rbf->rcond(), 0);
}

TEST_P(DenseRbfKernels, ReproducesLinearFunctionsExactly)
{
    const auto points = random_points(120, 3);
    std::vector<double> values;
    for (const Vec3& p : points) values.push_back(1 + 2 * p.x() - p.y() + 0.5 * p.z());
    auto rbf = DenseRbf::fit(points, values, {}, options_for(GetParam()));
    ASSERT_TRUE(rbf.ok());
    for (const Vec3& p : random_points(50, 4, Vec3::Constant(3)))
        EXPECT_NEAR(evaluate_terms(rbf->terms(), p), 1 + 2 * p.x() - p.y() + 0.5 * p.z(), 1e-9);
}

TEST_P(DenseRbfKernels, AppendingEqualsFittingEverything)
{
    const auto points = random_points(400, 5);
    const auto values = smooth_values(points);
    const std::span<const Vec3> p(points);
    const std::span<const double> v(values);
    auto grown = DenseRbf::fit(p.first(250), v.first(250), {}, options_for(GetParam()));
    ASSERT_TRUE(grown.ok());
    ASSERT_TRUE(grown->append(p.subspan(250, 1), v.subspan(250, 1), options_for(GetParam())).ok());
    ASSERT_TRUE(grown->append(p.subspan(251), v.subspan(251), options_for(GetParam())).ok());
    auto whole = DenseRbf::fit(points, values, {}, options_for(GetParam()));
    ASSERT_TRUE(whole.ok());
    EXPECT_EQ(grown->size(), 400u);
    EXPECT_LT(max_difference(grown->terms(), whole->terms(), random_points(200, 6)), 1e-8);
    // The same matrix up to the order of its rows: the same condition estimate, within the estimator's slack.
    EXPECT_NEAR(std::log10(grown->rcond()), std::log10(whole->rcond()), 0.5);
}

TEST_P(DenseRbfKernels, TakingTheTermsLeavesAFactorThatStillUpdates)
{
    const auto points = random_points(300, 9);
    const auto values = smooth_values(points);
    const std::span<const Vec3> p(points);
    const std::span<const double> v(values);
    auto rbf = DenseRbf::fit(p.first(250), v.first(250), {}, options_for(GetParam()));
    ASSERT_TRUE(rbf.ok());
    const RbfTerms copy = rbf->terms();
    const size_t bytes = rbf->memory_bytes();
    EXPECT_LE(bytes, DenseRbf::memory_bytes_of_fit(250));
    const RbfTerms taken = rbf->take_terms();
    EXPECT_EQ(taken.w, copy.w);
    EXPECT_EQ(taken.cx, copy.cx);
    EXPECT_EQ(rbf->terms().size(), 0u);
    EXPECT_EQ(rbf->memory_bytes(), bytes - 4 * sizeof(double) * copy.size());
    // The factor without its terms borders as before: the same interpolant as a fit of everything.
    auto grown = rbf->updated({}, p.subspan(250), v.subspan(250), options_for(GetParam()));
    ASSERT_TRUE(grown.ok()) << grown.status().to_string();
    auto whole = DenseRbf::fit(points, values, {}, options_for(GetParam()));
    ASSERT_TRUE(whole.ok());
    EXPECT_LT(max_difference(grown->terms(), whole->terms(), random_points(200, 10)), 1e-8);
}

TEST_P(DenseRbfKernels, RemovingEqualsFittingTheRest)
{
    const auto points = random_points(300, 7);
    const auto values = smooth_values(points);
    auto rbf = DenseRbf::fit(points, values, {}, options_for(GetParam()));
    ASSERT_TRUE(rbf.ok());
    std::vector<size_t> removed;
    for (size_t i = 3; i < 300; i += 17)
        if (!rbf->is_anchor(i)) removed.push_back(i);
    ASSERT_TRUE(rbf->remove(removed, options_for(GetParam())).ok());
    std::vector<Vec3> rest_points;
    std::vector<double> rest_values;
    for (size_t i = 0; i < points.size(); ++i)
        if (std::find(removed.begin(), removed.end(), i) == removed.end())
            rest_points.push_back(points[i]), rest_values.push_back(values[i]);
    EXPECT_EQ(rbf->size(), rest_points.size());
    auto rest = DenseRbf::fit(rest_points, rest_values, {}, options_for(GetParam()));
    ASSERT_TRUE(rest.ok());
    EXPECT_LT(max_difference(rbf->terms(), rest->terms(), random_points(200, 8)), 1e-8);
    EXPECT_NEAR(std::log10(rbf->rcond()), std::log10(rest->rcond()), 0.5);
}

// Every 9th non-anchor point moved by up to `by` (and its value changed a little), as re-estimated
// normals move off-surface constraints.
struct Moves {
    std::vector<size_t> indices;
    std::vector<Vec3> points;
    std::vector<double> values;
};
Moves moves_of(const DenseRbf& rbf, const std::vector<Vec3>& points, const std::vector<double>& values, double by)
{
    Moves moves;
    const auto shifts = random_points(points.size(), 12);
    for (size_t i = 2; i < points.size(); i += 9) {
        if (rbf.is_anchor(i)) continue;
        moves.indices.push_back(i);
        moves.points.push_back(points[i] + by * shifts[i]);
        moves.values.push_back(values[i] * (1 + by));
    }
    return moves;
}

TEST_P(DenseRbfKernels, MovingPointsEqualsFittingTheMovedPoints)
{
    const auto points = random_points(300, 9);
    const auto values = smooth_values(points);
    auto rbf = DenseRbf::fit(points, values, {}, options_for(GetParam()));
    ASSERT_TRUE(rbf.ok());
    const Moves moves = moves_of(*rbf, points, values, 0.02);
    ASSERT_GT(moves.indices.size(), 20u);
    DenseRbf::MovedOptions options;
    options.max_iterations = 100;
    options.tolerance = 1e-10;
    auto moved = rbf->solve_moved(moves.indices, moves.points, moves.values, options);
    ASSERT_TRUE(moved.ok()) << moved.status().to_string();
    EXPECT_GT(moved->iterations, 0u);
    EXPECT_LT(moved->iterations, 2 * moves.indices.size());

    std::vector<Vec3> moved_points = points;
    std::vector<double> moved_values = values;
    for (size_t q = 0; q < moves.indices.size(); ++q)
        moved_points[moves.indices[q]] = moves.points[q], moved_values[moves.indices[q]] = moves.values[q];
    auto refit = DenseRbf::fit(moved_points, moved_values, {}, options_for(GetParam()));
    ASSERT_TRUE(refit.ok());
    const auto probes = random_points(200, 10);
    EXPECT_LT(max_difference(moved->terms, refit->terms(), probes), 1e-8);
    // The moves matter: the unmoved interpolant is far from both.
    EXPECT_GT(max_difference(rbf->terms(), refit->terms(), probes), 1e-4);
    // Interpolates the moved points.
    for (size_t q = 0; q < moves.indices.size(); ++q)
        EXPECT_NEAR(evaluate_terms(moved->terms, moves.points[q]), moves.values[q], 1e-8);
}

TEST(DenseRbf, AMovedSolveThatDoesNotConvergeSaysSo)
{
    const auto points = random_points(200, 11);
    const auto values = smooth_values(points);
    auto rbf = DenseRbf::fit(points, values, {}, options_for(RbfKernel::cubic));
    ASSERT_TRUE(rbf.ok());
    const Moves moves = moves_of(*rbf, points, values, 0.05);
    DenseRbf::MovedOptions options;
    options.max_iterations = 1;
    options.tolerance = 1e-12;
    EXPECT_EQ(rbf->solve_moved(moves.indices, moves.points, moves.values, options).status().code(), Errc::numerical);
    // Nothing moved: the factor's own solve, no iteration needed.
    options.tolerance = 1e-10;
    auto same = rbf->solve_moved({}, {}, {}, options);
    ASSERT_TRUE(same.ok()) << same.status().to_string();
    EXPECT_EQ(same->iterations, 0u);
    EXPECT_LT(max_difference(same->terms, rbf->terms(), random_points(100, 12)), 1e-10);
    // An anchor carries the projection: moving it needs a refit.
    size_t anchor = 0;
    while (!rbf->is_anchor(anchor)) ++anchor;
    const std::vector<size_t> at{anchor};
    const std::vector<Vec3> to{points[anchor] + Vec3(0.01, 0, 0)};
    const std::vector<double> value{values[anchor]};
    EXPECT_EQ(rbf->solve_moved(at, to, value, options).status().code(), Errc::unsupported);
}

std::string kernel_name(const ::testing::TestParamInfo<RbfKernel>& param)
{
    return param.param == RbfKernel::cubic ? "cubic" : "linear";
}

INSTANTIATE_TEST_SUITE_P(Kernels, DenseRbfKernels, ::testing::Values(RbfKernel::cubic, RbfKernel::linear), kernel_name);

TEST(DenseRbf, RemovingAnAnchorAsksForARefit)
{
    const auto points = random_points(50, 9);
    auto rbf = DenseRbf::fit(points, smooth_values(points), {}, {});
    ASSERT_TRUE(rbf.ok());
    size_t anchor = 0;
    while (!rbf->is_anchor(anchor)) ++anchor;
    const std::vector<size_t> removed = {anchor};
    EXPECT_EQ(rbf->remove(removed, {}).code(), Errc::unsupported);
}

TEST(DenseRbf, PrefersAnchorCandidatesThatSpanTheData)
{
    const auto points = random_points(80, 10);
    std::vector<uint8_t> candidates(80, 0);
    for (size_t i = 40; i < 80; ++i) candidates[i] = 1;
    auto rbf = DenseRbf::fit(points, smooth_values(points), candidates, {});
    ASSERT_TRUE(rbf.ok());
    for (size_t i = 0; i < 40; ++i) EXPECT_FALSE(rbf->is_anchor(i));
}

// Two points equally far from the line of the first two anchors, up to a rounding-sized 1e-12:
// whichever is the farther, the first of them is the anchor, so that machines that round differently
// (arm64 fuses multiply-adds) choose the same anchors and border the same factors on an update.
TEST(DenseRbf, AnchorsDoNotHingeOnRoundingSizedDifferences)
{
    std::vector<Vec3> base = {Vec3(5, 0, 0), Vec3(-5, 0, 0), Vec3(0, 3, 0), Vec3(0, -3, 0), Vec3(0, 0, 2)};
    for (const Vec3& p : random_points(40, 11, Vec3::Constant(0.5))) base.push_back(p);
    for (size_t farther : {2, 3}) {
        std::vector<Vec3> points = base;
        points[farther] *= 1 + 1e-12;
        auto rbf = DenseRbf::fit(points, smooth_values(points), {}, {});
        ASSERT_TRUE(rbf.ok()) << rbf.status().to_string();
        EXPECT_TRUE(rbf->is_anchor(2)) << "point " << farther << " farther";
        EXPECT_FALSE(rbf->is_anchor(3)) << "point " << farther << " farther";
        for (size_t i : {0, 1, 4}) EXPECT_TRUE(rbf->is_anchor(i)) << i;
    }
}

TEST(DenseRbf, CoplanarOrCollinearPointsAreRefused)
{
    auto flat = random_points(100, 11, Vec3(1, 1, 0));
    auto rbf = DenseRbf::fit(flat, smooth_values(flat), {}, {});
    ASSERT_FALSE(rbf.ok());
    EXPECT_EQ(rbf.status().code(), Errc::numerical);
    EXPECT_NE(rbf.status().message().find("one plane"), std::string::npos);

    auto line = random_points(100, 12, Vec3(1, 0, 0));
    rbf = DenseRbf::fit(line, smooth_values(line), {}, {});
    ASSERT_FALSE(rbf.ok());
    EXPECT_EQ(rbf.status().code(), Errc::numerical);
}

TEST(DenseRbf, DuplicateOrNearlyDuplicatePointsAreRefused)
{
    for (const double gap : {0.0, 1e-12}) {
        auto points = random_points(100, 13);
        points.push_back(points[17] + Vec3(gap, 0, 0));
        auto values = smooth_values(points);
        values.back() += 1;  // conflicting values: no interpolant exists
        auto rbf = DenseRbf::fit(points, values, {}, {});
        ASSERT_FALSE(rbf.ok()) << "gap " << gap;
        EXPECT_EQ(rbf.status().code(), Errc::numerical) << rbf.status().to_string();
    }
}

TEST(DenseRbf, RefusesMorePointsThanItsLimit)
{
    const auto points = random_points(60, 14);
    DenseRbf::Options options;
    options.max_points = 50;
    auto rbf = DenseRbf::fit(points, smooth_values(points), {}, options);
    EXPECT_EQ(rbf.status().code(), Errc::out_of_memory);

    options.max_points = 60;
    const std::span<const Vec3> p(points);
    const auto values = smooth_values(points);
    rbf = DenseRbf::fit(p.first(59), std::span(values).first(59), {}, options);
    ASSERT_TRUE(rbf.ok());
    const std::vector<Vec3> two = {Vec3(0.5, 0.5, 0.5), Vec3(-0.5, 0.5, 0.5)};
    const std::vector<double> twov = {0, 0};
    EXPECT_EQ(rbf->append(two, twov, options).code(), Errc::out_of_memory);
    EXPECT_EQ(rbf->size(), 59u);
}

TEST(DenseRbf, ProgressIsReportedAndCanCancel)
{
    const auto points = random_points(700, 15);
    const auto values = smooth_values(points);
    std::vector<double> fractions;
    const ProgressFn record = [&](double f) {
        fractions.push_back(f);
        return true;
    };
    DenseRbf::Options options;
    options.progress = &record;
    ASSERT_TRUE(DenseRbf::fit(points, values, {}, options).ok());
    ASSERT_GE(fractions.size(), 3u);
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);

    const ProgressFn stop = [](double f) { return f < 0.3; };
    options.progress = &stop;
    auto cancelled = DenseRbf::fit(points, values, {}, options);
    EXPECT_EQ(cancelled.status().code(), Errc::cancelled);

    // A cancelled append leaves the interpolant as it was.
    const std::span<const Vec3> p(points);
    const std::span<const double> v(values);
    auto rbf = DenseRbf::fit(p.first(300), v.first(300), {}, {});
    ASSERT_TRUE(rbf.ok());
    const double before = evaluate_terms(rbf->terms(), Vec3(0.1, 0.2, 0.3));
    const ProgressFn never = [](double) { return false; };
    options.progress = &never;
    EXPECT_EQ(rbf->append(p.subspan(300), v.subspan(300), options).code(), Errc::cancelled);
    EXPECT_EQ(rbf->size(), 300u);
    EXPECT_EQ(evaluate_terms(rbf->terms(), Vec3(0.1, 0.2, 0.3)), before);
    ASSERT_TRUE(rbf->append(p.subspan(300), v.subspan(300), {}).ok());
    EXPECT_EQ(rbf->size(), 700u);
}

}  // namespace
}  // namespace contour::model_detail

namespace contour::model_detail {
namespace {

TEST(RbfTerms, BatchedEvaluationMatchesPointwise)
{
    const auto points = random_points(37, 16);
    for (const RbfKernel kernel : {RbfKernel::cubic, RbfKernel::linear}) {
        auto rbf = DenseRbf::fit(points, smooth_values(points), {}, options_for(kernel));
        ASSERT_TRUE(rbf.ok());
        const auto probes = random_points(29, 17);  // not a multiple of the block size
        std::vector<double> x, y, z, out(probes.size());
        for (const Vec3& p : probes) x.push_back(p.x()), y.push_back(p.y()), z.push_back(p.z());
        evaluate_terms(rbf->terms(), x.data(), y.data(), z.data(), probes.size(), out.data());
        for (size_t i = 0; i < probes.size(); ++i)
            EXPECT_NEAR(out[i], evaluate_terms(rbf->terms(), probes[i]), 1e-12 * (1 + std::abs(out[i])));
    }
}

}  // namespace
}  // namespace contour::model_detail
