// An RBF interpolant ready to evaluate: f(x) = sum_j w_j phi(|x - c_j|) + p(x),
// centres stored as separate coordinate arrays so that blocks of points
// vectorise. All coordinates in one local frame (the caller's).
#pragma once

#include "contour/model/rbf_options.hpp"
#include "contour/polyline.hpp"

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace contour::model_detail {

inline double kernel_of_squared(RbfKernel kernel, double r2)
{
    const double r = std::sqrt(r2);
    return kernel == RbfKernel::cubic ? r2 * r : r;
}

struct RbfTerms {
    RbfKernel kernel = RbfKernel::cubic;
    std::vector<double> cx, cy, cz, w;
    Eigen::Vector4d poly = Eigen::Vector4d::Zero();  // p(x) = poly[0] + poly[1] x + poly[2] y + poly[3] z

    size_t size() const { return w.size(); }
    void push(const Vec3& centre, double weight)
    {
        cx.push_back(centre.x());
        cy.push_back(centre.y());
        cz.push_back(centre.z());
        w.push_back(weight);
    }
};

// out[i] = f(x[i], y[i], z[i]) for i < count. Four lanes wide where the CPU has AVX, else two
// (SSE2, NEON): the same values bit for bit either way.
void evaluate_terms(const RbfTerms& terms, const double* x, const double* y, const double* z, size_t count,
                    double* out);

// For tests of that claim: whether evaluate_terms takes the AVX path here, and the other path.
bool evaluation_uses_avx();
void evaluate_terms_without_avx(const RbfTerms& terms, const double* x, const double* y, const double* z, size_t count,
                                double* out);

double evaluate_terms(const RbfTerms& terms, const Vec3& point);

}  // namespace contour::model_detail
