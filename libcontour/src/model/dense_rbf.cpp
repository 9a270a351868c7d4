#include "dense_rbf.hpp"
#include "eigen_index.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace contour::model_detail {
namespace {

using Index = Eigen::Index;
using Array = Eigen::ArrayXd;
using ConstArrayMap = Eigen::Map<const Array>;

// Relative tolerances for a degenerate polynomial part (all points on a line / in a plane).
constexpr double kCollinear = 1e-9;
constexpr double kCoplanar = 1e-6;
// Distances to within this fraction of the largest tie, and the first tied candidate is the anchor:
// the choice must not hinge on the last bits, which differ between machines (Eigen fuses
// multiply-adds on arm64), or an update there refits where x86-64 borders the factor.
constexpr double kAnchorTie = 1e-9;
// The interpolation conditions must hold to this fraction of the largest |value| after the solve.
constexpr double kMaxRelativeResidual = 1e-6;

double distance_to_line(const Vec3& p, const Vec3& a, const Vec3& b)
{
    return (p - a).cross(b - a).norm() / (b - a).norm();
}

struct AnchorChoice {
    std::array<size_t, 4> index{};
    double extent = 0;  // |a1 - a0|
    double width = 0;   // distance of a2 from the line a0 a1
    double height = 0;  // distance of a3 from the plane a0 a1 a2
};

// Far-apart points keep every barycentric coordinate bounded: a3 is the farthest from the plane of
// the first three, so no point has |lambda_3| > 1 (by kAnchorTie at most, with ties), and similarly
// down the chain.
AnchorChoice choose_anchors(std::span<const Vec3> points, const std::vector<size_t>& candidates)
{
    AnchorChoice choice;
    Vec3 centroid = Vec3::Zero();
    for (size_t i : candidates) centroid += points[i];
    centroid /= static_cast<double>(candidates.size());
    std::vector<double> distances(candidates.size());
    auto farthest = [&](auto&& distance) {
        double largest = -1;
        for (size_t k = 0; k < candidates.size(); ++k) {
            distances[k] = distance(points[candidates[k]]);
            largest = std::max(largest, distances[k]);
        }
        for (size_t k = 0; k < candidates.size(); ++k)
            if (distances[k] >= (1 - kAnchorTie) * largest) return std::pair{candidates[k], distances[k]};
        return std::pair{candidates.front(), -1.0};  // every distance NaN
    };
    choice.index[0] = farthest([&](const Vec3& p) { return (p - centroid).norm(); }).first;
    const Vec3 a0 = points[choice.index[0]];
    std::tie(choice.index[1], choice.extent) = farthest([&](const Vec3& p) { return (p - a0).norm(); });
    const Vec3 a1 = points[choice.index[1]];
    if (!(choice.extent > 0)) return choice;
    std::tie(choice.index[2], choice.width) = farthest([&](const Vec3& p) { return distance_to_line(p, a0, a1); });
    const Vec3 normal = (a1 - a0).cross(points[choice.index[2]] - a0).normalized();
    std::tie(choice.index[3], choice.height) = farthest([&](const Vec3& p) { return std::abs((p - a0).dot(normal)); });
    return choice;
}

}  // namespace

Result<DenseRbf> DenseRbf::fit(std::span<const Vec3> points, std::span<const double> values,
                               std::span<const uint8_t> anchor_candidates, const Options& options)
{
    if (points.size() != values.size()) return Status::error(Errc::internal, "points and values differ in number");
    if (points.size() > options.max_points)
        return Status::error(Errc::out_of_memory, std::to_string(points.size()) +
                                                      " constraints exceed the dense solver's limit of " +
                                                      std::to_string(options.max_points));
    if (points.size() < 4) return Status::error(Errc::degenerate, "fewer than 4 constraints");

    std::vector<size_t> all(points.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
    const AnchorChoice spread = choose_anchors(points, all);
    if (!(spread.width > kCollinear * spread.extent))
        return Status::error(Errc::numerical, "the constraints lie on one line: the surface is undetermined");
    if (!(spread.height > kCoplanar * spread.extent))
        return Status::error(Errc::numerical,
                             "the constraints lie in one plane: the linear polynomial is "
                             "undetermined across it (add data off that plane)");
    AnchorChoice anchors = spread;
    if (!anchor_candidates.empty()) {
        std::vector<size_t> preferred;
        for (size_t i = 0; i < points.size(); ++i)
            if (anchor_candidates[i]) preferred.push_back(i);
        // Prefer the candidates (they survive updates) unless their tetrahedron is much flatter.
        if (preferred.size() >= 4) {
            const AnchorChoice choice = choose_anchors(points, preferred);
            if (choice.height > 0.1 * spread.height && choice.width > 0.1 * spread.width) anchors = choice;
        }
    }

    DenseRbf rbf;
    rbf.kernel_ = options.kernel;
    rbf.sign_ = options.kernel == RbfKernel::cubic ? 1.0 : -1.0;
    rbf.points_.assign(points.begin(), points.end());
    rbf.values_.assign(values.begin(), values.end());
    rbf.anchors_ = anchors.index;
    std::sort(rbf.anchors_.begin(), rbf.anchors_.end());

    Eigen::Matrix4d tetrahedron;
    for (int a = 0; a < 4; ++a) {
        const Vec3& p = points[rbf.anchors_[static_cast<size_t>(a)]];
        tetrahedron.col(a) << 1, p;
        rbf.anchor_values_[a] = values[rbf.anchors_[static_cast<size_t>(a)]];
    }
    rbf.barycentric_ = tetrahedron.inverse();
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
            rbf.anchor_kernel_(a, b) =
                rbf.sign_ * kernel_of_squared(rbf.kernel_, (points[rbf.anchors_[static_cast<size_t>(a)]] -
                                                            points[rbf.anchors_[static_cast<size_t>(b)]])
                                                               .squaredNorm());

    std::vector<Vec3> rest_points;
    std::vector<double> rest_values;
    rbf.factor_index_.assign(points.size(), -1);
    for (size_t i = 0; i < points.size(); ++i) {
        if (rbf.is_anchor(i)) continue;
        rbf.factor_index_[i] = static_cast<int64_t>(rest_points.size());
        rest_points.push_back(points[i]);
        rest_values.push_back(values[i]);
    }
    rbf.add_factor_points(rest_points, rest_values);
    CT_RETURN_IF_ERROR(rbf.factor_from(0, kColumnBlock, options));
    CT_RETURN_IF_ERROR(rbf.finish(options));
    return rbf;
}

bool DenseRbf::is_anchor(size_t index) const
{
    return std::find(anchors_.begin(), anchors_.end(), index) != anchors_.end();
}

void DenseRbf::add_factor_points(std::span<const Vec3> points, std::span<const double> values)
{
    const size_t old = fx_.size();
    lambda_.conservativeResize(idx(old + points.size()), 4);
    to_anchors_.conservativeResize(idx(old + points.size()), 4);
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec3& p = points[i];
        fx_.push_back(p.x());
        fy_.push_back(p.y());
        fz_.push_back(p.z());
        fvalue_.push_back(values[i]);
        column_sums_.push_back(0);
        lambda_.row(idx(old + i)) = (barycentric_ * Eigen::Vector4d(1, p.x(), p.y(), p.z())).transpose();
        for (int a = 0; a < 4; ++a)
            to_anchors_(idx(old + i), a) =
                sign_ * kernel_of_squared(kernel_, (p - points_[anchors_[static_cast<size_t>(a)]]).squaredNorm());
    }
}

void DenseRbf::kernel_block(size_t rows, size_t first, size_t count, Eigen::MatrixXd& out) const
{
    out.resize(idx(rows), idx(count));
    const ConstArrayMap x(fx_.data(), idx(rows)), y(fy_.data(), idx(rows)), z(fz_.data(), idx(rows));
    for (size_t c = 0; c < count; ++c) {
        const size_t j = first + c;
        const Array d2 = (x - fx_[j]).square() + (y - fy_[j]).square() + (z - fz_[j]).square();
        if (kernel_ == RbfKernel::cubic)
            out.col(idx(c)) = (sign_ * d2 * d2.sqrt()).matrix();
        else
            out.col(idx(c)) = (sign_ * d2.sqrt()).matrix();
    }
    // B = K - A_I lambda_J^T - lambda_I (A_J^T - A_aa lambda_J^T), A_* being the kernel to the anchors:
    // one product of depth 8, [A_I lambda_I] [lambda_J^T; A_J^T - A_aa lambda_J^T], where two of depth
    // 4 would each read and write the whole block (at that depth the product is bound by that).
    const auto lambda_cols = lambda_.middleRows(idx(first), idx(count));
    const auto anchor_cols = to_anchors_.middleRows(idx(first), idx(count));
    Eigen::Matrix<double, Eigen::Dynamic, 8> left(idx(rows), 8);
    left << to_anchors_.topRows(idx(rows)), lambda_.topRows(idx(rows));
    Eigen::Matrix<double, 8, Eigen::Dynamic> right(8, idx(count));
    right << lambda_cols.transpose(), anchor_cols.transpose() - anchor_kernel_ * lambda_cols.transpose();
    out.noalias() -= left * right;
}

Status DenseRbf::factor_from(size_t first, size_t block_columns, const Options& options)
{
    const size_t total = fx_.size();
    const double begin_work = std::pow(static_cast<double>(first), 3);
    const double all_work = std::pow(static_cast<double>(total), 3) - begin_work;
    Eigen::MatrixXd block;
    for (size_t start = first; start < total; start += block_columns) {
        const size_t count = std::min(block_columns, total - start);
        kernel_block(start + count, start, count, block);
        // Column sums of |B| while the block is still B: each entry above the diagonal block also
        // belongs to the transposed row.
        // Summed as expressions: a |block| matrix would be allocated and freed per block, and on
        // a heap that grows and shrinks with it that costs more than the sums.
        Eigen::Map<Eigen::VectorXd> sums(column_sums_.data(), idx(total));
        sums.segment(idx(start), idx(count)) = block.cwiseAbs().colwise().sum().transpose();
        sums.head(idx(start)) += block.topRows(idx(start)).cwiseAbs().rowwise().sum();
        CT_RETURN_IF_ERROR(cholesky_.append(block));
        if (options.progress != nullptr && *options.progress) {
            const double done = std::pow(static_cast<double>(start + count), 3) - begin_work;
            if (!(*options.progress)(all_work > 0 ? done / all_work : 1.0))
                return Status::error(Errc::cancelled, "RBF solve cancelled");
        }
    }
    return Status::success();
}

Status DenseRbf::finish(const Options& options)
{
    const size_t total = fx_.size();
    const Eigen::Map<const Eigen::VectorXd> values(fvalue_.data(), idx(total));
    Eigen::VectorXd z = values - lambda_ * anchor_values_;
    cholesky_.solve_in_place(z);
    const Eigen::Vector4d anchor_weights = -lambda_.transpose() * z;

    RbfTerms terms;
    terms.kernel = kernel_;
    for (auto* column : {&terms.cx, &terms.cy, &terms.cz, &terms.w}) column->reserve(total + 4);
    for (size_t i = 0; i < total; ++i) terms.push(Vec3(fx_[i], fy_[i], fz_[i]), sign_ * z[idx(i)]);
    for (int a = 0; a < 4; ++a) terms.push(points_[anchors_[static_cast<size_t>(a)]], sign_ * anchor_weights[a]);
    terms.poly =
        barycentric_.transpose() * (anchor_values_ - to_anchors_.transpose() * z - anchor_kernel_ * anchor_weights);

    double rcond = 1;
    size_t rcond_column = SIZE_MAX;
    if (total > 0) {
        const double norm = *std::max_element(column_sums_.begin(), column_sums_.end());
        rcond = 1 / (norm * cholesky_.inverse_norm1_estimate(rcond_column_, &rcond_column));
        if (!(rcond >= options.min_rcond))
            return Status::error(Errc::numerical,
                                 "the RBF system is too ill-conditioned to trust (reciprocal "
                                 "condition number " +
                                     std::to_string(rcond) + "; near-duplicate constraints?)");
    }

    // The interpolation conditions themselves: the last word on whether the solve can be trusted.
    std::vector<double> px(points_.size()), py(points_.size()), pz(points_.size()), f(points_.size());
    for (size_t i = 0; i < points_.size(); ++i) px[i] = points_[i].x(), py[i] = points_[i].y(), pz[i] = points_[i].z();
    evaluate_terms(terms, px.data(), py.data(), pz.data(), points_.size(), f.data());
    double residual = 0, scale = 0;
    for (size_t i = 0; i < points_.size(); ++i) {
        residual = std::max(residual, std::abs(f[i] - values_[i]));
        scale = std::max(scale, std::abs(values_[i]));
    }
    if (!(residual <= kMaxRelativeResidual * scale))
        return Status::error(Errc::numerical, "the RBF solve misses its constraints by " + std::to_string(residual) +
                                                  " (values up to " + std::to_string(scale) + ")");
    terms_ = std::move(terms);
    rcond_ = rcond;
    rcond_column_ = rcond_column;
    return Status::success();
}

Status DenseRbf::append(std::span<const Vec3> points, std::span<const double> values, const Options& options)
{
    if (points.size() != values.size()) return Status::error(Errc::internal, "points and values differ in number");
    if (points_.size() + points.size() > options.max_points)
        return Status::error(Errc::out_of_memory, std::to_string(points_.size() + points.size()) +
                                                      " constraints exceed the dense solver's limit of " +
                                                      std::to_string(options.max_points));
    const size_t old_points = points_.size();
    const size_t old_rows = fx_.size();
    const std::vector<double> old_sums = column_sums_;
    points_.insert(points_.end(), points.begin(), points.end());
    values_.insert(values_.end(), values.begin(), values.end());
    for (size_t i = 0; i < points.size(); ++i) factor_index_.push_back(static_cast<int64_t>(old_rows + i));
    add_factor_points(points, values);

    // One block for all new rows: one triangular solve against the old factor runs faster than several.
    Status status = factor_from(old_rows, std::max<size_t>(1, points.size()), options);
    if (status.ok()) status = finish(options);
    if (!status.ok()) {
        points_.resize(old_points);
        values_.resize(old_points);
        factor_index_.resize(old_points);
        for (auto* column : {&fx_, &fy_, &fz_, &fvalue_}) column->resize(old_rows);
        lambda_.conservativeResize(idx(old_rows), 4);
        to_anchors_.conservativeResize(idx(old_rows), 4);
        column_sums_ = old_sums;
        cholesky_.truncate(old_rows);
    }
    return status;
}

Status DenseRbf::remove(std::span<const size_t> indices, const Options& options)
{
    if (indices.empty()) return Status::success();
    for (size_t i : indices) {
        if (i >= points_.size()) return Status::error(Errc::internal, "removing a point that does not exist");
        if (is_anchor(i)) return Status::error(Errc::unsupported, "removing an anchor point needs a refit");
    }
    erase_points(indices);
    return finish(options);
}

void DenseRbf::erase_points(std::span<const size_t> indices)
{
    if (indices.empty()) return;
    std::vector<size_t> rows;
    for (size_t i : indices) rows.push_back(static_cast<size_t>(factor_index_[i]));

    // ||B||_1 of what stays: each column loses the entries of the deleted rows (B is symmetric).
    Eigen::MatrixXd column;
    Eigen::Map<Eigen::VectorXd> sums(column_sums_.data(), idx(fx_.size()));
    for (size_t row : rows) {
        kernel_block(fx_.size(), row, 1, column);
        sums -= column.col(0).cwiseAbs();
    }
    cholesky_.remove(rows);
    // The condition estimate's row, renumbered, or forgotten with it.
    if (rcond_column_ < fx_.size()) {
        const size_t row = rcond_column_;
        rcond_column_ -= static_cast<size_t>(std::count_if(rows.begin(), rows.end(), [&](size_t r) { return r < row; }));
        if (std::find(rows.begin(), rows.end(), row) != rows.end()) rcond_column_ = SIZE_MAX;
    }

    std::vector<uint8_t> removed(points_.size(), 0);
    for (size_t i : indices) removed[i] = 1;
    size_t kept = 0, kept_rows = 0;
    for (size_t i = 0; i < points_.size(); ++i) {
        if (removed[i]) continue;
        const int64_t row = factor_index_[i];
        for (auto& anchor : anchors_)
            if (anchor == i) anchor = kept;
        points_[kept] = points_[i];
        values_[kept] = values_[i];
        if (row >= 0) {
            const auto r = static_cast<size_t>(row);
            fx_[kept_rows] = fx_[r], fy_[kept_rows] = fy_[r], fz_[kept_rows] = fz_[r], fvalue_[kept_rows] = fvalue_[r];
            column_sums_[kept_rows] = column_sums_[r];
            lambda_.row(idx(kept_rows)) = lambda_.row(idx(r));
            to_anchors_.row(idx(kept_rows)) = to_anchors_.row(idx(r));
            factor_index_[kept] = static_cast<int64_t>(kept_rows++);
        } else {
            factor_index_[kept] = -1;
        }
        ++kept;
    }
    points_.resize(kept);
    values_.resize(kept);
    factor_index_.resize(kept);
    for (auto* column_of : {&fx_, &fy_, &fz_, &fvalue_, &column_sums_}) column_of->resize(kept_rows);
    lambda_.conservativeResize(idx(kept_rows), 4);
    to_anchors_.conservativeResize(idx(kept_rows), 4);
}

Result<DenseRbf> DenseRbf::updated(std::span<const size_t> removed, std::span<const Vec3> points,
                                   std::span<const double> values, const Options& options) const
{
    if (points.size() != values.size()) return Status::error(Errc::internal, "points and values differ in number");
    for (size_t i : removed) {
        if (i >= points_.size()) return Status::error(Errc::internal, "removing a point that does not exist");
        if (is_anchor(i)) return Status::error(Errc::unsupported, "removing an anchor point needs a refit");
    }
    const size_t result_size = points_.size() - removed.size() + points.size();
    if (result_size > options.max_points)
        return Status::error(Errc::out_of_memory, std::to_string(result_size) +
                                                      " constraints exceed the dense solver's limit of " +
                                                      std::to_string(options.max_points));
    DenseRbf next = *this;  // shares the factor's panels: deleting rows copies them, bordering adds its own
    next.erase_points(removed);
    const size_t old_rows = next.fx_.size();
    next.points_.insert(next.points_.end(), points.begin(), points.end());
    next.values_.insert(next.values_.end(), values.begin(), values.end());
    for (size_t i = 0; i < points.size(); ++i) next.factor_index_.push_back(static_cast<int64_t>(old_rows + i));
    next.add_factor_points(points, values);
    CT_RETURN_IF_ERROR(next.factor_from(old_rows, std::max<size_t>(1, points.size()), options));
    CT_RETURN_IF_ERROR(next.finish(options));
    return next;
}

namespace {

// Per point: position, value, factor index; per factor row: coordinates, value, column sum,
// lambda and phi to the anchors. The terms (4 per point, unless taken) and the factor's panels
// come on top.
size_t memory_bytes_for(size_t points, size_t rows)
{
    return sizeof(double) * (5 * points + 13 * rows);
}

}  // namespace

size_t DenseRbf::memory_bytes() const
{
    return memory_bytes_for(points_.size(), fx_.size()) + 4 * sizeof(double) * terms_.size() +
           cholesky_.memory_bytes();
}

RbfTerms DenseRbf::take_terms()
{
    return std::exchange(terms_, RbfTerms{});
}

size_t DenseRbf::memory_bytes_of_fit(size_t points)
{
    const size_t rows = points > 4 ? points - 4 : 0;
    return memory_bytes_for(points, rows) + 4 * sizeof(double) * points +
           GrowingCholesky::memory_bytes_of(rows, kColumnBlock);
}

}  // namespace contour::model_detail
