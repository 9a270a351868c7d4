#include "contour/synth/noise.hpp"

#include "../core/test_support.hpp"
#include "contour/synth/bodies.hpp"
#include "contour/synth/mine_sections.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace contour::synth {
namespace {

class DigitisationNoise : public ::testing::Test {
protected:
    void SetUp() override
    {
        auto lens = make_ellipsoidal_lens();
        ASSERT_TRUE(lens.ok());
        auto lines = mine_sections_of(**lens);
        ASSERT_TRUE(lines.ok());
        clean_ = std::move(lines).value();
        ASSERT_GT(clean_.size(), 10u);
    }
    std::vector<SampledPolyline> clean_;
};

TEST_F(DigitisationNoise, SameSeedSameNoiseOtherSeedOtherNoise)
{
    auto first = clean_, second = clean_, other = clean_;
    ASSERT_TRUE(add_digitisation_noise(first, 0.2, 11).ok());
    ASSERT_TRUE(add_digitisation_noise(second, 0.2, 11).ok());
    ASSERT_TRUE(add_digitisation_noise(other, 0.2, 12).ok());
    size_t differing = 0, total = 0;
    for (size_t l = 0; l < clean_.size(); ++l) {
        ASSERT_EQ(first[l].line.points.size(), clean_[l].line.points.size());
        for (size_t k = 0; k < first[l].line.points.size(); ++k) {
            EXPECT_EQ(first[l].line.points[k], second[l].line.points[k]);  // bit for bit
            differing += first[l].line.points[k] != other[l].line.points[k];
            ++total;
        }
    }
    EXPECT_EQ(differing, total);
}

TEST_F(DigitisationNoise, StaysInThePlaneWithTheAskedSpread)
{
    auto noisy = clean_;
    const double sigma = 0.25;
    ASSERT_TRUE(add_digitisation_noise(noisy, sigma, 2024).ok());
    double sum_u = 0.0, sum_uu = 0.0, sum_vv = 0.0;
    size_t count = 0;
    for (size_t l = 0; l < clean_.size(); ++l) {
        const SectionPlane& plane = noisy[l].plane;
        EXPECT_EQ(noisy[l].true_normals, clean_[l].true_normals);
        for (size_t k = 0; k < clean_[l].line.points.size(); ++k) {
            const Vec3 shift = noisy[l].line.points[k] - clean_[l].line.points[k];
            EXPECT_LT(std::abs(shift.dot(plane.normal())), 1e-8);
            EXPECT_LT(std::abs((noisy[l].line.points[k] - plane.origin).dot(plane.normal())), 1e-8);
            sum_u += shift.dot(plane.u);
            sum_uu += shift.dot(plane.u) * shift.dot(plane.u);
            sum_vv += shift.dot(plane.v) * shift.dot(plane.v);
            ++count;
        }
    }
    ASSERT_GT(count, 2000u);
    const double n = static_cast<double>(count);
    EXPECT_NEAR(sum_u / n, 0.0, 4.0 * sigma / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sum_uu / n), sigma, 0.05 * sigma);
    EXPECT_NEAR(std::sqrt(sum_vv / n), sigma, 0.05 * sigma);
}

TEST_F(DigitisationNoise, ZeroSigmaChangesNothingAndBadInputIsRejected)
{
    auto lines = clean_;
    ASSERT_TRUE(add_digitisation_noise(lines, 0.0, 1).ok());
    for (size_t l = 0; l < clean_.size(); ++l) EXPECT_EQ(lines[l].line.points, clean_[l].line.points);
    EXPECT_EQ(add_digitisation_noise(lines, -0.1, 1).code(), Errc::invalid_argument);
    EXPECT_EQ(add_digitisation_noise(lines, NAN, 1).code(), Errc::invalid_argument);
    lines.back().plane.v = lines.back().plane.u;
    EXPECT_EQ(add_digitisation_noise(lines, 0.1, 1).code(), Errc::invalid_argument);
    for (size_t l = 0; l < clean_.size(); ++l) EXPECT_EQ(lines[l].line.points, clean_[l].line.points);
}

}  // namespace
}  // namespace contour::synth
