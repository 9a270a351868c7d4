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
// Panels thinner than this are taken into the next append's panel.
constexpr size_t kThinPanel = 48;
// The panel height of a factor rebuilt after deleting rows: the dense solver's column block.
constexpr size_t kRemovedPanel = 192;

}  // namespace

size_t GrowingCholesky::memory_bytes() const
{
    size_t entries = 0;
    for (const auto& panel : panels_) entries += static_cast<size_t>(panel->rows.size());
    return entries * sizeof(double);
}

size_t GrowingCholesky::memory_bytes_of(size_t rows, size_t block)
{
    size_t entries = 0;
    for (size_t first = 0; first < rows; first += block) {
        const size_t k = std::min(block, rows - first);
        entries += k * (first + k);
    }
    return entries * sizeof(double);
}

template <class Block>
void GrowingCholesky::forward_solve(Block&& x, size_t from) const
{
    const auto start = idx(from);
    for (const auto& panel : panels_) {
        const Index first = idx(panel->first), k = panel->size();
        if (first + k <= start) continue;
        auto rows = x.middleRows(first, k);
        if (first > start) rows.noalias() -= panel->left().rightCols(first - start) * x.middleRows(start, first - start);
        panel->diagonal_block().template triangularView<Eigen::Lower>().solveInPlace(rows);
    }
}

Status GrowingCholesky::append(Eigen::MatrixXd& column_block)
{
    const Index n = idx(n_);
    const Index k = column_block.cols();
    if (k == 0) return Status::success();
    if (column_block.rows() != n + k) return Status::error(Errc::internal, "bordered block has the wrong height");

    auto border = column_block.topRows(n);     // becomes L^{-1} C, the new rows of L (transposed)
    auto corner = column_block.bottomRows(k);  // becomes the Schur complement D - X^T X
    const Eigen::VectorXd diagonal = corner.diagonal();
    if (n > 0) {
        forward_solve(border);
        corner.selfadjointView<Eigen::Lower>().rankUpdate(border.transpose(), -1.0);
    }
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(corner);
    if (llt.info() != Eigen::Success ||
        (corner.diagonal().array().square() < kMinPivotRatio * diagonal.array().abs()).any())
        return Status::error(Errc::numerical, "kernel matrix is not positive definite at row " + std::to_string(n_) +
                                                  " (duplicate or conflicting constraints)");

    // A few rows bordered at a time would leave many thin panels, each a short product in every
    // later solve: a thin last panel is taken into the new one (a copy of its few rows).
    const bool absorb = !panels_.empty() && panels_.back()->size() < idx(kThinPanel);
    const Panel* last = absorb ? panels_.back().get() : nullptr;
    auto panel = std::make_shared<Panel>();
    panel->first = absorb ? last->first : n_;
    const Index above = absorb ? last->size() : 0;
    panel->rows.resize(above + k, n + k);
    if (absorb) {
        panel->rows.topLeftCorner(above, n) = last->rows;
        panel->rows.topRightCorner(above, k).setZero();
    }
    panel->rows.bottomLeftCorner(k, n) = border.transpose();
    auto block = panel->rows.bottomRightCorner(k, k);
    block.triangularView<Eigen::Lower>() = corner.triangularView<Eigen::Lower>();
    block.triangularView<Eigen::StrictlyUpper>().setZero();
    if (absorb)
        panels_.back() = std::move(panel);
    else
        panels_.push_back(std::move(panel));
    n_ += static_cast<size_t>(k);
    return Status::success();
}

void GrowingCholesky::truncate(size_t n)
{
    if (n >= n_) return;
    while (!panels_.empty() && panels_.back()->first >= n) panels_.pop_back();
    if (!panels_.empty() && panels_.back()->first + static_cast<size_t>(panels_.back()->size()) > n) {
        // Its leading rows stay: a copy of them, as the panel itself may be shared.
        const Panel& last = *panels_.back();
        auto kept = std::make_shared<Panel>();
        kept->first = last.first;
        kept->rows = last.rows.topLeftCorner(idx(n - last.first), idx(n));
        panels_.back() = std::move(kept);
    }
    n_ = n;
}

Eigen::MatrixXd GrowingCholesky::dense() const
{
    Eigen::MatrixXd lower = Eigen::MatrixXd::Zero(idx(n_), idx(n_));
    for (const auto& panel : panels_)
        lower.block(idx(panel->first), 0, panel->size(), panel->rows.cols()) = panel->rows;
    return lower;
}

void GrowingCholesky::assign_dense(const Eigen::Ref<const Eigen::MatrixXd>& lower, size_t block)
{
    panels_.clear();
    n_ = static_cast<size_t>(lower.rows());
    for (size_t first = 0; first < n_; first += block) {
        const size_t k = std::min(block, n_ - first);
        auto panel = std::make_shared<Panel>();
        panel->first = first;
        panel->rows = lower.block(idx(first), 0, idx(k), idx(first + k));
        panels_.push_back(std::move(panel));
    }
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
    Eigen::MatrixXd storage = dense();

    // The removed columns, restricted to the kept rows: B' = L_kk L_kk^T + sum_r v_r v_r^T.
    Eigen::MatrixXd updates(m, idx(indices.size()));
    std::vector<Index> first_row(indices.size());
    for (size_t r = 0; r < indices.size(); ++r) {
        for (Index i = 0; i < m; ++i)
            updates(i, idx(r)) = keep[static_cast<size_t>(i)] > indices[r]
                                     ? storage(idx(keep[static_cast<size_t>(i)]), idx(indices[r]))
                                     : 0.0;
        first_row[r] = std::lower_bound(keep.begin(), keep.end(), indices[r]) - keep.begin();
    }

    // Compact L_kk in place: keep is increasing, so every entry moves up and left, never over one not yet read.
    for (Index j = 0; j < m; ++j)
        for (Index i = j; i < m; ++i)
            storage(i, j) = storage(idx(keep[static_cast<size_t>(i)]), idx(keep[static_cast<size_t>(j)]));

    // Rank-one updates (L L^T + v v^T) by Givens-like rotations, column by column for locality.
    const Index start = *std::min_element(first_row.begin(), first_row.end());
    for (Index k = start; k < m; ++k) {
        for (size_t r = 0; r < indices.size(); ++r) {
            if (k < first_row[r]) continue;
            const double lkk = storage(k, k);
            const double vk = updates(k, idx(r));
            if (vk == 0) continue;
            const double rkk = std::hypot(lkk, vk);
            const double c = rkk / lkk, s = vk / lkk;
            storage(k, k) = rkk;
            const Index below = m - k - 1;
            if (below == 0) continue;
            auto lcol = storage.col(k).segment(k + 1, below);
            auto vcol = updates.col(idx(r)).segment(k + 1, below);
            lcol = (lcol + s * vcol) / c;
            vcol = c * vcol - s * lcol;
        }
    }
    assign_dense(storage.topLeftCorner(m, m), kRemovedPanel);
}

void GrowingCholesky::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& out) const
{
    // out = L (L^T x): L^T x gathers each panel's share into the rows before it.
    Eigen::VectorXd half = Eigen::VectorXd::Zero(idx(n_));
    for (const auto& panel : panels_) {
        const Index first = idx(panel->first), k = panel->size();
        const auto rows = x.segment(first, k);
        half.head(first).noalias() += panel->left().transpose() * rows;
        half.segment(first, k).noalias() += panel->diagonal_block().transpose().triangularView<Eigen::Upper>() * rows;
    }
    out.resize(idx(n_));
    for (const auto& panel : panels_) {
        const Index first = idx(panel->first), k = panel->size();
        out.segment(first, k).noalias() = panel->left() * half.head(first);
        out.segment(first, k).noalias() += panel->diagonal_block().triangularView<Eigen::Lower>() * half.segment(first, k);
    }
}

void GrowingCholesky::solve_in_place(Eigen::VectorXd& b) const
{
    solve_lower_in_place(b);
    solve_upper_in_place(b);
}

void GrowingCholesky::solve_lower_in_place(Eigen::VectorXd& b) const
{
    forward_solve(b);
}

void GrowingCholesky::solve_upper_in_place(Eigen::VectorXd& b) const
{
    // L^T is block upper triangular: from the last panel up, each solved block leaves its share
    // for the rows before it.
    for (auto panel = panels_.rbegin(); panel != panels_.rend(); ++panel) {
        const Index first = idx((*panel)->first), k = (*panel)->size();
        auto rows = b.segment(first, k);
        (*panel)->diagonal_block().transpose().triangularView<Eigen::Upper>().solveInPlace(rows);
        b.head(first).noalias() -= (*panel)->left().transpose() * rows;
    }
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
            forward_solve(y, static_cast<size_t>(last));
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
    double smallest = 0;
    for (size_t p = 0; p < panels_.size(); ++p) {
        const double m = panels_[p]->diagonal_block().diagonal().minCoeff();
        smallest = p == 0 ? m : std::min(smallest, m);
    }
    return smallest;
}
double GrowingCholesky::max_pivot() const
{
    double largest = 0;
    for (const auto& panel : panels_) largest = std::max(largest, panel->diagonal_block().diagonal().maxCoeff());
    return largest;
}

}  // namespace contour::model_detail
