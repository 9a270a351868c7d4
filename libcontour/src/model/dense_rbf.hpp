// The exact RBF interpolant with a linear polynomial, solved densely and
// kept up to date as constraints are appended or removed.
//
// The saddle-point system [A P; P^T 0] is indefinite (Eigen's LDLT fails on
// it). We project the polynomial out with a null-space basis built from four
// anchor points: every other point j contributes the column e_j - sum_a
// lambda_a(x_j) e_a, lambda being its barycentric coordinates in the anchor
// tetrahedron. B = Z^T A Z is then definite (phi = r^3: positive; phi = r:
// negative, we factor -B), and because a point's column involves only itself
// and the anchors, appending a point borders B and its Cholesky factor.
#pragma once

#include "contour/model/rbf_options.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"
#include "growing_cholesky.hpp"
#include "rbf_terms.hpp"

#include <array>
#include <span>
#include <vector>

namespace contour::model_detail {

class DenseRbf {
public:
    struct Options {
        RbfKernel kernel = RbfKernel::cubic;
        size_t max_points = 4000;
        double min_rcond = 1e-14;
        const ProgressFn* progress = nullptr;
    };

    // Interpolates values at points (local coordinates, ideally centred and of size ~1). Anchors are
    // chosen among the points flagged in `anchor_candidates` when they span 3D (all points if empty).
    static Result<DenseRbf> fit(std::span<const Vec3> points, std::span<const double> values,
                                std::span<const uint8_t> anchor_candidates, const Options& options);

    // Appends points after the existing ones. On failure the interpolant is unchanged.
    Status append(std::span<const Vec3> points, std::span<const double> values, const Options& options);

    // Removes the points at ascending unique indices. Errc::unsupported if one is an anchor (refit
    // instead). On any failure the object is left unusable: callers work on a copy.
    Status remove(std::span<const size_t> indices, const Options& options);

    // A copy with the points at `removed` (ascending unique indices, no anchor) deleted and `points`
    // appended, *this unchanged: rank updates (on a copy of the factor) and bordering (in new panels,
    // the kept ones shared), O(n^2 (r + k)) instead of a refit's O(n^3).
    Result<DenseRbf> updated(std::span<const size_t> removed, std::span<const Vec3> points,
                             std::span<const double> values, const Options& options) const;

    // The interpolant of these points with those at `moved` (ascending unique indices, no anchor) at
    // new positions and values, without a new factor: conjugate gradients on the changed system,
    // preconditioned by this factor (dense_rbf_moved.cpp). A small move changes few eigenvalues of
    // B^{-1} B' much, so a few iterations reach what a refit would give; *this is unchanged.
    struct MovedSolve {
        RbfTerms terms;
        size_t iterations = 0;
    };
    struct MovedOptions {
        size_t max_iterations = 0;
        double tolerance = 0;  // on the largest residual, relative to the largest |value|
    };
    // Errc::numerical when the residual does not reach the tolerance within max_iterations.
    Result<MovedSolve> solve_moved(std::span<const size_t> moved, std::span<const Vec3> points,
                                   std::span<const double> values, const MovedOptions& options) const;

    size_t size() const { return points_.size(); }
    // The factor's rows (points but the anchors).
    size_t rows() const { return fx_.size(); }
    bool is_anchor(size_t index) const;
    const RbfTerms& terms() const { return terms_; }
    // The terms, leaving none: for a holder that keeps them apart from the factor. Updates of the
    // factor make their own.
    RbfTerms take_terms();
    double rcond() const { return rcond_; }
    // Heap bytes held (the factor's panels dominate: about 4 n^2), and what fit() of `points` points holds.
    size_t memory_bytes() const;
    static size_t memory_bytes_of_fit(size_t points);

private:
    static constexpr size_t kColumnBlock = 192;

    // Deletes the points at ascending unique indices (none an anchor) from the factor and the arrays;
    // the column sums lose the deleted rows' entries.
    void erase_points(std::span<const size_t> indices);
    void add_factor_points(std::span<const Vec3> points, std::span<const double> values);
    // B for factor rows [0, rows) and factor columns [first, first + count) into out (rows x count).
    void kernel_block(size_t rows, size_t first, size_t count, Eigen::MatrixXd& out) const;
    // Borders the factor with rows [first, end) of B in blocks of `block` columns.
    Status factor_from(size_t first, size_t block, const Options& options);
    Status finish(const Options& options);

    RbfKernel kernel_ = RbfKernel::cubic;
    double sign_ = 1;  // the kernel's sign that makes B positive definite

    std::vector<Vec3> points_;
    std::vector<double> values_;
    std::array<size_t, 4> anchors_{};    // indices into points_
    std::vector<int64_t> factor_index_;  // points_ index -> row of B, -1 for anchors
    Eigen::Matrix4d barycentric_;        // lambda(x) = barycentric_ * [1; x]
    Eigen::Matrix4d anchor_kernel_;      // sign * phi between anchors
    Eigen::Vector4d anchor_values_;

    // Per row of B: coordinates, value, barycentric coordinates and sign * phi to the anchors.
    std::vector<double> fx_, fy_, fz_, fvalue_;
    Eigen::Matrix<double, Eigen::Dynamic, 4> lambda_, to_anchors_;

    std::vector<double> column_sums_;  // sum_i |B_ij|: ||B||_1 for the condition estimate
    GrowingCholesky cholesky_;
    RbfTerms terms_;
    double rcond_ = 1;
    size_t rcond_column_ = SIZE_MAX;  // the factor row the condition estimate ended at: the next starts there
};

}  // namespace contour::model_detail
