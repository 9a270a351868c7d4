// The Hermite-Birkhoff RBF (hermite_rbf.hpp): its kernel derivatives, its
// constraints, the surfaces it recovers, mine-grid coordinates, refusals.
#include "hermite_rbf.hpp"

#include "../core/test_support.hpp"
#include "analytic_ellipsoid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace contour {
namespace {

using model_detail::HermiteOptions;
using model_detail::HermiteRbf;

struct OrientedPoints {
    std::vector<Vec3> points, normals;
};

// The ellipsoid's sections as a mine maps them, every `stride`-th vertex.
OrientedPoints ellipsoid_points(const testing::Ellipsoid& body, int vertices, size_t stride = 1)
{
    OrientedPoints out;
    for (const OrientedPolyline& section : testing::mine_sections(body, 12, 15, vertices))
        for (size_t i = 0; i < section.line.points.size(); i += stride) {
            out.points.push_back(section.line.points[i]);
            out.normals.push_back(section.normals[i]);
        }
    return out;
}

TEST(HermiteKernel, DerivativesMatchFiniteDifferences)
{
    const double h = 1e-5;
    for (const Vec3& d : {Vec3(0.3, -0.2, 0.7), Vec3(-1.5, 0.1, 0.02), Vec3(1e-3, 2e-3, -1e-3), Vec3(2, 2, -3)}) {
        const Vec3 gradient = model_detail::hermite_phi_gradient(d);
        const Eigen::Matrix3d hessian = model_detail::hermite_phi_hessian(d);
        const double scale = std::max(1.0, d.norm() * d.norm());
        for (int k = 0; k < 3; ++k) {
            const Vec3 e = h * Vec3::Unit(k);
            const double numeric =
                (model_detail::hermite_phi(d + e) - model_detail::hermite_phi(d - e)) / (2 * h);
            EXPECT_NEAR(gradient[k], numeric, 1e-7 * scale) << "d = " << d.transpose() << ", axis " << k;
            const Vec3 column =
                (model_detail::hermite_phi_gradient(d + e) - model_detail::hermite_phi_gradient(d - e)) / (2 * h);
            for (int m = 0; m < 3; ++m)
                EXPECT_NEAR(hessian(m, k), column[m], 1e-6 * scale) << "d = " << d.transpose() << ", (" << m << ", " << k << ")";
        }
        EXPECT_TRUE(hessian.isApprox(hessian.transpose()));
    }
    // phi is C2 at the centre: value, gradient and Hessian vanish there.
    EXPECT_EQ(model_detail::hermite_phi(Vec3::Zero()), 0.0);
    EXPECT_EQ(model_detail::hermite_phi_gradient(Vec3::Zero()).norm(), 0.0);
    EXPECT_EQ(model_detail::hermite_phi_hessian(Vec3::Zero()).norm(), 0.0);
    EXPECT_LT(model_detail::hermite_phi_hessian(Vec3(1e-9, 0, 0)).norm(), 1e-8);
}

TEST(HermiteRbf, InterpolatesItsValuesAndGradients)
{
    const testing::Ellipsoid body;
    const OrientedPoints data = ellipsoid_points(body, 24);
    ASSERT_GT(data.points.size(), 200u);
    ASSERT_LT(data.points.size(), 600u);
    Result<HermiteRbf> rbf = HermiteRbf::fit(data.points, data.normals);
    ASSERT_TRUE(rbf.ok()) << rbf.status().to_string();
    EXPECT_EQ(rbf->unknowns(), 4 * data.points.size() + 4);
    const double diagonal = body.diagonal();
    for (size_t i = 0; i < data.points.size(); ++i) {
        EXPECT_LE(std::abs(rbf->value(data.points[i])), 1e-8 * diagonal) << i;
        EXPECT_LE((rbf->gradient(data.points[i]) - data.normals[i].normalized()).norm(), 1e-8) << i;
    }
}

TEST(HermiteRbf, GradientIsTheDerivativeOfTheValue)
{
    const testing::Ellipsoid body;
    const OrientedPoints data = ellipsoid_points(body, 16);
    Result<HermiteRbf> rbf = HermiteRbf::fit(data.points, data.normals);
    ASSERT_TRUE(rbf.ok()) << rbf.status().to_string();
    const double h = 1e-4;  // metres
    for (const Vec3& p : testing::near_surface_points(body, 20, 3.0)) {
        const Vec3 gradient = rbf->gradient(p);
        for (int k = 0; k < 3; ++k) {
            const Vec3 e = h * Vec3::Unit(k);
            EXPECT_NEAR(gradient[k], (rbf->value(p + e) - rbf->value(p - e)) / (2 * h), 1e-6) << p.transpose();
        }
    }
}

TEST(HermiteRbf, OnePointGivesThePlaneThroughItAlongItsNormal)
{
    const Vec3 point(3, -2, 5), normal = Vec3(1, 2, 2) / 3;
    Result<HermiteRbf> rbf = HermiteRbf::fit(std::vector{point}, std::vector{normal});
    ASSERT_TRUE(rbf.ok()) << rbf.status().to_string();
    for (const Vec3& q : {Vec3(0, 0, 0), Vec3(10, 4, -7), Vec3(3, -2, 6)})
        EXPECT_NEAR(rbf->value(q), normal.dot(q - point), 1e-12);
}

// Collinear points are no singular input here, unlike for the off-surface method (their constraints
// lie in one plane, which DenseRbf refuses): the gradients fix the linear polynomial off the line.
TEST(HermiteRbf, CollinearPointsWithNormalsGiveTheirPlane)
{
    std::vector<Vec3> points, normals;
    for (int i = 0; i < 12; ++i) {
        points.emplace_back(520000 + 3.0 * i, 7000000 + 1.5 * i, 1000);
        normals.emplace_back(0, 0, 1);
    }
    Result<HermiteRbf> rbf = HermiteRbf::fit(points, normals);
    ASSERT_TRUE(rbf.ok()) << rbf.status().to_string();
    for (const Vec3& q : {Vec3(520010, 7000020, 1003), Vec3(519990, 6999990, 995), Vec3(520040, 7000000, 1000.5)})
        EXPECT_NEAR(rbf->value(q), q.z() - 1000, 1e-9) << q.transpose();
}

TEST(HermiteRbf, RecoversASphere)
{
    const double radius = 10;
    std::vector<Vec3> points, normals;
    for (const Vec3& d : testing::sphere_directions(150)) {
        points.push_back(radius * d);
        normals.push_back(d);
    }
    Result<HermiteRbf> rbf = HermiteRbf::fit(points, normals);
    ASSERT_TRUE(rbf.ok()) << rbf.status().to_string();
    const testing::Ellipsoid sphere{Vec3::Zero(), Vec3(radius, radius, radius)};
    const testing::SurfaceError error = testing::radial_surface_error(*rbf, sphere, 500);
    std::printf("sphere, 150 points: max %.2e, RMS %.2e of the radius\n", error.max / radius, error.rms / radius);
    EXPECT_EQ(error.missed, 0);
    // Measured 7.3e-6 and 2.5e-6 of the radius, points ~1.5 m apart on a 10 m sphere.
    EXPECT_LE(error.max, 2e-5 * radius);
    EXPECT_LE(error.rms, 1e-5 * radius);
    // Inside negative, outside positive, far from the data too: no spurious sheet.
    EXPECT_LT(rbf->value(Vec3::Zero()), 0);
    EXPECT_GT(rbf->value(Vec3(3 * radius, 0, 0)), 0);
}

TEST(HermiteRbf, RecoversAnEllipsoidSampledLikeAMine)
{
    const testing::Ellipsoid body;
    const OrientedPoints data = ellipsoid_points(body, 32);
    Result<HermiteRbf> rbf = HermiteRbf::fit(data.points, data.normals);
    ASSERT_TRUE(rbf.ok()) << rbf.status().to_string();
    const testing::SurfaceError error = testing::radial_surface_error(*rbf, body, 2000);
    std::printf("ellipsoid, %zu points: max %.3f %%, RMS %.4f %% of the diagonal, rcond %.2e\n", data.points.size(),
                100 * error.max / body.diagonal(), 100 * error.rms / body.diagonal(), rbf->rcond());
    // Within the bar (2 %, RMS 0.5 %); measured 1.16 % and 0.055 % (radial: an upper bound).
    EXPECT_EQ(error.missed, 0);
    EXPECT_LE(error.max, 0.015 * body.diagonal());
    EXPECT_LE(error.rms, 0.001 * body.diagonal());
}

TEST(HermiteRbf, MineGridCoordinatesGiveTheSameSurface)
{
    const testing::Ellipsoid at_origin;
    testing::Ellipsoid in_mine = at_origin;
    in_mine.centre = Vec3(520000, 7000000, 1000);
    const OrientedPoints local = ellipsoid_points(at_origin, 20), mine = ellipsoid_points(in_mine, 20);
    Result<HermiteRbf> a = HermiteRbf::fit(local.points, local.normals);
    Result<HermiteRbf> b = HermiteRbf::fit(mine.points, mine.normals);
    ASSERT_TRUE(a.ok()) << a.status().to_string();
    ASSERT_TRUE(b.ok()) << b.status().to_string();
    // The points themselves differ by the rounding of 7e6 (1e-9 m): the fields agree to about that.
    for (const Vec3& p : testing::near_surface_points(at_origin, 50, 2.0)) {
        EXPECT_NEAR(a->value(p), b->value(p + in_mine.centre), 1e-6) << p.transpose();
        EXPECT_LT((a->gradient(p) - b->gradient(p + in_mine.centre)).norm(), 1e-6) << p.transpose();
    }
}

TEST(HermiteRbf, GradientMagnitudeScalesTheFieldWithoutMovingTheSurface)
{
    const testing::Ellipsoid body;
    const OrientedPoints data = ellipsoid_points(body, 16);
    HermiteOptions steep;
    steep.gradient_magnitude = 10;
    Result<HermiteRbf> unit = HermiteRbf::fit(data.points, data.normals);
    Result<HermiteRbf> scaled = HermiteRbf::fit(data.points, data.normals, steep);
    ASSERT_TRUE(unit.ok()) << unit.status().to_string();
    ASSERT_TRUE(scaled.ok()) << scaled.status().to_string();
    for (const Vec3& p : testing::near_surface_points(body, 30, 4.0))
        EXPECT_NEAR(scaled->value(p), 10 * unit->value(p), 1e-8 * std::abs(10 * unit->value(p)) + 1e-9);
}

TEST(HermiteRbf, DuplicatePointsWithOppositeNormalsAreRefused)
{
    const testing::Ellipsoid body;
    OrientedPoints data = ellipsoid_points(body, 12);
    data.points.push_back(data.points[5]);
    data.normals.push_back(-data.normals[5]);
    Result<HermiteRbf> rbf = HermiteRbf::fit(data.points, data.normals);
    ASSERT_FALSE(rbf.ok());
    EXPECT_EQ(rbf.status().code(), Errc::numerical);
    EXPECT_NE(rbf.status().message().find("singular"), std::string::npos) << rbf.status().to_string();
}

TEST(HermiteRbf, NearDuplicatePointsAreRefusedNotSolvedBadly)
{
    const testing::Ellipsoid body;
    OrientedPoints data = ellipsoid_points(body, 12);
    // A micrometre apart with opposite normals: a gradient of 2e6 between them, no surface to trust.
    data.points.push_back(data.points[5] + Vec3(1e-6, 0, 0));
    data.normals.push_back(-data.normals[5]);
    Result<HermiteRbf> rbf = HermiteRbf::fit(data.points, data.normals);
    ASSERT_FALSE(rbf.ok());
    EXPECT_EQ(rbf.status().code(), Errc::numerical) << rbf.status().to_string();
}

TEST(HermiteRbf, InvalidInputIsRefused)
{
    const std::vector<Vec3> points{Vec3(0, 0, 0), Vec3(1, 0, 0)};
    EXPECT_EQ(HermiteRbf::fit(points, std::vector{Vec3(0, 0, 1)}).status().code(), Errc::invalid_argument);
    EXPECT_EQ(HermiteRbf::fit({}, {}).status().code(), Errc::invalid_argument);
    EXPECT_EQ(HermiteRbf::fit(points, std::vector<Vec3>{Vec3(0, 0, 1), Vec3::Zero()}).status().code(),
              Errc::invalid_argument);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(HermiteRbf::fit(points, std::vector{Vec3(0, 0, 1), Vec3(nan, 0, 1)}).status().code(),
              Errc::invalid_argument);
    HermiteOptions small;
    small.max_points = 1;
    EXPECT_EQ(HermiteRbf::fit(points, std::vector{Vec3(0, 0, 1), Vec3(0, 0, 1)}, small).status().code(),
              Errc::out_of_memory);
    HermiteOptions flat;
    flat.gradient_magnitude = 0;
    EXPECT_EQ(HermiteRbf::fit(points, std::vector{Vec3(0, 0, 1), Vec3(0, 0, 1)}, flat).status().code(),
              Errc::invalid_argument);
}

}  // namespace
}  // namespace contour
