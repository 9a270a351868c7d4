#include "growing_cholesky.hpp"

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <random>

namespace contour::model_detail {
namespace {

Eigen::MatrixXd random_spd(Eigen::Index n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    Eigen::MatrixXd a(n, n);
    for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = g(rng);
    return a * a.transpose() + static_cast<double>(n) * Eigen::MatrixXd::Identity(n, n);
}

// Appends columns [first, first + count) of b to the factor.
Status append_columns(GrowingCholesky& factor, const Eigen::MatrixXd& b, Eigen::Index first, Eigen::Index count)
{
    Eigen::MatrixXd block = b.block(0, first, first + count, count);
    return factor.append(block);
}

Eigen::VectorXd solve(const GrowingCholesky& factor, const Eigen::VectorXd& rhs)
{
    Eigen::VectorXd x = rhs;
    factor.solve_in_place(x);
    return x;
}

TEST(GrowingCholesky, BorderedBlocksSolveLikeAFullFactorisation)
{
    const Eigen::MatrixXd b = random_spd(230, 1);
    GrowingCholesky factor;
    for (Eigen::Index first = 0; first < b.rows();) {
        const Eigen::Index count = std::min<Eigen::Index>(first % 3 == 0 ? 64 : 1, b.rows() - first);
        ASSERT_TRUE(append_columns(factor, b, first, count).ok());
        first += count;
    }
    ASSERT_EQ(factor.size(), 230u);
    const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(230, -1, 2);
    const Eigen::VectorXd expected = b.llt().solve(rhs);
    EXPECT_LT((solve(factor, rhs) - expected).norm(), 1e-12 * expected.norm());
}

TEST(GrowingCholesky, RemovingRowsEqualsFactoringTheSubmatrix)
{
    const Eigen::MatrixXd b = random_spd(120, 2);
    GrowingCholesky factor;
    ASSERT_TRUE(append_columns(factor, b, 0, 120).ok());
    const std::vector<size_t> removed = {0, 7, 8, 50, 119};
    factor.remove(removed);
    ASSERT_EQ(factor.size(), 115u);

    std::vector<Eigen::Index> kept;
    for (Eigen::Index i = 0; i < 120; ++i)
        if (std::find(removed.begin(), removed.end(), static_cast<size_t>(i)) == removed.end()) kept.push_back(i);
    Eigen::MatrixXd sub(115, 115);
    for (Eigen::Index i = 0; i < 115; ++i)
        for (Eigen::Index j = 0; j < 115; ++j)
            sub(i, j) = b(kept[static_cast<size_t>(i)], kept[static_cast<size_t>(j)]);
    const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(115, 1, 3);
    const Eigen::VectorXd expected = sub.llt().solve(rhs);
    EXPECT_LT((solve(factor, rhs) - expected).norm(), 1e-12 * expected.norm());

    // The shrunk factor keeps growing correctly.
    Eigen::MatrixXd grown = Eigen::MatrixXd::Zero(116, 116);
    grown.topLeftCorner(115, 115) = sub;
    grown.col(115).head(115) = sub.col(3) * 0.5;
    grown.row(115).head(115) = sub.col(3).transpose() * 0.5;
    grown(115, 115) = 200;
    Eigen::MatrixXd border = grown.col(115);
    ASSERT_TRUE(factor.append(border).ok());
    const Eigen::VectorXd rhs2 = Eigen::VectorXd::LinSpaced(116, 1, 3);
    EXPECT_LT((solve(factor, rhs2) - grown.llt().solve(rhs2)).norm(), 1e-12 * rhs2.norm());
}

TEST(GrowingCholesky, IndefiniteBorderIsRefusedAndTheFactorKept)
{
    const Eigen::MatrixXd b = random_spd(40, 3);
    GrowingCholesky factor;
    ASSERT_TRUE(append_columns(factor, b, 0, 40).ok());
    // A new row equal to an existing one makes the bordered matrix singular.
    Eigen::MatrixXd border(41, 1);
    border.col(0).head(40) = b.col(5);
    border(40, 0) = b(5, 5);
    const Status status = factor.append(border);
    EXPECT_EQ(status.code(), Errc::numerical);
    EXPECT_EQ(factor.size(), 40u);
    const Eigen::VectorXd rhs = Eigen::VectorXd::Ones(40);
    EXPECT_LT((solve(factor, rhs) - b.llt().solve(rhs)).norm(), 1e-12);
}

TEST(GrowingCholesky, InverseNormEstimateIsCloseToTheTruth)
{
    for (unsigned seed = 4; seed < 8; ++seed) {
        Eigen::MatrixXd b = random_spd(60, seed);
        b.row(3) *= 1e-3;
        b.col(3) *= 1e-3;  // still symmetric positive definite, badly scaled
        GrowingCholesky factor;
        ASSERT_TRUE(append_columns(factor, b, 0, 60).ok());
        const double truth = b.inverse().cwiseAbs().colwise().sum().maxCoeff();
        const double estimate = factor.inverse_norm1_estimate();
        EXPECT_LE(estimate, truth * (1 + 1e-9));  // the estimator is a lower bound...
        EXPECT_GE(estimate, truth / 3);           // ...and a good one
    }
}

TEST(GrowingCholesky, InverseNormEstimateFromAnEarlierColumnFindsABorderedWeakness)
{
    for (unsigned seed = 4; seed < 8; ++seed) {
        // The leading 50 rows are badly scaled at row 3, the bordered ones far worse at row 55: a
        // search that starts where the leading part's estimate ended must move on to the new rows.
        Eigen::MatrixXd b = random_spd(60, seed);
        b.row(3) *= 1e-2;
        b.col(3) *= 1e-2;
        b.row(55) *= 1e-4;
        b.col(55) *= 1e-4;
        GrowingCholesky factor;
        ASSERT_TRUE(append_columns(factor, b, 0, 50).ok());
        size_t column = SIZE_MAX;
        factor.inverse_norm1_estimate(SIZE_MAX, &column);
        ASSERT_LT(column, 50u);
        ASSERT_TRUE(append_columns(factor, b, 50, 10).ok());
        const double truth = b.inverse().cwiseAbs().colwise().sum().maxCoeff();
        size_t end = SIZE_MAX;
        const double estimate = factor.inverse_norm1_estimate(column, &end);
        EXPECT_LE(estimate, truth * (1 + 1e-9));
        EXPECT_GE(estimate, truth / 3);
        EXPECT_EQ(end, 55u);
        // Started at its own end, the search stays there and gives the same estimate.
        EXPECT_EQ(factor.inverse_norm1_estimate(end), estimate);
    }
}

}  // namespace
}  // namespace contour::model_detail
