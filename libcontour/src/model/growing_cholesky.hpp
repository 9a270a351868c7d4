// A Cholesky factor B = L L^T that grows by bordering and shrinks by
// deleting rows, without refactoring: appending k rows to an n x n factor
// costs O(n^2 k), deleting k rows O(k n^2) instead of O(n^3) for a fresh one.
// The dense RBF solver keeps its projected kernel matrix this way.
//
// L is held as row panels, each the rows one append added: rows [first,
// first + k) of L, columns [0, first + k). A panel never changes once written
// (the leading part of a Cholesky factor does not depend on the rows after
// it), so copies of a factor share their panels, and bordering a copy writes
// only its new rows: an update of a partition cell costs its n k new entries,
// not a copy of the n^2 / 2 it keeps. The panels also hold only the lower
// triangle, half the square a dense matrix would take.
#pragma once

#include "contour/status.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace contour::model_detail {

class GrowingCholesky {
public:
    size_t size() const { return n_; }
    // Heap bytes of the panels (shared ones counted in full), and what a factor of `rows` rows
    // appended `block` at a time holds.
    size_t memory_bytes() const;
    static size_t memory_bytes_of(size_t rows, size_t block);

    // Borders the factor with k new rows and columns. `column_block` ((n + k) x k) holds the new
    // columns of B: rows [0, n) against the existing rows, rows [n, n + k) the new diagonal block
    // (lower part read). It is overwritten. Errc::numerical if the bordered B is not positive
    // definite to working precision; the factor is then unchanged.
    Status append(Eigen::MatrixXd& column_block);

    // Forgets trailing rows: the leading part of a Cholesky factor does not depend on them.
    void truncate(size_t n);

    // Deletes rows and columns (ascending, unique indices) by rank-one updates of the trailing factor.
    // The rotations change rows in place: the factor is first copied out of its shared panels.
    void remove(std::span<const size_t> indices);

    // out := B x.
    void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& out) const;

    // b := B^{-1} b, and its halves: b := L^{-1} b, b := L^{-T} b.
    void solve_in_place(Eigen::VectorXd& b) const;
    void solve_lower_in_place(Eigen::VectorXd& b) const;
    void solve_upper_in_place(Eigen::VectorXd& b) const;

    // Estimate of ||B^{-1}||_1 (Hager-Higham): a few solves instead of an inverse. The search starts
    // at column `start` where that is below size(), else at the average of all columns; `end`, if
    // set, receives the column it ended at. A factor bordered since its last estimate starts where
    // that one ended: the new rows seldom move it, and the search then stops after one step.
    double inverse_norm1_estimate(size_t start = SIZE_MAX, size_t* end = nullptr) const;

    // The smallest and largest diagonal entries of L (their squared ratio bounds the condition number).
    double min_pivot() const;
    double max_pivot() const;

private:
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    struct Panel {
        size_t first = 0;  // its first row of L
        RowMajor rows;     // k x (first + k): L[first, first + k) x [0, first + k), lower triangle at the right
        Eigen::Index size() const { return rows.rows(); }
        auto left() const { return rows.leftCols(static_cast<Eigen::Index>(first)); }
        auto diagonal_block() const { return rows.rightCols(rows.rows()); }
    };

    // X := L^{-1} X for the X rows at or after `from` (those above are zero: L^{-1} keeps them so).
    template <class Block>
    void forward_solve(Block&& x, size_t from = 0) const;
    // The whole factor as one dense lower triangle (n x n), and back into panels of `block` rows.
    Eigen::MatrixXd dense() const;
    void assign_dense(const Eigen::Ref<const Eigen::MatrixXd>& lower, size_t block);

    std::vector<std::shared_ptr<const Panel>> panels_;
    size_t n_ = 0;
};

}  // namespace contour::model_detail
