#include "growing_cholesky.hpp"
#include "eigen_index.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace contour::model_detail {
namespace {

using Index = Eigen::Index;

// A new row whose Schur complement keeps less than this fraction of its diagonal is (numerically)
// a combination of the rows before it: a duplicate constraint, not new information.
constexpr double kMinPivotRatio = 1e-13;

}  // namespace

void GrowingCholesky::reserve(size_t capacity)
{
    if (idx(capacity) <= storage_.rows()) return;
    Eigen::MatrixXd grown(idx(capacity), idx(capacity));
    grown.topLeftCorner(idx(n_), idx(n_)) = factor();
    storage_.swap(grown);
}

GrowingCholesky GrowingCholesky::copy_with_capacity(size_t capacity) const
{
    GrowingCholesky copy;
    copy.storage_.resize(idx(std::max(capacity, n_)), idx(std::max(capacity, n_)));
    // Only the lower triangle holds L: the strictly upper part is never read.
    for (Index j = 0; j < idx(n_); ++j)
        copy.storage_.col(j).segment(j, idx(n_) - j) = storage_.col(j).segment(j, idx(n_) - j);
    copy.n_ = n_;
    return copy;
}

Status GrowingCholesky::append(Eigen::MatrixXd& column_block)
{
    const Index n = idx(n_);
    const Index k = column_block.cols();
    if (k == 0) return Status::success();
    if (column_block.rows() != n + k) return Status::error(Errc::internal, "bordered block has the wrong height");
    if (n + k > storage_.rows()) reserve(std::max<size_t>(n_ + static_cast<size_t>(k), n_ + n_ / 2));

    auto border = column_block.topRows(n);     // becomes L^{-1} C, the new rows of L (transposed)
    auto corner = column_block.bottomRows(k);  // becomes the Schur complement D - X^T X
    const Eigen::VectorXd diagonal = corner.diagonal();
    if (n > 0) {
        factor().triangularView<Eigen::Lower>().solveInPlace(border);
        corner.selfadjointView<Eigen::Lower>().rankUpdate(border.transpose(), -1.0);
    }
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(corner);
    if (llt.info() != Eigen::Success ||
        (corner.diagonal().array().square() < kMinPivotRatio * diagonal.array().abs()).any())
        return Status::error(Errc::numerical, "kernel matrix is not positive definite at row " + std::to_string(n_) +
                                                  " (duplicate or conflicting constraints)");
    storage_.block(n, 0, k, n) = border.transpose();
    storage_.block(n, n, k, k).triangularView<Eigen::Lower>() = corner.triangularView<Eigen::Lower>();
    n_ += static_cast<size_t>(k);
    return Status::success();
}

void GrowingCholesky::truncate(size_t n)
{
    n_ = std::min(n, n_);
}

void GrowingCholesky::remove(std::span<const size_t> indices)
{
    if (indices.empty()) return;
    std::vector<uint8_t> removed(n_, 0);
    for (size_t i : indices) removed[i] = 1;
    std::vector<size_t> keep;
    keep.reserve(n_ - indices.size());
    for (size_t i = 0; i < n_; ++i)
        if (!removed[i]) keep.push_back(i);
    const Index m = idx(keep.size());

    // The removed columns, restricted to the kept rows: B' = L_kk L_kk^T + sum_r v_r v_r^T.
    Eigen::MatrixXd updates(m, idx(indices.size()));
    std::vector<Index> first_row(indices.size());
    for (size_t r = 0; r < indices.size(); ++r) {
        for (Index i = 0; i < m; ++i)
            updates(i, idx(r)) = keep[static_cast<size_t>(i)] > indices[r]
                                     ? storage_(idx(keep[static_cast<size_t>(i)]), idx(indices[r]))
                                     : 0.0;
        first_row[r] = std::lower_bound(keep.begin(), keep.end(), indices[r]) - keep.begin();
    }

    // Compact L_kk in place: keep is increasing, so every entry moves up and left, never over one not yet read.
    for (Index j = 0; j < m; ++j)
        for (Index i = j; i < m; ++i)
            storage_(i, j) = storage_(idx(keep[static_cast<size_t>(i)]), idx(keep[static_cast<size_t>(j)]));
    n_ = keep.size();

    // Rank-one updates (L L^T + v v^T) by Givens-like rotations, column by column for locality.
    const Index start = *std::min_element(first_row.begin(), first_row.end());
    for (Index k = start; k < m; ++k) {
        for (size_t r = 0; r < indices.size(); ++r) {
            if (k < first_row[r]) continue;
            const double lkk = storage_(k, k);
            const double vk = updates(k, idx(r));
            if (vk == 0) continue;
            const double rkk = std::hypot(lkk, vk);
            const double c = rkk / lkk, s = vk / lkk;
            storage_(k, k) = rkk;
            const Index below = m - k - 1;
            if (below == 0) continue;
            auto lcol = storage_.col(k).segment(k + 1, below);
            auto vcol = updates.col(idx(r)).segment(k + 1, below);
            lcol = (lcol + s * vcol) / c;
            vcol = c * vcol - s * lcol;
        }
    }
}

void GrowingCholesky::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& out) const
{
    const Eigen::VectorXd half = factor().transpose().triangularView<Eigen::Upper>() * x;
    out.noalias() = factor().triangularView<Eigen::Lower>() * half;
}

void GrowingCholesky::solve_in_place(Eigen::VectorXd& b) const
{
    solve_lower_in_place(b);
    solve_upper_in_place(b);
}

void GrowingCholesky::solve_lower_in_place(Eigen::VectorXd& b) const
{
    factor().triangularView<Eigen::Lower>().solveInPlace(b);
}

void GrowingCholesky::solve_upper_in_place(Eigen::VectorXd& b) const
{
    factor().transpose().triangularView<Eigen::Upper>().solveInPlace(b);
}

double GrowingCholesky::inverse_norm1_estimate(size_t start, size_t* end) const
{
    const Index n = idx(n_);
    if (n == 0) return 0;
    Index last = -1;  // x = e_last once the search is at a column
    Eigen::VectorXd x;
    if (start < n_) {
        last = idx(start);
        x = Eigen::VectorXd::Unit(n, last);
    } else {
        x = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
    }
    double estimate = 0;
    Index at = last;  // the column of the estimate (-1: the average)
    for (int iteration = 0; iteration < 5; ++iteration) {
        Eigen::VectorXd y = x;
        if (last < 0) {
            solve_in_place(y);
        } else {
            // L^{-1} e_j is zero above row j: the forward solve starts there.
            auto below = y.tail(n - last);
            factor().bottomRightCorner(n - last, n - last).triangularView<Eigen::Lower>().solveInPlace(below);
            solve_upper_in_place(y);
        }
        const double norm = y.lpNorm<1>();
        if (iteration > 0 && norm <= estimate) break;
        estimate = norm;
        at = last;
        Eigen::VectorXd z = y.unaryExpr([](double v) { return v >= 0 ? 1.0 : -1.0; });
        solve_in_place(z);  // B is symmetric: B^{-T} = B^{-1}
        Index j = 0;
        const double zmax = z.cwiseAbs().maxCoeff(&j);
        if (zmax <= z.dot(x) || j == last) {
            if (at < 0) at = j;  // the column the average leaned on most: where a later search starts
            break;
        }
        x.setZero();
        x[j] = 1;
        last = j;
    }
    if (end != nullptr) *end = at >= 0 ? static_cast<size_t>(at) : SIZE_MAX;
    return estimate;
}

double GrowingCholesky::min_pivot() const
{
    return n_ == 0 ? 0 : factor().diagonal().minCoeff();
}
double GrowingCholesky::max_pivot() const
{
    return n_ == 0 ? 0 : factor().diagonal().maxCoeff();
}

}  // namespace contour::model_detail
