#include "contour/synth/bodies.hpp"

#include "../core/test_support.hpp"
#include "synth_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace contour::synth {
namespace {

using testing::central_difference;
using testing::surface_points;

class EveryBody : public ::testing::TestWithParam<int> {
protected:
    void SetUp() override
    {
        bodies_ = standard_bodies();
        ASSERT_EQ(bodies_.size(), 5u);
        body_ = bodies_[static_cast<size_t>(GetParam())].get();
        points_ = surface_points(*body_, 200, 7 + static_cast<uint64_t>(GetParam()));
        ASSERT_GE(points_.size(), 150u) << body_->name();
    }
    std::vector<std::unique_ptr<Body>> bodies_;
    const Body* body_ = nullptr;
    std::vector<Vec3> points_;
};

std::string body_name(const ::testing::TestParamInfo<int>& info)
{
    static const char* const names[] = {"EllipsoidalLens", "FoldedVein", "MergedLenses", "ThinSteepTabular",
                                        "BentLens"};
    return names[info.param];
}

TEST_P(EveryBody, CentreIsInsideAndBoundsAreOutside)
{
    // Every body's local origin lies inside it, at the default grid origin.
    EXPECT_LT(body_->value(Placement().origin), 0.0) << body_->name();
    const Eigen::AlignedBox3d box = body_->bounds();
    EXPECT_GT(box.min().y(), 6.6e6);
    // The box's faces, sampled on a 9 x 9 grid each, are all outside.
    for (int axis = 0; axis < 3; ++axis) {
        for (const double side : {0.0, 1.0}) {
            for (int i = 0; i <= 8; ++i) {
                for (int j = 0; j <= 8; ++j) {
                    Vec3 fraction;
                    fraction[axis] = side;
                    fraction[(axis + 1) % 3] = i / 8.0;
                    fraction[(axis + 2) % 3] = j / 8.0;
                    const Vec3 p = box.min() + fraction.cwiseProduct(box.sizes());
                    EXPECT_GT(body_->value(p), 0.0) << body_->name() << " at " << p.transpose();
                }
            }
        }
    }
}

TEST_P(EveryBody, GradientMatchesFiniteDifferencesNearTheSurface)
{
    for (size_t k = 0; k < points_.size(); ++k) {
        const Vec3 normal = body_->gradient(points_[k]).normalized();
        // On the surface and up to half a metre either side of it.
        const double offset = -0.5 + static_cast<double>(k % 11) * 0.1;
        const Vec3 p = points_[k] + offset * normal;
        const Vec3 analytic = body_->gradient(p);
        const Vec3 numeric = central_difference(*body_, p, 1e-4);
        EXPECT_LT((analytic - numeric).norm(), 1e-4) << body_->name() << " at offset " << offset;
    }
}

TEST_P(EveryBody, ValueIsCloseToASignedDistanceNearTheSurface)
{
    for (const Vec3& foot : points_) {
        const Vec3 gradient = body_->gradient(foot);
        EXPECT_NEAR(gradient.norm(), 1.0, 1e-6) << body_->name();  // G / |grad G| has unit slope on the zero set
        for (const double offset : {-0.5, -0.2, 0.2, 0.5}) {
            const Vec3 p = foot + offset * gradient.normalized();
            EXPECT_NEAR(body_->gradient(p).norm(), 1.0, 0.2) << body_->name() << " at offset " << offset;
            EXPECT_NEAR(body_->value(p), offset, 0.2 * std::abs(offset)) << body_->name();
        }
    }
}

TEST_P(EveryBody, NormalsPointOutOfTheBody)
{
    for (const Vec3& foot : points_) {
        const Vec3 normal = body_->gradient(foot).normalized();
        EXPECT_GT(body_->value(foot + 0.05 * normal), 0.0) << body_->name();
        EXPECT_LT(body_->value(foot - 0.05 * normal), 0.0) << body_->name();
    }
}

TEST_P(EveryBody, ValueAndGradientAreFiniteEverywhereInTheBounds)
{
    const Eigen::AlignedBox3d box = body_->bounds();
    // Includes the exact centre, where the gradient of G vanishes.
    EXPECT_TRUE(std::isfinite(body_->value(Placement().origin)));
    EXPECT_TRUE(body_->gradient(Placement().origin).allFinite());
    for (int i = 0; i <= 10; ++i) {
        for (int j = 0; j <= 10; ++j) {
            for (int k = 0; k <= 10; ++k) {
                const Vec3 p = box.min() + Vec3(i, j, k).cwiseProduct(box.sizes()) / 10.0;
                EXPECT_TRUE(std::isfinite(body_->value(p))) << body_->name();
                EXPECT_TRUE(body_->gradient(p).allFinite()) << body_->name();
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Bodies, EveryBody, ::testing::Range(0, 5), body_name);

TEST(Bodies, NamesAreDistinct)
{
    const auto bodies = standard_bodies();
    for (size_t a = 0; a < bodies.size(); ++a) {
        for (size_t b = a + 1; b < bodies.size(); ++b) EXPECT_STRNE(bodies[a]->name(), bodies[b]->name());
    }
}

TEST(Bodies, EllipsoidHasItsSemiAxes)
{
    const auto lens = make_ellipsoidal_lens({.semi_axes = Vec3(75.0, 25.0, 12.0), .placement = {}});
    ASSERT_TRUE(lens.ok());
    const Placement placement;
    for (int axis = 0; axis < 3; ++axis) {
        const double semi = Vec3(75.0, 25.0, 12.0)[axis];
        const Vec3 tip = to_grid(placement, semi * Vec3::Unit(axis));
        EXPECT_NEAR((*lens)->value(tip), 0.0, 1e-9);
        // The gradient at the tip is the outward local axis.
        EXPECT_TRUE((*lens)->gradient(tip).isApprox(placement_rotation(placement).col(axis), 1e-9));
    }
}

TEST(Bodies, TabularBodyIsAsThickAsAskedAcrossItsMiddle)
{
    const auto plate = make_thin_steep_tabular(
        {.length = 100.0, .height = 60.0, .thickness = 4.0, .corner_radius = 10.0, .placement = {}});
    ASSERT_TRUE(plate.ok());
    const Placement placement;
    // Through the centre the value is the exact distance to the flat faces,
    // and close to it a few metres off the axis.
    for (const double z : {-3.0, -2.0, -1.0, 0.5, 2.0, 2.75}) {
        EXPECT_NEAR((*plate)->value(to_grid(placement, Vec3(0.0, 0.0, z))), std::abs(z) - 2.0, 1e-9) << z;
    }
    for (const double z : {-2.5, -1.75, 1.75, 2.5}) {
        EXPECT_NEAR((*plate)->value(to_grid(placement, Vec3(30.0, -20.0, z))), std::abs(z) - 2.0, 1e-9) << z;
    }
    // The rim is a half-round of radius 2 about the outline: 50 m along strike, 30 m down dip.
    EXPECT_NEAR((*plate)->value(to_grid(placement, Vec3(51.0, 0.0, 0.0))), 1.0, 1e-9);
    EXPECT_NEAR((*plate)->value(to_grid(placement, Vec3(48.0 + 1.5, 0.0, 1.5))), std::hypot(1.5, 1.5) - 2.0, 1e-9);
    EXPECT_NEAR((*plate)->value(to_grid(placement, Vec3(0.0, -31.0, 0.0))), 1.0, 1e-9);
}

TEST(Bodies, FoldedVeinFollowsItsFold)
{
    const FoldedVeinOptions options;
    const auto vein = make_folded_vein(options);
    ASSERT_TRUE(vein.ok());
    // Over the crest of the fold the vein is centred fold_amplitude above the local plane.
    const double crest = options.fold_wavelength / 4.0;
    const double half = 0.5 * options.thickness;
    const auto at = [&](double z) { return (*vein)->value(to_grid(options.placement, Vec3(crest, 0.0, z))); };
    EXPECT_LT(at(options.fold_amplitude), 0.0);
    EXPECT_LT(at(options.fold_amplitude + half - 0.5), 0.0);
    EXPECT_LT(at(options.fold_amplitude - half + 0.5), 0.0);
    EXPECT_NEAR(at(options.fold_amplitude + half + 0.5), 0.5, 0.05);
    EXPECT_NEAR(at(options.fold_amplitude - half - 0.5), 0.5, 0.05);
    EXPECT_GT(at(0.0), 0.0);
}

TEST(Bodies, MergedLensesAreOneConnectedBody)
{
    const MergedLensesOptions options;
    const auto merged = make_merged_lenses(options);
    ASSERT_TRUE(merged.ok());
    // Every point of the segment between the two lens centres is inside.
    for (int k = 0; k <= 20; ++k) {
        const Vec3 local = -0.5 * options.offset + (k / 20.0) * options.offset;
        EXPECT_LT((*merged)->value(to_grid(options.placement, local)), 0.0) << k;
    }
}

TEST(Bodies, BentLensBendsTowardsTheHangingWall)
{
    const BentLensOptions options;
    const auto bent = make_bent_lens(options);
    ASSERT_TRUE(bent.ok());
    // A point on the arc near the lens' end is inside; the straight continuation is not.
    const double angle = 0.8 * options.semi_arc_length / options.bend_radius;
    const Vec3 on_arc(options.bend_radius * std::sin(angle), 0.0, options.bend_radius * (1.0 - std::cos(angle)));
    EXPECT_LT((*bent)->value(to_grid(options.placement, on_arc)), 0.0);
    EXPECT_GT((*bent)->value(to_grid(options.placement, Vec3(on_arc.x(), 0.0, 0.0))), 0.0);
}

TEST(Bodies, InvalidOptionsAreRejected)
{
    EXPECT_EQ(make_ellipsoidal_lens({.semi_axes = Vec3(75.0, -1.0, 12.0), .placement = {}}).status().code(),
              Errc::invalid_argument);
    FoldedVeinOptions vein;
    vein.thickness = 0.0;
    EXPECT_EQ(make_folded_vein(vein).status().code(), Errc::invalid_argument);
    MergedLensesOptions merged;
    merged.blend = NAN;
    EXPECT_EQ(make_merged_lenses(merged).status().code(), Errc::invalid_argument);
    TabularBodyOptions plate;
    plate.placement.origin.x() = INFINITY;
    EXPECT_EQ(make_thin_steep_tabular(plate).status().code(), Errc::invalid_argument);
    plate = {};
    plate.corner_radius = 40.0;
    EXPECT_EQ(make_thin_steep_tabular(plate).status().code(), Errc::invalid_argument);
    BentLensOptions tight;
    tight.bend_radius = 40.0;  // the arc would pass a half circle
    EXPECT_EQ(make_bent_lens(tight).status().code(), Errc::invalid_argument);
    tight.bend_radius = 8.0;
    tight.semi_arc_length = 5.0;  // thinner radius than the lens
    EXPECT_EQ(make_bent_lens(tight).status().code(), Errc::invalid_argument);
}

// A body that only gives its value: the default gradient is central differences.
class Sphere final : public Body {
public:
    double value(const Vec3& p) const override { return (p - centre_).norm() - 10.0; }
    Eigen::AlignedBox3d bounds() const override
    {
        return {centre_ - Vec3::Constant(11.0), centre_ + Vec3::Constant(11.0)};
    }
    const char* name() const override { return "sphere"; }

private:
    Vec3 centre_ = Placement().origin;
};

TEST(Body, DefaultGradientIsTheCentralDifference)
{
    const Sphere sphere;
    for (const Vec3& offset : {Vec3(10.0, 0.0, 0.0), Vec3(3.0, -4.0, 5.0), Vec3(-0.5, 7.0, -7.5)}) {
        const Vec3 p = Placement().origin + offset;
        EXPECT_LT((sphere.gradient(p) - offset.normalized()).norm(), 1e-6) << offset.transpose();
    }
}

TEST(Body, ProjectionFindsTheNearestPoint)
{
    const Sphere sphere;
    for (const Vec3& offset : {Vec3(25.0, 0.0, 0.0), Vec3(3.0, -4.0, 5.0), Vec3(-0.5, 1.0, -0.25)}) {
        const Vec3 p = Placement().origin + offset;
        const Vec3 foot = project_to_surface(sphere, p);
        EXPECT_LT((foot - (Placement().origin + 10.0 * offset.normalized())).norm(), 1e-6);
        EXPECT_NEAR(distance_to_surface(sphere, p), std::abs(offset.norm() - 10.0), 1e-6);
    }
}

TEST(Body, ProjectionOntoAnEllipsoidIsOrthogonal)
{
    const auto lens = make_ellipsoidal_lens();
    ASSERT_TRUE(lens.ok());
    // Points a few metres off a strongly curved surface: the Newton foot alone
    // is not the nearest point, the tangential search makes it so.
    const Placement placement = EllipsoidLensOptions().placement;
    for (const Vec3& local : {Vec3(70.0, 10.0, 8.0), Vec3(-30.0, 28.0, -2.0), Vec3(10.0, -5.0, 15.0)}) {
        const Vec3 p = to_grid(placement, local);
        const Vec3 foot = project_to_surface(**lens, p);
        EXPECT_NEAR((*lens)->value(foot), 0.0, 1e-6);
        const Vec3 normal = (*lens)->gradient(foot).normalized();
        const Vec3 offset = p - foot;
        EXPECT_LT((offset - offset.dot(normal) * normal).norm(), 1e-6) << local.transpose();
    }
}

}  // namespace
}  // namespace contour::synth
