#include "contour/testdata/csl.hpp"

#include "../core/test_support.hpp"
#include "reference_checks.hpp"

#include <gtest/gtest.h>

namespace contour::testdata {
namespace {

// Plane z = 1: an outer square (0..4) counter-clockwise seen from +z, a hole
// (1..2) inside it, and a second outer square (10..11) given clockwise, against
// the format's stated winding: outward must follow the geometry, not the winding.
constexpr std::string_view kSquares =
    "CSLC\n1 2\n\n"
    "1 12 3 0 0 1 -1\n\n"
    "0 0 1\n4 0 1\n4 4 1\n0 4 1\n"
    "1 1 1\n1 2 1\n2 2 1\n2 1 1\n"
    "10 10 1\n10 11 1\n11 11 1\n11 10 1\n\n"
    "4 1 0 1 2 3\n4h0 1 4 5 6 7\n4 1 8 9 10 11\n";

TEST(Csl, OuterLoopsPointAwayAndHolesInward)
{
    const auto set = parse_csl(kSquares, "squares.csl");
    ASSERT_TRUE(set.ok()) << set.status().to_string();
    ASSERT_EQ(set->polylines.size(), 3u);
    for (const Polyline3& loop : set->polylines) EXPECT_TRUE(loop.closed);
    EXPECT_EQ(set->outward_in_plane[0][0], Vec3(0, -1, 0)) << "bottom edge of the outer square";
    EXPECT_EQ(set->outward_in_plane[1][0], Vec3(1, 0, 0)) << "left edge of the hole points into it";
    EXPECT_EQ(set->outward_in_plane[2][0], Vec3(-1, 0, 0)) << "clockwise outer loop still points away";
    EXPECT_NE(set->description[1].find("hole in loop 0"), std::string::npos);
    expect_well_formed(*set, 1e-12);
    EXPECT_EQ(expect_outward_by_nesting(*set), 1);
}

TEST(Csl, MalformedFilesAreRefusedWithFileAndLine)
{
    const auto message = [](std::string_view text) { return parse_csl(text, "bad.csl").status().message(); };
    EXPECT_EQ(message("CSL\n"), "bad.csl:1: expected 'CSLC'");
    EXPECT_EQ(message("CSLC\n1 2\n1 3 1 0 0 1 0\n0 0 0\n1 0 0\n0 1 0\n3x 1 0 1 2\n"),
              "bad.csl:7: loop header must be <vertices>[h<parent>] with at least 3 vertices and a parent among the "
              "plane's loops: '3x'");
    EXPECT_EQ(message("CSLC\n1 2\n1 3 1 0 0 1 0\n0 0 0\n1 0 0\n0 1 0\n3h1 1 0 1 2\n"),
              "bad.csl:7: loop header must be <vertices>[h<parent>] with at least 3 vertices and a parent among the "
              "plane's loops: '3h1'");
    EXPECT_EQ(message("CSLC\n1 2\n1 3 1 0 0 1 0\n0 0 0\n1 0 0\n0 1 0\n3 1 0 1 3\n"),
              "bad.csl:7: a loop's vertex 3 is outside [0, 2]");
    EXPECT_EQ(message("CSLC\n1 2\n1 3 1 0 0 1 0\n0 0 0\n1 0 0\n2 0 0\n3 1 0 1 2\n"), "bad.csl:7: loop has zero area");
    EXPECT_EQ(message("CSLC\n1 2\n1 3 1 0 0 1 0\n0 0 0\n1 0 0\n0 1 0\n3 1 0 1\n"),
              "bad.csl:8: expected a loop's vertex, got the end of the file");
}

struct CslFile {
    const char* file;
    int planes;
    size_t loops;
    int holes;
    size_t loop_vertices;  // counted in the file
};

TEST(Csl, SharedFilesLoadWithConsistentOutwardDirections)
{
    const auto root = testing::shared_data_dir();
    if (root.empty() || !std::filesystem::is_directory(root / "orex")) GTEST_SKIP() << "no ../shared/data/orex";
    const CslFile files[] = {{"Armadillo-23-better.csl", 23, 55, 1, 5527},
                             {"Heart-25-even-better.csl", 25, 33, 0, 4534},
                             {"Horsers.csl", 29, 66, 1, 4101},
                             {"ParallelEight.csl", 20, 28, 0, 1156}};
    for (const CslFile& expected : files) {
        SCOPED_TRACE(expected.file);
        const auto set = load_csl((root / "orex" / expected.file).string());
        ASSERT_TRUE(set.ok()) << set.status().to_string();
        EXPECT_EQ(set->polylines.size(), expected.loops);
        EXPECT_EQ(segment_total(*set), expected.loop_vertices);
        EXPECT_EQ(set->plane_index.back() + 1, expected.planes);
        int marked_holes = 0;
        for (const std::string& description : set->description) {
            marked_holes += description.find("hole") != std::string::npos ? 1 : 0;
        }
        EXPECT_EQ(marked_holes, expected.holes);
        for (const Polyline3& loop : set->polylines) EXPECT_TRUE(loop.closed);
        // Horsers' vertices are rounded to 0.01 on planes with integer normals: 1e-4 of its size.
        expect_well_formed(*set, 1e-4);
        // The holes the file marks are exactly the loops nested in another one.
        EXPECT_EQ(expect_outward_by_nesting(*set), expected.holes);
    }
}

}  // namespace
}  // namespace contour::testdata
