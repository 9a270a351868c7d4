// Fits from image pixels to sketch metres: each model recovers a known map,
// is least squares under noise, and refuses what it cannot determine.
#include "contour/georef/image_fit.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace contour::georef {
namespace {

// A photo taken at an angle: sketch metres to pixels is a true homography.
Eigen::Matrix3d photo_of_sketch()
{
    Eigen::Matrix3d pixel_from_st;
    pixel_from_st << 180.0, 25.0, 1500.0, 12.0, -170.0, 1100.0, 0.004, -0.011, 1.0;
    return pixel_from_st;
}

Vec2 apply(const Eigen::Matrix3d& h, const Vec2& p)
{
    const Eigen::Vector3d q = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
    return q.head<2>() / q.z();
}

// Sketch metres on a 5 x 5 m face, not on a grid (no accidental symmetry).
std::vector<Vec2> survey_points(int n, uint32_t seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> uniform(-2.5, 2.5);
    std::vector<Vec2> out;
    for (int i = 0; i < n; ++i) out.emplace_back(uniform(random), uniform(random) + 2.5);
    return out;
}

std::vector<ControlPoint> control_points(const Eigen::Matrix3d& pixel_from_st, const std::vector<Vec2>& st)
{
    std::vector<ControlPoint> out;
    for (const Vec2& p : st) out.push_back({apply(pixel_from_st, p), p});
    return out;
}

Eigen::Matrix3d similarity_pixel_from_st()
{
    // 4 mm per pixel, rotated 20 degrees, y down.
    const double scale = 250.0;
    const double a = 20.0 * M_PI / 180.0;
    Eigen::Matrix3d h;
    h << scale * std::cos(a), -scale * std::sin(a), 900.0, -scale * std::sin(a), -scale * std::cos(a), 1400.0, 0, 0, 1;
    return h;
}

Eigen::Matrix3d affine_pixel_from_st()
{
    Eigen::Matrix3d h;
    h << 230.0, 40.0, 800.0, 15.0, -260.0, 1500.0, 0, 0, 1;
    return h;
}

void expect_recovers(const Eigen::Matrix3d& pixel_from_st, FitModel model, int points)
{
    const std::vector<ControlPoint> cps = control_points(pixel_from_st, survey_points(points, 11));
    Result<ImageFit> fit = fit_image_to_sketch(cps, model);
    ASSERT_TRUE(fit.ok()) << fit.status().to_string();
    EXPECT_LT(fit->rms, 1e-10);
    ASSERT_EQ(fit->residuals.size(), cps.size());
    EXPECT_EQ(fit->redundancy, 2 * points - 2 * minimum_control_points(model));
    // Away from the control points too, and back.
    for (const Vec2& st : survey_points(20, 99)) {
        Result<Vec2> mapped = fit->transform.apply(apply(pixel_from_st, st));
        ASSERT_TRUE(mapped.ok());
        EXPECT_NEAR((*mapped - st).norm(), 0.0, 1e-9);
        Result<Vec2> pixel = fit->transform.invert(st);
        ASSERT_TRUE(pixel.ok());
        EXPECT_NEAR((*pixel - apply(pixel_from_st, st)).norm(), 0.0, 1e-6);
    }
}

TEST(ImageFit, SimilarityRecoversARotatedScaledSketch)
{
    expect_recovers(similarity_pixel_from_st(), FitModel::similarity, 2);
    expect_recovers(similarity_pixel_from_st(), FitModel::similarity, 6);
}

TEST(ImageFit, AffineRecoversAShearedSketch)
{
    expect_recovers(affine_pixel_from_st(), FitModel::affine, 3);
    expect_recovers(affine_pixel_from_st(), FitModel::affine, 7);
}

TEST(ImageFit, ProjectiveTakesThePixelsOfAnObliquePhoto)
{
    expect_recovers(photo_of_sketch(), FitModel::projective, 4);
    expect_recovers(photo_of_sketch(), FitModel::projective, 9);
}

TEST(ImageFit, SimilarityAndAffineCannotFollowAPerspectivePhoto)
{
    const std::vector<ControlPoint> cps = control_points(photo_of_sketch(), survey_points(8, 5));
    Result<ImageFit> similarity = fit_image_to_sketch(cps, FitModel::similarity);
    Result<ImageFit> affine = fit_image_to_sketch(cps, FitModel::affine);
    ASSERT_TRUE(similarity.ok() && affine.ok());
    EXPECT_GT(affine->rms, 1e-3);  // millimetres and more: the residuals show the wrong model
    EXPECT_GE(similarity->rms, affine->rms);
}

// Least squares: under noise no model fits the noisy points worse than the true map does.
TEST(ImageFit, NoisyPointsFitNoWorseThanTheTruthAndResidualsMatchTheRms)
{
    const struct {
        Eigen::Matrix3d truth;
        FitModel model;
    } cases[] = {{similarity_pixel_from_st(), FitModel::similarity},
                 {affine_pixel_from_st(), FitModel::affine},
                 {photo_of_sketch(), FitModel::projective}};
    std::mt19937 random(3);
    std::normal_distribution<double> noise(0.0, 0.01);  // 1 cm survey noise
    for (const auto& c : cases) {
        std::vector<ControlPoint> cps = control_points(c.truth, survey_points(12, 17));
        double truth_sum = 0.0;
        for (ControlPoint& p : cps) {
            const Vec2 error(noise(random), noise(random));
            p.st += error;
            truth_sum += error.squaredNorm();
        }
        Result<ImageFit> fit = fit_image_to_sketch(cps, c.model);
        ASSERT_TRUE(fit.ok()) << fit.status().to_string();
        EXPECT_LE(fit->rms, std::sqrt(truth_sum / 12.0) * (1 + 1e-9)) << fit_model_name(c.model);
        EXPECT_GT(fit->rms, 1e-3);
        double sum = 0.0;
        for (size_t i = 0; i < cps.size(); ++i) {
            const Vec2 mapped = *fit->transform.apply(cps[i].pixel);
            EXPECT_NEAR(fit->residuals[i], (mapped - cps[i].st).norm(), 1e-12);
            sum += fit->residuals[i] * fit->residuals[i];
        }
        EXPECT_NEAR(fit->rms, std::sqrt(sum / 12.0), 1e-12);
    }
}

TEST(ImageFit, TooFewPointsAreRefusedForEachModel)
{
    const std::vector<ControlPoint> cps = control_points(photo_of_sketch(), survey_points(4, 1));
    for (FitModel model : {FitModel::similarity, FitModel::affine, FitModel::projective}) {
        const size_t too_few = static_cast<size_t>(minimum_control_points(model)) - 1;
        const Status s = fit_image_to_sketch(std::span(cps).first(too_few), model).status();
        EXPECT_EQ(s.code(), Errc::invalid_argument) << fit_model_name(model);
        EXPECT_NE(s.message().find("at least " + std::to_string(too_few + 1)), std::string::npos) << s.message();
    }
    EXPECT_EQ(minimum_control_points(FitModel::similarity), 2);
    EXPECT_EQ(minimum_control_points(FitModel::affine), 3);
    EXPECT_EQ(minimum_control_points(FitModel::projective), 4);
}

TEST(ImageFit, CollinearPointsAreRefusedForAffineAndProjective)
{
    std::vector<Vec2> on_a_line;
    for (int i = 0; i < 6; ++i) on_a_line.emplace_back(0.5 * i, 0.2 * i + 1.0);
    const std::vector<ControlPoint> cps = control_points(affine_pixel_from_st(), on_a_line);
    for (FitModel model : {FitModel::affine, FitModel::projective}) {
        const Status s = fit_image_to_sketch(cps, model).status();
        EXPECT_EQ(s.code(), Errc::degenerate);
        EXPECT_NE(s.message().find("on a line"), std::string::npos) << s.message();
    }
    // Two directions are not needed for a similarity.
    EXPECT_TRUE(fit_image_to_sketch(cps, FitModel::similarity).ok());
}

TEST(ImageFit, ThreeOfFourOnALineAreRefusedForProjective)
{
    const std::vector<Vec2> st = {{0, 0}, {1, 1}, {2, 2}, {0, 3}};
    const Status s = fit_image_to_sketch(control_points(photo_of_sketch(), st), FitModel::projective).status();
    EXPECT_EQ(s.code(), Errc::degenerate);
    EXPECT_NE(s.message().find("control points 1, 2 and 3"), std::string::npos) << s.message();
}

TEST(ImageFit, PointsInOneSpotOrSharingAPixelAreRefused)
{
    std::vector<ControlPoint> same = {{{100, 100}, {1, 1}}, {{200, 100}, {1, 1}}};
    EXPECT_EQ(fit_image_to_sketch(same, FitModel::similarity).status().code(), Errc::degenerate);
    std::vector<ControlPoint> shared = {{{100, 100}, {1, 1}}, {{200, 100}, {2, 1}}, {{100, 100}, {3, 4}}};
    const Status s = fit_image_to_sketch(shared, FitModel::affine).status();
    EXPECT_EQ(s.code(), Errc::degenerate);
    EXPECT_NE(s.message().find("1 and 3 share one pixel"), std::string::npos) << s.message();
}

TEST(ImageFit, AMirroredSketchIsNotForcedIntoASimilarity)
{
    // Pixels of a sketch drawn as a mirror image (x of the image runs against s).
    Eigen::Matrix3d mirrored = similarity_pixel_from_st();
    mirrored.col(0) *= -1.0;
    const Status s = fit_image_to_sketch(control_points(mirrored, survey_points(5, 8)), FitModel::similarity).status();
    EXPECT_EQ(s.code(), Errc::degenerate);
    EXPECT_NE(s.message().find("mirrored"), std::string::npos) << s.message();
}

TEST(ImageFit, AProjectiveFitWhoseHorizonCrossesThePointsIsRefused)
{
    // Two surveyed points swapped by a typo: the pixels' square maps to a bow tie, which only a
    // homography that folds the image over its horizon can do.
    const std::vector<ControlPoint> cps = {
        {{1000, 1000}, {0, 0}}, {{2000, 1000}, {4, 0}}, {{2000, 2000}, {0, 4}}, {{1000, 2000}, {4, 4}}};
    const Status s = fit_image_to_sketch(cps, FitModel::projective).status();
    EXPECT_EQ(s.code(), Errc::degenerate) << s.to_string();
    EXPECT_NE(s.message().find("horizon"), std::string::npos) << s.message();
}

TEST(ImageFit, NonFiniteOrHugeControlPointsAreRefused)
{
    std::vector<ControlPoint> cps = control_points(affine_pixel_from_st(), survey_points(4, 2));
    cps[2].st.x() = NAN;
    EXPECT_EQ(fit_image_to_sketch(cps, FitModel::affine).status().code(), Errc::invalid_argument);
    cps[2].st.x() = 1e200;  // finite, but its square would overflow the fit
    EXPECT_EQ(fit_image_to_sketch(cps, FitModel::affine).status().code(), Errc::invalid_argument);
}

TEST(ImageFit, ScaleWithAReferencePointTurnsImageDownIntoSketchUp)
{
    Result<ImageToSketch> t = scale_transform(0.005, {800, 1500}, {0.0, 0.0});
    ASSERT_TRUE(t.ok());
    const Vec2 up_right = *t->apply({900, 1300});  // 100 px right, 200 px up
    EXPECT_NEAR(up_right.x(), 0.5, 1e-15);
    EXPECT_NEAR(up_right.y(), 1.0, 1e-15);
    EXPECT_NEAR((*t->invert(up_right) - Vec2(900, 1300)).norm(), 0.0, 1e-9);
    EXPECT_EQ(scale_transform(0.0, {0, 0}, {0, 0}).status().code(), Errc::invalid_argument);
    EXPECT_EQ(scale_transform(-1.0, {0, 0}, {0, 0}).status().code(), Errc::invalid_argument);
}

TEST(ImageFit, ScaleBarGivesMetresPerPixel)
{
    Result<double> m = scale_from_bar({100, 2000}, {400, 2400}, 2.0);  // 500 px for 2 m
    ASSERT_TRUE(m.ok());
    EXPECT_DOUBLE_EQ(*m, 0.004);
    EXPECT_EQ(scale_from_bar({100, 100}, {100.5, 100}, 1.0).status().code(), Errc::invalid_argument);
    EXPECT_EQ(scale_from_bar({100, 100}, {300, 100}, 0.0).status().code(), Errc::invalid_argument);
}

TEST(ImageFit, APointBeyondTheHorizonIsAnError)
{
    Eigen::Matrix3d h = Eigen::Matrix3d::Identity();
    h(2, 0) = 0.001;  // w = 0.001 x + 1: the horizon is the line x = -1000
    const ImageToSketch t(h);
    EXPECT_TRUE(t.apply({0, 0}).ok());
    EXPECT_EQ(t.apply({-1000, 5}).status().code(), Errc::degenerate);
    EXPECT_EQ(t.apply({-2000, 5}).status().code(), Errc::degenerate);
}

}  // namespace
}  // namespace contour::georef
