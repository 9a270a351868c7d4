// DenseRbf::solve_moved: re-estimated normals move off-surface constraints by a small fraction of
// eps. The projected kernel matrix then changes in those rows and columns only, B' = B + dB, and
// conjugate gradients preconditioned by B's kept factor converge in a few iterations, each costing
// two triangular solves (2 n^2 flops) and the change (4 n k) instead of a refit's n^3 / 3.
#include "dense_rbf.hpp"
#include "eigen_index.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace contour::model_detail {
namespace {

using Index = Eigen::Index;

}  // namespace

Result<DenseRbf::MovedSolve> DenseRbf::solve_moved(std::span<const size_t> moved, std::span<const Vec3> points,
                                                   std::span<const double> values,
                                                   const MovedOptions& options) const
{
    if (moved.size() != points.size() || points.size() != values.size())
        return Status::error(Errc::internal, "moved points, positions and values differ in number");
    for (size_t i : moved) {
        if (i >= points_.size()) return Status::error(Errc::internal, "moving a point that does not exist");
        if (is_anchor(i)) return Status::error(Errc::unsupported, "moving an anchor point needs a refit");
    }
    const size_t n = fx_.size(), k = moved.size();

    // The moved system's per-row data: only the moved rows differ.
    DenseRbf next = *this;  // the factor's panels are shared, not copied
    std::vector<size_t> rows(k);
    for (size_t c = 0; c < k; ++c) {
        const size_t r = static_cast<size_t>(factor_index_[moved[c]]);
        rows[c] = r;
        next.points_[moved[c]] = points[c];
        next.values_[moved[c]] = values[c];
        next.fx_[r] = points[c].x(), next.fy_[r] = points[c].y(), next.fz_[r] = points[c].z();
        next.fvalue_[r] = values[c];
        next.lambda_.row(idx(r)) = (barycentric_ * Eigen::Vector4d(1, points[c].x(), points[c].y(), points[c].z())).transpose();
        for (int a = 0; a < 4; ++a)
            next.to_anchors_(idx(r), a) = sign_ * kernel_of_squared(kernel_, (points[c] - points_[anchors_[static_cast<size_t>(a)]]).squaredNorm());
    }

    // dB = D E^T + E D^T - E D_EE E^T, D = B'[:, moved] - B[:, moved], E the moved unit columns.
    Eigen::MatrixXd change(idx(n), idx(k)), column;
    for (size_t c = 0; c < k; ++c) {
        next.kernel_block(n, rows[c], 1, column);
        change.col(idx(c)) = column.col(0);
        kernel_block(n, rows[c], 1, column);
        change.col(idx(c)) -= column.col(0);
    }
    Eigen::MatrixXd corner(idx(k), idx(k));
    for (size_t c = 0; c < k; ++c) corner.row(idx(c)) = change.row(idx(rows[c]));
    Eigen::VectorXd gathered(idx(k)), scattered(idx(k));
    const auto add_change = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) {
        for (size_t c = 0; c < k; ++c) gathered[idx(c)] = x[idx(rows[c])];
        out.noalias() += change * gathered;
        scattered.noalias() = change.transpose() * x;
        scattered.noalias() -= corner * gathered;
        for (size_t c = 0; c < k; ++c) out[idx(rows[c])] += scattered[idx(c)];
    };

    const Eigen::Map<const Eigen::VectorXd> fvalues(next.fvalue_.data(), idx(n));
    const Eigen::VectorXd rhs = fvalues - next.lambda_ * anchor_values_;
    double scale = 0;
    for (double v : values_) scale = std::max(scale, std::abs(v));
    for (double v : values) scale = std::max(scale, std::abs(v));
    const double target = options.tolerance * scale;

    // Conjugate gradients on L^{-1} B' L^{-T} y = L^{-1} rhs, z = L^{-T} y: the operator is I plus
    // L^{-1} dB L^{-T}, two triangular solves an iteration. Its residual t and the true one,
    // r = L t, satisfy |r|_inf <= |L|_2 |t|_2 <= sqrt(|B|_1) |t|_2: stopping there is safe.
    double norm1 = 0;
    for (double sum : column_sums_) norm1 = std::max(norm1, sum);
    const double tilde_target = target / std::sqrt(std::max(norm1, 1e-300));
    Eigen::VectorXd y = rhs;
    cholesky_.solve_lower_in_place(y);  // the unmoved system's solution of the new right-hand side
    Eigen::VectorXd work(idx(n)), product(idx(n));
    const auto apply = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
        work = v;
        cholesky_.solve_upper_in_place(work);
        out.setZero();
        add_change(work, out);
        cholesky_.solve_lower_in_place(out);
        out += v;
    };
    apply(y, product);
    Eigen::VectorXd residual = rhs;
    cholesky_.solve_lower_in_place(residual);
    residual -= product;
    Eigen::VectorXd direction = residual;
    double rho = residual.squaredNorm();
    MovedSolve result;
    while (!(std::sqrt(rho) <= tilde_target)) {
        if (result.iterations == options.max_iterations)
            return Status::error(Errc::numerical, "the moved RBF system did not converge in " +
                                                      std::to_string(options.max_iterations) + " iterations");
        ++result.iterations;
        apply(direction, product);
        const double curvature = direction.dot(product);
        if (!(curvature > 0)) return Status::error(Errc::numerical, "the moved RBF system is not positive definite");
        const double step = rho / curvature;
        y.noalias() += step * direction;
        residual.noalias() -= step * product;
        const double next_rho = residual.squaredNorm();
        direction = residual + (next_rho / rho) * direction;
        rho = next_rho;
    }
    Eigen::VectorXd z = std::move(y);
    cholesky_.solve_upper_in_place(z);
    // The recurrence drifts from the true residual: the verdict is the recomputed one.
    cholesky_.multiply(z, product);
    add_change(z, product);
    const double missed = (rhs - product).lpNorm<Eigen::Infinity>();
    if (!(missed <= target))
        return Status::error(Errc::numerical, "the moved RBF solve misses its constraints by " + std::to_string(missed));

    // The terms as finish() builds them from z.
    const Eigen::Vector4d anchor_weights = -next.lambda_.transpose() * z;
    RbfTerms& terms = result.terms;
    terms.kernel = kernel_;
    for (size_t i = 0; i < n; ++i) terms.push(Vec3(next.fx_[i], next.fy_[i], next.fz_[i]), sign_ * z[idx(i)]);
    for (int a = 0; a < 4; ++a) terms.push(points_[anchors_[static_cast<size_t>(a)]], sign_ * anchor_weights[a]);
    terms.poly = barycentric_.transpose() *
                 (anchor_values_ - next.to_anchors_.transpose() * z - anchor_kernel_ * anchor_weights);
    return result;
}

}  // namespace contour::model_detail
