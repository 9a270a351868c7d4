#include "rbf_terms.hpp"

#include <algorithm>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define CONTOUR_RBF_AVX 1
#endif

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

#if CONTOUR_RBF_AVX
// The same arithmetic four lanes wide where the CPU has AVX: the same operations in the same
// order, without fused multiply-adds, so the values agree bit for bit with the path below and
// with machines without AVX. Only this function is compiled for AVX (no shared inline code is).
template <RbfKernel kernel>
__attribute__((target("avx"))) void evaluate_all_avx(const RbfTerms& terms, const double* x, const double* y,
                                                     const double* z, size_t count, double* out)
{
    const size_t n = terms.size();
    const double* cx = terms.cx.data();
    const double* cy = terms.cy.data();
    const double* cz = terms.cz.data();
    const double* w = terms.w.data();
    const __m256d p0 = _mm256_set1_pd(terms.poly[0]), p1 = _mm256_set1_pd(terms.poly[1]);
    const __m256d p2 = _mm256_set1_pd(terms.poly[2]), p3 = _mm256_set1_pd(terms.poly[3]);
    for (size_t start = 0; start < count; start += kBlock) {
        const size_t m = std::min<size_t>(kBlock, count - start);
        alignas(32) double bx[kBlock], by[kBlock], bz[kBlock], acc[kBlock];
        for (size_t i = 0; i < static_cast<size_t>(kBlock); ++i) {
            const size_t k = start + std::min(i, m - 1);  // padded like evaluate_all
            bx[i] = x[k], by[i] = y[k], bz[i] = z[k];
        }
        const __m256d x0 = _mm256_load_pd(bx), x1 = _mm256_load_pd(bx + 4);
        const __m256d y0 = _mm256_load_pd(by), y1 = _mm256_load_pd(by + 4);
        const __m256d z0 = _mm256_load_pd(bz), z1 = _mm256_load_pd(bz + 4);
        // poly[0] + poly[1] x + poly[2] y + poly[3] z, left to right as Eigen evaluates it.
        __m256d a0 = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(p0, _mm256_mul_pd(p1, x0)), _mm256_mul_pd(p2, y0)),
                                   _mm256_mul_pd(p3, z0));
        __m256d a1 = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(p0, _mm256_mul_pd(p1, x1)), _mm256_mul_pd(p2, y1)),
                                   _mm256_mul_pd(p3, z1));
        for (size_t j = 0; j < n; ++j) {
            const __m256d cxj = _mm256_set1_pd(cx[j]), cyj = _mm256_set1_pd(cy[j]), czj = _mm256_set1_pd(cz[j]);
            const __m256d wj = _mm256_set1_pd(w[j]);
            const __m256d dx0 = _mm256_sub_pd(x0, cxj), dy0 = _mm256_sub_pd(y0, cyj), dz0 = _mm256_sub_pd(z0, czj);
            const __m256d dx1 = _mm256_sub_pd(x1, cxj), dy1 = _mm256_sub_pd(y1, cyj), dz1 = _mm256_sub_pd(z1, czj);
            const __m256d d0 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx0, dx0), _mm256_mul_pd(dy0, dy0)),
                                             _mm256_mul_pd(dz0, dz0));
            const __m256d d1 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx1, dx1), _mm256_mul_pd(dy1, dy1)),
                                             _mm256_mul_pd(dz1, dz1));
            if constexpr (kernel == RbfKernel::cubic) {
                a0 = _mm256_add_pd(a0, _mm256_mul_pd(wj, _mm256_mul_pd(d0, _mm256_sqrt_pd(d0))));
                a1 = _mm256_add_pd(a1, _mm256_mul_pd(wj, _mm256_mul_pd(d1, _mm256_sqrt_pd(d1))));
            } else {
                a0 = _mm256_add_pd(a0, _mm256_mul_pd(wj, _mm256_sqrt_pd(d0)));
                a1 = _mm256_add_pd(a1, _mm256_mul_pd(wj, _mm256_sqrt_pd(d1)));
            }
        }
        _mm256_store_pd(acc, a0);
        _mm256_store_pd(acc + 4, a1);
        for (size_t i = 0; i < m; ++i) out[start + i] = acc[i];
    }
}

bool cpu_has_avx()
{
    static const bool has = __builtin_cpu_supports("avx");
    return has;
}
#endif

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
#if CONTOUR_RBF_AVX
    if (cpu_has_avx()) {
        if (terms.kernel == RbfKernel::cubic)
            evaluate_all_avx<RbfKernel::cubic>(terms, x, y, z, count, out);
        else
            evaluate_all_avx<RbfKernel::linear>(terms, x, y, z, count, out);
        return;
    }
#endif
    evaluate_terms_without_avx(terms, x, y, z, count, out);
}

bool evaluation_uses_avx()
{
#if CONTOUR_RBF_AVX
    return cpu_has_avx();
#else
    return false;
#endif
}

void evaluate_terms_without_avx(const RbfTerms& terms, const double* x, const double* y, const double* z, size_t count,
                                double* out)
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
