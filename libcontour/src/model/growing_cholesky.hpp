// A Cholesky factor B = L L^T that grows by bordering and shrinks by
// deleting rows, without refactoring: appending k rows to an n x n factor
// costs O(n^2 k), deleting k rows O(k n^2) instead of O(n^3) for a fresh one.
// The dense RBF solver keeps its projected kernel matrix this way.
#pragma once

#include "contour/status.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <span>

namespace contour::model_detail {

class GrowingCholesky {
public:
    size_t size() const { return n_; }
    size_t capacity() const { return static_cast<size_t>(storage_.rows()); }
    void reserve(size_t capacity);
    // A copy with room for `capacity` rows (at least size()): one pass over the factor, where a copy
    // followed by reserve() would make two.
    GrowingCholesky copy_with_capacity(size_t capacity) const;

    // Borders the factor with k new rows and columns. `column_block` ((n + k) x k) holds the new
    // columns of B: rows [0, n) against the existing rows, rows [n, n + k) the new diagonal block
    // (lower part read). It is overwritten. Errc::numerical if the bordered B is not positive
    // definite to working precision; the factor is then unchanged.
    Status append(Eigen::MatrixXd& column_block);

    // Forgets trailing rows: the leading part of a Cholesky factor does not depend on them.
    void truncate(size_t n);

    // Deletes rows and columns (ascending, unique indices) by rank-one updates of the trailing factor.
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
    auto factor() const { return storage_.topLeftCorner(static_cast<Eigen::Index>(n_), static_cast<Eigen::Index>(n_)); }

    Eigen::MatrixXd storage_;  // L in the lower triangle of the leading n x n block
    size_t n_ = 0;
};

}  // namespace contour::model_detail
