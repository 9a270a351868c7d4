#include "contour/testdata/multitopo.hpp"

#include "../core/test_support.hpp"
#include "reference_checks.hpp"

#include <gtest/gtest.h>

#include <map>

namespace contour::testdata {
namespace {

// A 2 x 1 rectangle in z = 0, materials 1 (x < 1) and 2 (x > 1), outside 0.
// labelA lies on n x (v1 - v0), n = +z: left of the edge seen from above.
// Edge "2 1 0 2" runs backwards, to check that the side follows the direction.
constexpr std::string_view kTwoMaterials =
    "1\r\n0 0 1 0\r\n6 7\r\n"
    "0 0 0\n1 0 0\n2 0 0\n2 1 0\n1 1 0\n0 1 0\n"
    "0 1 1 0\n2 1 0 2\n2 3 2 0\n3 4 2 0\n4 5 1 0\n5 0 1 0\n1 4 1 2\n";

Vec3 outward_of(const ReferenceSet& set, const Vec3& midpoint)
{
    for (size_t i = 0; i < set.polylines.size(); ++i) {
        const auto& points = set.polylines[i].points;
        for (size_t j = 0; j < set.polylines[i].segment_count(); ++j) {
            if ((0.5 * (points[j] + points[(j + 1) % points.size()]) - midpoint).norm() < 1e-12) {
                return set.outward_in_plane[i][j];
            }
        }
    }
    ADD_FAILURE() << "no segment with midpoint " << midpoint.transpose();
    return Vec3::Zero();
}

TEST(Multitopo, UnionOfMaterialsIsOneClosedLoopPointingAway)
{
    const auto set = parse_multitopo(kTwoMaterials, "two.contour");
    ASSERT_TRUE(set.ok()) << set.status().to_string();
    EXPECT_EQ(set->name, "two");
    ASSERT_EQ(set->polylines.size(), 1u);
    EXPECT_TRUE(set->polylines[0].closed);
    EXPECT_EQ(set->polylines[0].points.size(), 6u) << "the 1|2 interface is not a boundary of the union";
    EXPECT_EQ(outward_of(*set, {0.5, 0, 0}), Vec3(0, -1, 0));
    EXPECT_EQ(outward_of(*set, {1.5, 0, 0}), Vec3(0, -1, 0));
    EXPECT_EQ(outward_of(*set, {2, 0.5, 0}), Vec3(1, 0, 0));
    EXPECT_EQ(outward_of(*set, {0, 0.5, 0}), Vec3(-1, 0, 0));
    expect_well_formed(*set, 1e-12);
    EXPECT_EQ(expect_outward_by_nesting(*set), 0);
}

TEST(Multitopo, OneMaterialIsBoundedByTheInterfaceToo)
{
    const auto right = parse_multitopo(kTwoMaterials, "two.contour", 2);
    ASSERT_TRUE(right.ok()) << right.status().to_string();
    ASSERT_EQ(right->polylines.size(), 1u);
    EXPECT_EQ(right->polylines[0].points.size(), 4u);
    EXPECT_EQ(outward_of(*right, {1, 0.5, 0}), Vec3(-1, 0, 0)) << "towards material 1, outside of 2";
    EXPECT_EQ(outward_of(*right, {1.5, 1, 0}), Vec3(0, 1, 0));

    const auto left = parse_multitopo(kTwoMaterials, "two.contour", 1);
    ASSERT_TRUE(left.ok()) << left.status().to_string();
    EXPECT_EQ(outward_of(*left, {1, 0.5, 0}), Vec3(1, 0, 0));

    EXPECT_EQ(parse_multitopo(kTwoMaterials, "two.contour", 7).status().code(), Errc::parse) << "no such material";
}

TEST(Multitopo, MalformedFilesAreRefusedWithFileAndLine)
{
    const auto message = [](std::string_view text) { return parse_multitopo(text, "bad.contour").status().message(); };
    EXPECT_EQ(message("1\n0 0 1 0\n2 1\n0 0 0\n1 0 0\n0 2 1 0\n"),
              "bad.contour:6: an edge's vertex 2 is outside [0, 1]");
    EXPECT_EQ(message("1\n0 0 1 0\n2 1\n0 0 0\n1 0 0\n0 1 1 1\n"), "bad.contour:6: edge has material 1 on both sides");
    EXPECT_EQ(message("1\n0 0 1 0\n2 1\n0 0 0\n1 0 0\n0 0 1 0\n"), "bad.contour:6: edge joins vertex 0 to itself");
    EXPECT_EQ(message("1\n0 0 1 0\n2 1\n0 0 0\n0 0 0\n0 1 1 0\n"), "bad.contour:6: edge has zero length");
    EXPECT_EQ(message("1\n0 0 0 0\n"), "bad.contour:2: plane normal is zero");
    EXPECT_EQ(message("1\n0 0 1 0\n2 1\n0 0 0\n1 0\n"),
              "bad.contour:6: expected a vertex coordinate, got the end of the file");
    EXPECT_EQ(message("1\n0 0 1 0\n2 1\n0 0 0\n1 nan 0\n"),
              "bad.contour:5: a vertex coordinate is not a finite number: 'nan'");
    EXPECT_EQ(message("1\n0 0 1 0\n2 1\n0 0 0\n1 0 0\n0 1 1 0\nextra\n"),
              "bad.contour:7: unexpected text after the last plane");
    EXPECT_EQ(message("1\n0 0 1 0\n99999999 1\n"), "bad.contour:3: the vertex count 99999999 is outside [0, 12]")
        << "counts are bounded by the text that is left before anything is sized by them";
}

struct MultitopoFile {
    const char* file;
    int planes;
    size_t boundary_edges;  // edges with the outside (label 0) on exactly one side, counted in the file
};

// Shared data: counts, planarity, closedness and the outward directions.
TEST(Multitopo, SharedFilesLoadWithConsistentOutwardDirections)
{
    const auto root = testing::shared_data_dir();
    if (root.empty() || !std::filesystem::is_directory(root / "multitopo"))
        GTEST_SKIP() << "no ../shared/data/multitopo";
    const MultitopoFile files[] = {{"liver.contour", 5, 1014},
                                   {"mousebrain.contour", 6, 899},
                                   {"mug.contour", 5, 1083},
                                   {"ringc.contour", 4, 274}};
    for (const MultitopoFile& expected : files) {
        SCOPED_TRACE(expected.file);
        const auto set = load_multitopo((root / "multitopo" / expected.file).string());
        ASSERT_TRUE(set.ok()) << set.status().to_string();
        EXPECT_EQ(segment_total(*set), expected.boundary_edges);
        std::map<int32_t, int> per_plane;
        for (const int32_t plane : set->plane_index) ++per_plane[plane];
        EXPECT_EQ(static_cast<int>(per_plane.size()), expected.planes) << "every plane cuts the body";
        // The boundary of a solid on a cutting plane is a set of closed curves.
        for (size_t i = 0; i < set->polylines.size(); ++i) {
            EXPECT_TRUE(set->polylines[i].closed) << set->description[i];
        }
        // ringc's plane 1 lies off its stated plane by 4.6e-5 of the set's size (the vertices' own fit too).
        expect_well_formed(*set, 1e-4);
        expect_outward_by_nesting(*set);
    }
}

TEST(Multitopo, SharedFilesPerMaterialAreClosedAndConsistentToo)
{
    const auto root = testing::shared_data_dir();
    if (root.empty() || !std::filesystem::is_directory(root / "multitopo"))
        GTEST_SKIP() << "no ../shared/data/multitopo";
    const auto set = load_multitopo((root / "multitopo" / "liver.contour").string(), 3);
    ASSERT_TRUE(set.ok()) << set.status().to_string();
    expect_well_formed(*set, 1e-4);
    expect_outward_by_nesting(*set);
}

}  // namespace
}  // namespace contour::testdata
