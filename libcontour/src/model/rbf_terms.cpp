#include "rbf_terms.hpp"

#include <algorithm>

namespace contour::model_detail {
namespace {

// Eight points held in registers while all centres stream past: measured 1.5-2x faster than longer
// blocks that keep their accumulators in memory.
constexpr int kBlock = 8;
using BlockArray = Eigen::Array<double, kBlock, 1>;

template <RbfKernel kernel>
BlockArray evaluate_block(const RbfTerms& terms, const BlockArray& bx, const BlockArray& by, const BlockArray& bz)
{
    BlockArray acc = terms.poly[0] + terms.poly[1] * bx + terms.poly[2] * by + terms.poly[3] * bz;
    const size_t n = terms.size();
    const double* cx = terms.cx.data();
    const double* cy = terms.cy.data();
    const double* cz = terms.cz.data();
    const double* w = terms.w.data();
    for (size_t j = 0; j < n; ++j) {
        const BlockArray dx = bx - cx[j], dy = by - cy[j], dz = bz - cz[j];
        const BlockArray d2 = dx * dx + dy * dy + dz * dz;
        if constexpr (kernel == RbfKernel::cubic)
            acc += w[j] * (d2 * d2.sqrt());
        else
            acc += w[j] * d2.sqrt();
    }
    return acc;
}

template <RbfKernel kernel>
void evaluate_all(const RbfTerms& terms, const double* x, const double* y, const double* z, size_t count, double* out)
{
    BlockArray bx, by, bz;
    for (size_t start = 0; start < count; start += kBlock) {
        const size_t m = std::min<size_t>(kBlock, count - start);
        for (size_t i = 0; i < static_cast<size_t>(kBlock); ++i) {
            // Pad a short last block with its last point: evaluated, then discarded.
            const size_t k = start + std::min(i, m - 1);
            bx[static_cast<Eigen::Index>(i)] = x[k];
            by[static_cast<Eigen::Index>(i)] = y[k];
            bz[static_cast<Eigen::Index>(i)] = z[k];
        }
        const BlockArray acc = evaluate_block<kernel>(terms, bx, by, bz);
        for (size_t i = 0; i < m; ++i) out[start + i] = acc[static_cast<Eigen::Index>(i)];
    }
}

}  // namespace

void evaluate_terms(const RbfTerms& terms, const double* x, const double* y, const double* z, size_t count, double* out)
{
    if (terms.kernel == RbfKernel::cubic)
        evaluate_all<RbfKernel::cubic>(terms, x, y, z, count, out);
    else
        evaluate_all<RbfKernel::linear>(terms, x, y, z, count, out);
}

double evaluate_terms(const RbfTerms& terms, const Vec3& point)
{
    double value = terms.poly[0] + terms.poly[1] * point.x() + terms.poly[2] * point.y() + terms.poly[3] * point.z();
    for (size_t j = 0; j < terms.size(); ++j) {
        const double dx = point.x() - terms.cx[j], dy = point.y() - terms.cy[j], dz = point.z() - terms.cz[j];
        value += terms.w[j] * kernel_of_squared(terms.kernel, dx * dx + dy * dy + dz * dz);
    }
    return value;
}

}  // namespace contour::model_detail
