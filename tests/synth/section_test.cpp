#include "contour/synth/section.hpp"

#include "../core/test_support.hpp"
#include "contour/synth/bodies.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace contour::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 4a * integral_0^(pi/2) sqrt(1 - e^2 sin^2) by Simpson's rule: exact to ~1e-12 here.
double ellipse_perimeter(double a, double b)
{
    const int n = 2000;
    const double e2 = 1.0 - (b * b) / (a * a);
    const auto integrand = [&](double theta) { return std::sqrt(1.0 - e2 * std::sin(theta) * std::sin(theta)); };
    const double h = 0.5 * kPi / n;
    double sum = integrand(0.0) + integrand(0.5 * kPi);
    for (int k = 1; k < n; ++k) sum += (k % 2 == 1 ? 4.0 : 2.0) * integrand(k * h);
    return 4.0 * a * sum * h / 3.0;
}

// The plane of the lens' strike and dip axes through its centre: the section is
// the ellipse of semi-axes 75 and 25.
SectionPlane principal_plane(const Placement& placement, double half_u, double half_v)
{
    const Eigen::Matrix3d axes = placement_rotation(placement);
    return SectionPlane{placement.origin, axes.col(0), axes.col(1), half_u, half_v, "principal"};
}

Vec2 window_coordinates(const SectionPlane& plane, const Vec3& p)
{
    return {(p - plane.origin).dot(plane.u), (p - plane.origin).dot(plane.v)};
}

class EllipsoidSection : public ::testing::Test {
protected:
    void SetUp() override
    {
        auto lens = make_ellipsoidal_lens(options_);
        ASSERT_TRUE(lens.ok()) << lens.status().to_string();
        lens_ = std::move(lens).value();
    }
    EllipsoidLensOptions options_;
    std::unique_ptr<Body> lens_;
};

TEST_F(EllipsoidSection, CentralPlaneGivesOneClosedLoopOnTheSurface)
{
    const SectionPlane plane = principal_plane(options_.placement, 80.0, 30.0);
    const auto lines = slice_body(*lens_, plane, {.spacing = 1.0, .first_id = 1});
    ASSERT_TRUE(lines.ok()) << lines.status().to_string();
    ASSERT_EQ(lines->size(), 1u);
    const SampledPolyline& loop = lines->front();
    EXPECT_TRUE(loop.line.closed);
    EXPECT_NE(loop.line.points.front(), loop.line.points.back());  // each vertex once
    ASSERT_EQ(loop.true_normals.size(), loop.line.points.size());
    for (size_t k = 0; k < loop.line.points.size(); ++k) {
        const Vec3& p = loop.line.points[k];
        EXPECT_LT(std::abs(lens_->value(p)), 1e-6 * 150.0);
        EXPECT_LT(std::abs((p - plane.origin).dot(plane.normal())), 1e-9);
        EXPECT_NEAR(loop.true_normals[k].norm(), 1.0, 1e-12);
        EXPECT_TRUE(loop.true_normals[k].isApprox(lens_->gradient(p).normalized(), 1e-12));
    }
    const double perimeter = ellipse_perimeter(75.0, 25.0);
    EXPECT_NEAR(loop.line.length(), perimeter, 0.005 * perimeter);
    EXPECT_NEAR(static_cast<double>(loop.line.points.size()), perimeter, 1.0);  // one vertex a metre
}

TEST_F(EllipsoidSection, VerticesAreEvenlySpaced)
{
    for (const double spacing : {0.5, 1.0, 3.0}) {
        const auto lines = slice_body(*lens_, principal_plane(options_.placement, 80.0, 30.0), {.spacing = spacing});
        ASSERT_TRUE(lines.ok());
        ASSERT_EQ(lines->size(), 1u);
        const auto& points = lines->front().line.points;
        for (size_t k = 0; k < points.size(); ++k) {
            const double segment = (points[(k + 1) % points.size()] - points[k]).norm();
            EXPECT_GT(segment, 0.9 * spacing) << "spacing " << spacing;
            EXPECT_LT(segment, 1.1 * spacing) << "spacing " << spacing;
        }
    }
}

TEST_F(EllipsoidSection, BodyIsOnTheLeft)
{
    const SectionPlane plane = principal_plane(options_.placement, 80.0, 30.0);
    const auto lines = slice_body(*lens_, plane);
    ASSERT_TRUE(lines.ok());
    const SampledPolyline& loop = lines->front();
    // Counter-clockwise in window coordinates, outward normals on the right.
    double twice_area = 0.0;
    const size_t n = loop.line.points.size();
    for (size_t k = 0; k < n; ++k) {
        const Vec2 a = window_coordinates(plane, loop.line.points[k]);
        const Vec2 b = window_coordinates(plane, loop.line.points[(k + 1) % n]);
        twice_area += a.x() * b.y() - a.y() * b.x();
        const Vec3 direction = loop.line.points[(k + 1) % n] - loop.line.points[k];
        EXPECT_GT(loop.true_normals[k].dot(direction.cross(plane.normal())), 0.0);
    }
    EXPECT_NEAR(0.5 * twice_area, kPi * 75.0 * 25.0, 0.01 * kPi * 75.0 * 25.0);
}

TEST_F(EllipsoidSection, ClippedWindowGivesOpenArcsEndingOnItsBorder)
{
    const SectionPlane plane = principal_plane(options_.placement, 40.0, 30.0);
    const auto lines = slice_body(*lens_, plane);
    ASSERT_TRUE(lines.ok());
    ASSERT_EQ(lines->size(), 2u);
    for (const SampledPolyline& arc : *lines) {
        EXPECT_FALSE(arc.line.closed);
        for (const Vec3& end : {arc.line.points.front(), arc.line.points.back()}) {
            const Vec2 st = window_coordinates(plane, end);
            EXPECT_NEAR(std::abs(st.x()), 40.0, 1e-9);  // the ellipse leaves through the sides |s| = 40
            EXPECT_LT(std::abs(lens_->value(end)), 1e-6 * 150.0);
        }
        for (const Vec3& p : arc.line.points) {
            const Vec2 st = window_coordinates(plane, p);
            EXPECT_LE(std::abs(st.x()), 40.0 + 1e-9);
            EXPECT_LE(std::abs(st.y()), 30.0 + 1e-9);
        }
        // Each arc is one side of the ellipse, ~ half the clipped perimeter.
        const double t_end = 25.0 * std::sqrt(1.0 - (40.0 / 75.0) * (40.0 / 75.0));
        EXPECT_NEAR(std::abs(window_coordinates(plane, arc.line.points.front()).y()), t_end, 1e-6);
    }
}

TEST_F(EllipsoidSection, IdsAndProvenanceAreAsAsked)
{
    const SectionPlane plane = principal_plane(options_.placement, 40.0, 30.0);
    const auto lines = slice_body(*lens_, plane, {.spacing = 1.0, .first_id = 42, .sketch_id = 7, .station = "XC09"});
    ASSERT_TRUE(lines.ok());
    ASSERT_EQ(lines->size(), 2u);
    for (size_t k = 0; k < lines->size(); ++k) {
        const Polyline3& line = (*lines)[k].line;
        EXPECT_EQ(line.id, 42 + static_cast<int64_t>(k));
        EXPECT_EQ(line.kind, LineKind::contact);
        EXPECT_EQ(line.provenance.sketch_id, 7);
        EXPECT_EQ(line.provenance.station, "XC09");
        EXPECT_EQ((*lines)[k].plane.name, "principal");
    }
}

TEST_F(EllipsoidSection, WindowsMissingTheSurfaceGiveNothing)
{
    // Entirely inside the lens, and entirely beside it.
    EXPECT_TRUE(slice_body(*lens_, principal_plane(options_.placement, 10.0, 5.0))->empty());
    SectionPlane beside = principal_plane(options_.placement, 10.0, 10.0);
    beside.origin += 30.0 * beside.normal();
    EXPECT_TRUE(slice_body(*lens_, beside)->empty());
}

TEST_F(EllipsoidSection, SectionIsTheSameAtTheGridOriginAndAtTheMineOrigin)
{
    // The same lens placed at (0, 0, 0) and at N 6 700 000: identical sections
    // relative to the origin, so nothing passes through single precision.
    EllipsoidLensOptions at_zero = options_;
    at_zero.placement.origin = Vec3::Zero();
    const auto near_lens = make_ellipsoidal_lens(at_zero);
    ASSERT_TRUE(near_lens.ok());
    const auto far_lines = slice_body(*lens_, principal_plane(options_.placement, 80.0, 30.0));
    const auto near_lines = slice_body(**near_lens, principal_plane(at_zero.placement, 80.0, 30.0));
    ASSERT_TRUE(far_lines.ok() && near_lines.ok());
    ASSERT_EQ(far_lines->size(), 1u);
    ASSERT_EQ(near_lines->size(), 1u);
    const auto& far = far_lines->front().line.points;
    const auto& near = near_lines->front().line.points;
    ASSERT_EQ(far.size(), near.size());
    for (size_t k = 0; k < far.size(); ++k) {
        EXPECT_LT(((far[k] - options_.placement.origin) - near[k]).norm(), 1e-6);
        EXPECT_LT(std::abs(lens_->value(far[k])), 1e-7);  // float32 would be off by decimetres here
    }
}

TEST_F(EllipsoidSection, InvalidInputIsRejected)
{
    const SectionPlane good = principal_plane(options_.placement, 40.0, 30.0);
    EXPECT_EQ(slice_body(*lens_, good, {.spacing = 0.0}).status().code(), Errc::invalid_argument);
    EXPECT_EQ(slice_body(*lens_, good, {.spacing = NAN}).status().code(), Errc::invalid_argument);
    SectionPlane skew = good;
    skew.v = (good.v + 0.1 * good.u).normalized();
    EXPECT_EQ(slice_body(*lens_, skew).status().code(), Errc::invalid_argument);
    SectionPlane flat = good;
    flat.half_v = 0.0;
    EXPECT_EQ(slice_body(*lens_, flat).status().code(), Errc::invalid_argument);
    SectionPlane nowhere = good;
    nowhere.origin.x() = NAN;
    EXPECT_EQ(slice_body(*lens_, nowhere).status().code(), Errc::invalid_argument);
    EXPECT_EQ(slice_body(*lens_, good, {.spacing = 1e-4}).status().code(), Errc::out_of_memory);
}

TEST_F(EllipsoidSection, SlicePlanesNumbersAcrossPlanes)
{
    const std::vector<SectionPlane> planes{principal_plane(options_.placement, 40.0, 30.0),
                                           principal_plane(options_.placement, 10.0, 5.0),
                                           principal_plane(options_.placement, 80.0, 30.0)};
    const auto lines = slice_planes(*lens_, planes, {.spacing = 1.0, .first_id = 100});
    ASSERT_TRUE(lines.ok());
    ASSERT_EQ(lines->size(), 3u);  // two arcs, nothing, one loop
    const int64_t expected_sketch[] = {0, 0, 2};
    for (size_t k = 0; k < 3; ++k) {
        EXPECT_EQ((*lines)[k].line.id, 100 + static_cast<int64_t>(k));
        EXPECT_EQ((*lines)[k].line.provenance.sketch_id, expected_sketch[k]);
        EXPECT_EQ((*lines)[k].line.provenance.station, "principal");
    }
}

}  // namespace
}  // namespace contour::synth
