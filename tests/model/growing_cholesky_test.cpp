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

TEST(GrowingCholesky, ACopyBorderedApartLeavesTheOriginalAsItWas)
{
    // Copies share their panels: bordering one must not disturb the other, whichever grows first.
    const Eigen::MatrixXd b = random_spd(150, 9);
    GrowingCholesky original;
    ASSERT_TRUE(append_columns(original, b, 0, 100).ok());
    const size_t bytes = original.memory_bytes();
    GrowingCholesky copy = original;
    ASSERT_TRUE(append_columns(copy, b, 100, 50).ok());
    EXPECT_EQ(original.size(), 100u);
    EXPECT_EQ(original.memory_bytes(), bytes);
    const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(100, -2, 1);
    EXPECT_LT((solve(original, rhs) - b.topLeftCorner(100, 100).llt().solve(rhs)).norm(), 1e-12 * rhs.norm());

    // The original grows another way; the copy still solves its own system.
    Eigen::MatrixXd other = b.topLeftCorner(101, 101);
    other.col(100).head(100) = b.col(120).head(100) * 0.3;
    other.row(100).head(100) = other.col(100).head(100).transpose();
    other(100, 100) = 500;
    Eigen::MatrixXd border = other.col(100);
    ASSERT_TRUE(original.append(border).ok());
    const Eigen::VectorXd rhs150 = Eigen::VectorXd::LinSpaced(150, 1, 2);
    EXPECT_LT((solve(copy, rhs150) - b.llt().solve(rhs150)).norm(), 1e-12 * rhs150.norm());
    const Eigen::VectorXd rhs101 = Eigen::VectorXd::LinSpaced(101, 1, 2);
    EXPECT_LT((solve(original, rhs101) - other.llt().solve(rhs101)).norm(), 1e-12 * rhs101.norm());

    // Deleting rows of the copy rewrites them, in a copy of its own.
    const std::vector<size_t> removed = {3, 140};
    copy.remove(removed);
    EXPECT_EQ(copy.size(), 148u);
    EXPECT_LT((solve(original, rhs101) - other.llt().solve(rhs101)).norm(), 1e-12 * rhs101.norm());
}

TEST(GrowingCholesky, ManyThinBordersSolveAndMultiplyLikeOneFactor)
{
    // Rows bordered one or two at a time are gathered into panels of a few dozen: the factor
    // stays exact, and holds the lower triangle and the panels' corners, not the square.
    const Eigen::MatrixXd b = random_spd(300, 10);
    GrowingCholesky factor;
    ASSERT_TRUE(append_columns(factor, b, 0, 192).ok());
    for (Eigen::Index first = 192; first < 300;) {
        const Eigen::Index count = std::min<Eigen::Index>(first % 2 == 0 ? 1 : 2, 300 - first);
        ASSERT_TRUE(append_columns(factor, b, first, count).ok());
        first += count;
    }
    ASSERT_EQ(factor.size(), 300u);
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(300, -1, 1);
    Eigen::VectorXd product;
    factor.multiply(x, product);
    EXPECT_LT((product - b * x).norm(), 1e-12 * (b * x).norm());
    EXPECT_LT((solve(factor, x) - b.llt().solve(x)).norm(), 1e-12 * b.llt().solve(x).norm());
    const Eigen::MatrixXd l = b.llt().matrixL();
    EXPECT_NEAR(factor.min_pivot(), l.diagonal().minCoeff(), 1e-12 * l.diagonal().maxCoeff());
    EXPECT_NEAR(factor.max_pivot(), l.diagonal().maxCoeff(), 1e-12 * l.diagonal().maxCoeff());
    EXPECT_LE(factor.memory_bytes(), GrowingCholesky::memory_bytes_of(300, 192));
    EXPECT_GE(factor.memory_bytes(), sizeof(double) * 300 * 301 / 2);
}

TEST(GrowingCholesky, TruncatingWithinAPanelKeepsItsLeadingRows)
{
    const Eigen::MatrixXd b = random_spd(90, 11);
    GrowingCholesky factor;
    ASSERT_TRUE(append_columns(factor, b, 0, 60).ok());
    ASSERT_TRUE(append_columns(factor, b, 60, 30).ok());
    GrowingCholesky shared = factor;
    factor.truncate(45);  // inside the first panel
    ASSERT_EQ(factor.size(), 45u);
    const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(45, 0, 1);
    EXPECT_LT((solve(factor, rhs) - b.topLeftCorner(45, 45).llt().solve(rhs)).norm(), 1e-12 * rhs.norm());
    // The copy that shared the panel still has all of it, and the shortened factor grows again.
    const Eigen::VectorXd rhs90 = Eigen::VectorXd::LinSpaced(90, 0, 1);
    EXPECT_LT((solve(shared, rhs90) - b.llt().solve(rhs90)).norm(), 1e-12 * rhs90.norm());
    ASSERT_TRUE(append_columns(factor, b, 45, 45).ok());
    EXPECT_LT((solve(factor, rhs90) - b.llt().solve(rhs90)).norm(), 1e-12 * rhs90.norm());
}

TEST(GrowingCholesky, MemoryOfAFitMatchesItsEstimate)
{
    const Eigen::MatrixXd b = random_spd(500, 12);
    GrowingCholesky factor;
    for (Eigen::Index first = 0; first < 500; first += 192)
        ASSERT_TRUE(append_columns(factor, b, first, std::min<Eigen::Index>(192, 500 - first)).ok());
    EXPECT_EQ(factor.memory_bytes(), GrowingCholesky::memory_bytes_of(500, 192));
    EXPECT_EQ(GrowingCholesky::memory_bytes_of(500, 192), sizeof(double) * (192 * 192 + 192 * 384 + 116 * 500));
}

}  // namespace
}  // namespace contour::model_detail
