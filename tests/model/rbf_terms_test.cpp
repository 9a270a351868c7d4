#include "rbf_terms.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace contour::model_detail {
namespace {

RbfTerms random_terms(RbfKernel kernel, size_t n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    RbfTerms terms;
    terms.kernel = kernel;
    for (size_t j = 0; j < n; ++j) terms.push(Vec3(u(rng), u(rng), u(rng)), 10 * u(rng));
    terms.poly = Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng));
    return terms;
}

TEST(RbfTerms, EveryPathGivesTheSameValuesBitForBit)
{
    if (!evaluation_uses_avx()) std::printf("this CPU has no AVX: both calls take the same path\n");
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (RbfKernel kernel : {RbfKernel::cubic, RbfKernel::linear}) {
        const RbfTerms terms = random_terms(kernel, 611, 4);
        for (size_t count : {1u, 7u, 8u, 9u, 1003u}) {  // whole and padded blocks
            std::vector<double> x(count), y(count), z(count);
            for (size_t i = 0; i < count; ++i) x[i] = u(rng), y[i] = u(rng), z[i] = u(rng);
            std::vector<double> fast(count), portable(count);
            evaluate_terms(terms, x.data(), y.data(), z.data(), count, fast.data());
            evaluate_terms_without_avx(terms, x.data(), y.data(), z.data(), count, portable.data());
            for (size_t i = 0; i < count; ++i) {
                ASSERT_EQ(fast[i], portable[i]) << "point " << i << " of " << count;
                EXPECT_NEAR(fast[i], evaluate_terms(terms, Vec3(x[i], y[i], z[i])), 1e-10 * (1 + std::abs(fast[i])));
            }
        }
    }
}

}  // namespace
}  // namespace contour::model_detail
