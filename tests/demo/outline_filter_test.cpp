// Lines on the pegs' polygon are drift outline; contacts keep their junction
// with it but lose any outline traced on past it.
#include "contour/demo/outline_filter.hpp"
#include "contour/georef/georeference.hpp"

#include <gtest/gtest.h>

#include "../core/test_support.hpp"

namespace contour {
namespace {

struct Face {
    georef::SketchDescription sketch;
    georef::GeorefResult placement;
};

// A 5 x 5 m face at E 520000 N 6700000, pegs at its corners.
Face face()
{
    Face f;
    f.sketch.sketch_id = 1;
    f.sketch.station = "L1000-XC01";
    f.sketch.kind = georef::SketchKind::face;
    f.sketch.drift = {Vec3(520000.0, 6700000.0, 1000.0), 30.0, 0.0, 2.0, 5.0, 5.0};
    f.placement.frame = georef::sketch_frame(f.sketch).value();
    for (const Vec2& st : {Vec2(-2.5, 0.0), Vec2(2.5, 0.0), Vec2(2.5, 5.0), Vec2(-2.5, 5.0)})
        f.sketch.control_points.push_back({"", Vec2::Zero(), f.placement.frame.to_grid(st)});
    return f;
}

Polyline3 line_through(const Face& f, std::initializer_list<Vec2> st, int64_t id)
{
    Polyline3 line;
    line.id = id;
    for (const Vec2& p : st) line.points.push_back(f.placement.frame.to_grid(p));
    return line;
}

TEST(OutlineFilter, OutlineOutContactsInTailsTrimmed)
{
    const Face f = face();
    const std::vector<Polyline3> lines = {
        line_through(f, {{-2.5, 0.0}, {-2.5, 1.2}, {-2.5, 3.0}}, 1),            // the left wall, between junctions
        line_through(f, {{-2.5, 1.2}, {0.0, 1.6}, {2.5, 2.0}}, 2),              // a contact wall to wall
        line_through(f, {{-2.5, 3.0}, {0.0, 3.4}, {2.5, 3.8}, {2.5, 4.6}}, 3),  // traced on up the right wall
        line_through(f, {{1.0, 4.0}, {1.2, 4.1}}, 4),                           // a stub
    };
    const demo::FilteredLines kept = demo::keep_contacts(lines, f.sketch, f.placement);
    EXPECT_EQ(kept.outline, 1);
    EXPECT_EQ(kept.stubs, 1);
    ASSERT_EQ(kept.contacts.size(), 2u);
    EXPECT_EQ(kept.contacts[0].id, 2);
    EXPECT_EQ(kept.contacts[0].points.size(), 3u);
    EXPECT_EQ(kept.contacts[0].kind, LineKind::contact);
    EXPECT_EQ(kept.contacts[1].id, 3);
    ASSERT_EQ(kept.contacts[1].points.size(), 3u) << "the piece up the right wall is cut at the junction";
    EXPECT_LT((kept.contacts[1].points.back() - f.placement.frame.to_grid({2.5, 3.8})).norm(), 1e-9);
}

TEST(OutlineFilter, AnArcAcrossACornerIsAContactThoughItsVerticesAllLieNearTheOutline)
{
    const Face f = face();
    // From the left wall to the floor, 0.3 m from the corner in the middle; every vertex within 4 cm of a wall.
    const std::vector<Polyline3> lines = {line_through(f, {{-2.5, 0.6}, {-2.47, 0.57}, {-1.9, 0.0}}, 1)};
    const demo::FilteredLines kept = demo::keep_contacts(lines, f.sketch, f.placement);
    EXPECT_EQ(kept.outline, 0);
    ASSERT_EQ(kept.contacts.size(), 1u);
    ASSERT_EQ(kept.contacts[0].points.size(), 2u) << "the 4 cm hook at the wall goes, the rest stays";
    EXPECT_LT((kept.contacts[0].points.back() - f.placement.frame.to_grid({-1.9, 0.0})).norm(), 1e-9);
}

TEST(OutlineFilter, ThePreciseOutlineOfASketchTightensTheTolerance)
{
    const Face f = face();
    // A contact that runs 8 cm under the back for 3 m, then turns down into the face.
    const Polyline3 along_the_back = line_through(f, {{-2.5, 4.92}, {0.5, 4.92}, {1.0, 4.5}}, 2);
    // Alone, nothing shows how closely this sketch's outline follows the pegs: the loose tolerance
    // takes the contact for outline.
    const demo::FilteredLines alone =
        demo::keep_contacts(std::vector<Polyline3>{along_the_back}, f.sketch, f.placement);
    EXPECT_DOUBLE_EQ(alone.tolerance_m, demo::OutlineFilterOptions{}.max_tolerance_m);
    EXPECT_EQ(alone.outline, 1);
    // With the traced outline on the pegs to within a centimetre, the tolerance is the smallest.
    const std::vector<Polyline3> lines = {
        line_through(f, {{-2.5, 0.0}, {-2.51, 2.5}, {-2.5, 4.92}}, 1),  // the left wall, up to the junction
        along_the_back,
    };
    const demo::FilteredLines kept = demo::keep_contacts(lines, f.sketch, f.placement);
    EXPECT_DOUBLE_EQ(kept.tolerance_m, demo::OutlineFilterOptions{}.min_tolerance_m);
    EXPECT_EQ(kept.outline, 1);
    ASSERT_EQ(kept.contacts.size(), 1u);
    EXPECT_EQ(kept.contacts[0].id, 2);
    EXPECT_EQ(kept.contacts[0].points.size(), 3u);
}

TEST(OutlineFilter, ASloppyOutlineKeepsTheToleranceWide)
{
    const Face f = face();
    // The outline drawn 5 cm off the pegs: twice that, 10 cm, is what the sketch needs.
    const std::vector<Polyline3> lines = {line_through(f, {{-2.55, 0.0}, {-2.55, 5.0}}, 1)};
    const demo::FilteredLines kept = demo::keep_contacts(lines, f.sketch, f.placement);
    EXPECT_NEAR(kept.tolerance_m, 0.10, 1e-9);
    EXPECT_EQ(kept.outline, 1);
}

}  // namespace
}  // namespace contour
