#include "contour/model/constraints.hpp"

#include "../core/test_support.hpp"
#include "analytic_ellipsoid.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace contour {
namespace {

// A straight open polyline along x with normals along +y.
OrientedPolyline straight_line(int64_t id, const Vec3& start, double length, int vertices, const Vec3& normal)
{
    OrientedPolyline line;
    line.line.id = id;
    for (int i = 0; i < vertices; ++i) {
        line.line.points.push_back(start + Vec3(length * i / (vertices - 1), 0, 0));
        line.normals.push_back(normal);
    }
    return line;
}

ModelFrame frame_with(double spacing, double offset, double merge_radius)
{
    ModelFrame frame;
    frame.spacing = spacing;
    frame.offset = offset;
    frame.merge_radius = merge_radius;
    frame.coarsest_cell = 10;
    return frame;
}

size_t count_kind(const ConstraintSet& set, ConstraintKind kind)
{
    size_t n = 0;
    for (const Constraint& c : set.constraints) n += c.key.kind == kind;
    return n;
}

TEST(Constraints, FrameIsCentredAndScaledFromTheData)
{
    const testing::Ellipsoid body{Vec3(520000, 6700000, 1000), Vec3(75, 25, 12)};
    const auto sections = testing::mine_sections(body, 12, 15, 120);
    auto frame = make_model_frame(sections, {});
    ASSERT_TRUE(frame.ok()) << frame.status().to_string();
    EXPECT_LT((frame->origin - body.centre).norm(), 1.0);  // the sections are symmetric about the centre
    Eigen::AlignedBox3d box;
    for (const auto& s : sections)
        for (const Vec3& p : s.line.points) box.extend(p);
    const double diagonal = box.diagonal().norm();
    EXPECT_NEAR(frame->scale, 2 / diagonal, 1e-12);
    EXPECT_NEAR(frame->spacing, diagonal / 100, 1e-9);
    EXPECT_NEAR(frame->offset, diagonal / 600, 1e-9);
    EXPECT_NEAR(frame->merge_radius, 0.5 * frame->spacing, 1e-12);
    // Local coordinates of mine-grid points are small and exact to well below a millimetre.
    const Vec3 p = sections.front().line.points.front();
    EXPECT_LT(frame->to_local(p).norm(), 1.5);
    EXPECT_LT((frame->to_world(frame->to_local(p)) - p).norm(), 1e-8);
}

bool same_frame(const ModelFrame& a, const ModelFrame& b)
{
    return a.origin == b.origin && a.scale == b.scale && a.spacing == b.spacing && a.offset == b.offset &&
           a.merge_radius == b.merge_radius && a.coarsest_cell == b.coarsest_cell;
}

TEST(Constraints, AStableFrameStaysWhileDataArrivesWithinTheBody)
{
    const testing::Ellipsoid body{Vec3(520000, 6700000, 1000), Vec3(75, 25, 12)};
    const auto all = testing::mine_sections(body, 12, 15, 120);
    // Without the cross-cut 7.5 m east of the centre: the levels still span the same box.
    std::vector<OrientedPolyline> fewer;
    for (const OrientedPolyline& s : all)
        if (std::abs(s.line.points.front().x() - (body.centre.x() + 7.5)) > 1e-6) fewer.push_back(s);
    ASSERT_EQ(fewer.size() + 1, all.size());

    ConstraintOptions stable;
    stable.stable_frame = true;
    auto frame = make_model_frame(all, stable);
    auto before = make_model_frame(fewer, stable);
    ASSERT_TRUE(frame.ok() && before.ok());
    EXPECT_TRUE(same_frame(*frame, *before));
    // The centroid frame moves with the data.
    EXPECT_FALSE(same_frame(*make_model_frame(all, {}), *make_model_frame(fewer, {})));

    // Within 9 % of the fractions of the true diagonal; local coordinates stay small.
    Eigen::AlignedBox3d box;
    for (const auto& s : all)
        for (const Vec3& p : s.line.points) box.extend(p);
    const double diagonal = box.diagonal().norm();
    EXPECT_NEAR(frame->spacing / (diagonal / 100), 1, 0.091);
    EXPECT_NEAR(frame->offset / (diagonal / 600), 1, 0.091);
    EXPECT_NEAR(frame->scale * frame->spacing, 2.0 / 100, 1e-15);
    EXPECT_LE((frame->origin - box.center()).cwiseAbs().maxCoeff(), 0.25 * 2 / frame->scale);
    for (const auto& s : all)
        for (const Vec3& p : s.line.points) ASSERT_LT(frame->to_local(p).norm(), 2.5);
}

TEST(Constraints, ExplicitDistancesOverrideTheFractions)
{
    ConstraintOptions options;
    options.spacing = 2;
    options.offset = 0.25;
    options.merge_fraction = 0.1;
    options.normalize_scale = false;
    const auto frame = make_model_frame(std::vector{straight_line(1, Vec3::Zero(), 100, 3, Vec3::UnitY())}, options);
    ASSERT_TRUE(frame.ok());
    EXPECT_EQ(frame->scale, 1);
    EXPECT_EQ(frame->spacing, 2);
    EXPECT_EQ(frame->offset, 0.25);
    EXPECT_NEAR(frame->merge_radius, 0.2, 1e-15);
}

TEST(Constraints, ResamplesAtTheSpacingAndOffsetsAlongTheNormals)
{
    const std::vector<OrientedPolyline> lines = {straight_line(7, Vec3(0, 0, 0), 10, 3, Vec3(0, 2, 0))};
    const ModelFrame frame = frame_with(1.0, 0.2, 0.1);
    auto set = make_constraints(lines, frame);
    ASSERT_TRUE(set.ok()) << set.status().to_string();
    // Two segments of 5 m at 1 m: 11 samples, each with an outside and an inside point.
    EXPECT_EQ(count_kind(*set, ConstraintKind::on_surface), 11u);
    EXPECT_EQ(count_kind(*set, ConstraintKind::outside), 11u);
    EXPECT_EQ(count_kind(*set, ConstraintKind::inside), 11u);
    for (const Constraint& c : set->constraints) {
        const double x = c.position.x();
        EXPECT_NEAR(x, std::round(x), 1e-12);
        EXPECT_EQ(c.key.polyline_id, 7);
        switch (c.key.kind) {
            case ConstraintKind::on_surface:
                EXPECT_EQ(c.value, 0);
                EXPECT_EQ(c.position.y(), 0);
                break;
            case ConstraintKind::outside:
                EXPECT_EQ(c.value, 0.2);
                EXPECT_NEAR(c.position.y(), 0.2, 1e-15);  // normals are normalised
                break;
            case ConstraintKind::inside:
                EXPECT_EQ(c.value, -0.2);
                EXPECT_NEAR(c.position.y(), -0.2, 1e-15);
                break;
        }
    }
}

TEST(Constraints, ClosedPolylinesSampleTheClosingSegment)
{
    testing::Ellipsoid body{Vec3::Zero(), Vec3(10, 10, 10)};
    const auto section = testing::ellipsoid_section(body, 2, 0, 8, 1);  // an octagon of side ~7.65 m
    auto set = make_constraints(section, frame_with(1.0, 0.1, 0.0));
    ASSERT_TRUE(set.ok());
    // 8 segments of ceil(7.65) = 8 pieces each; a closed line repeats no vertex.
    EXPECT_EQ(count_kind(*set, ConstraintKind::on_surface), 64u);
    for (const Constraint& c : set->constraints) {
        if (c.key.kind == ConstraintKind::outside) {
            EXPECT_GT(c.position.norm(), 9.0);
        }
    }
}

TEST(Constraints, NearDuplicatesMergeAndEarlierDataWins)
{
    const OrientedPolyline first = straight_line(1, Vec3(0, 0, 0), 10, 11, Vec3::UnitY());
    OrientedPolyline second = straight_line(2, Vec3(0, 0.05, 0), 10, 11, Vec3::UnitY());
    const ModelFrame frame = frame_with(1.0, 0.3, 0.2);
    auto set = make_constraints(std::vector{first, second}, frame);
    ASSERT_TRUE(set.ok());
    EXPECT_EQ(set->stats.samples, 22u);
    EXPECT_EQ(set->stats.merged, 11u);
    for (const Constraint& c : set->constraints) EXPECT_EQ(c.key.polyline_id, 1) << c.position.transpose();

    // Exact duplicates merge even with a zero merge radius.
    auto exact = make_constraints(std::vector{first, first}, frame_with(1.0, 0.3, 0.0));
    ASSERT_FALSE(exact.ok());  // same id twice is refused first...
    second = first;
    second.line.id = 2;
    exact = make_constraints(std::vector{first, second}, frame_with(1.0, 0.3, 0.0));
    ASSERT_TRUE(exact.ok());
    EXPECT_EQ(exact->stats.merged, 11u);
}

TEST(Constraints, OffsetsShortenWhereAnotherSurfaceIsNearerThanEps)
{
    // Two sheets 0.5 m apart facing each other's backs (a thin body): eps = 0.4 would put the inside
    // point of one next to the other sheet, so it is halved.
    const OrientedPolyline bottom = straight_line(1, Vec3(0, 0, 0), 10, 11, Vec3(0, -1, 0));
    const OrientedPolyline top = straight_line(2, Vec3(0, 0.5, 0), 10, 11, Vec3(0, 1, 0));
    auto set = make_constraints(std::vector{bottom, top}, frame_with(1.0, 0.4, 0.1));
    ASSERT_TRUE(set.ok());
    EXPECT_EQ(set->stats.offsets_shortened, 22u);
    EXPECT_EQ(set->stats.offsets_dropped, 0u);
    for (const Constraint& c : set->constraints) {
        if (c.key.kind == ConstraintKind::inside) {
            EXPECT_EQ(c.value, -0.2);
            EXPECT_NEAR(c.position.y(), 0.25, 0.25 - 1e-9);  // strictly between the sheets
        }
        if (c.key.kind == ConstraintKind::outside) {
            EXPECT_EQ(c.value, 0.4);
        }
    }
}

TEST(Constraints, AppendingPolylinesKeepsEarlierConstraints)
{
    const testing::Ellipsoid body{Vec3(520000, 6700000, 1000), Vec3(75, 25, 12)};
    const auto sections = testing::mine_sections(body, 12, 15, 120);
    const auto frame = make_model_frame(sections, {});
    ASSERT_TRUE(frame.ok());
    const std::span<const OrientedPolyline> all(sections);
    auto before = make_constraints(all.first(sections.size() - 2), *frame);
    auto after = make_constraints(all, *frame);
    ASSERT_TRUE(before.ok() && after.ok());
    ASSERT_GT(after->constraints.size(), before->constraints.size());
    for (size_t i = 0; i < before->constraints.size(); ++i) {
        ASSERT_EQ(before->constraints[i].key, after->constraints[i].key);
        ASSERT_EQ(before->constraints[i].position, after->constraints[i].position);
    }
}

TEST(Constraints, BadInputIsRefusedWithItsLocation)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const ModelFrame frame = frame_with(1, 0.1, 0.1);
    auto with = [](auto change) {
        OrientedPolyline line = straight_line(5, Vec3::Zero(), 10, 4, Vec3::UnitY());
        change(line);
        return std::vector{line};
    };
    struct Case {
        std::vector<OrientedPolyline> lines;
        const char* message;
    };
    const Case cases[] = {
        {with([&](OrientedPolyline& l) { l.line.points[2].y() = nan; }),
         "polyline 5 vertex 2: coordinate is not finite"},
        {with([&](OrientedPolyline& l) { l.normals[1].z() = INFINITY; }), "polyline 5 vertex 1: normal is not finite"},
        {with([&](OrientedPolyline& l) { l.normals[3].setZero(); }), "polyline 5 vertex 3: normal has zero length"},
        {with([&](OrientedPolyline& l) { l.normals.pop_back(); }), "polyline 5 has 4 vertices but 3 normals"},
        {with([&](OrientedPolyline& l) { l.line.points.clear(), l.normals.clear(); }), "polyline 5 has no vertices"},
    };
    for (const Case& c : cases) {
        auto set = make_constraints(c.lines, frame);
        ASSERT_FALSE(set.ok());
        EXPECT_EQ(set.status().code(), Errc::invalid_argument);
        EXPECT_EQ(set.status().message(), c.message);
        EXPECT_EQ(make_model_frame(c.lines, {}).status().code(), Errc::invalid_argument);
    }
    const auto line = straight_line(5, Vec3::Zero(), 10, 4, Vec3::UnitY());
    auto twice = make_constraints(std::vector{line, line}, frame);
    EXPECT_EQ(twice.status().code(), Errc::invalid_argument);
    EXPECT_EQ(twice.status().message(), "polyline id 5 appears more than once");

    ConstraintOptions bad;
    bad.spacing = -1;
    EXPECT_EQ(make_model_frame(std::vector{line}, bad).status().code(), Errc::invalid_argument);
    bad = {};
    bad.merge_fraction = 1;
    EXPECT_EQ(make_model_frame(std::vector{line}, bad).status().code(), Errc::invalid_argument);
    EXPECT_EQ(make_model_frame({}, {}).status().code(), Errc::degenerate);
    const OrientedPolyline point = straight_line(6, Vec3(1, 1, 1), 0, 2, Vec3::UnitY());
    EXPECT_EQ(make_model_frame(std::vector{point}, {}).status().code(), Errc::degenerate);
}

TEST(Constraints, TooFineASpacingIsRefusedBeforeAllocating)
{
    const auto line = straight_line(1, Vec3::Zero(), 1000, 2, Vec3::UnitY());
    auto set = make_constraints(std::vector{line}, frame_with(1e-6, 1e-7, 0));
    ASSERT_FALSE(set.ok());
    EXPECT_EQ(set.status().code(), Errc::out_of_memory);
}

}  // namespace
}  // namespace contour
