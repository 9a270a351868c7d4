#include "contour/testdata/claudius.hpp"

#include "../core/test_support.hpp"
#include "reference_checks.hpp"

#include <gtest/gtest.h>

#include <optional>

namespace contour::testdata {
namespace {

// A section along Y at X = 550551.8105, picks out of order, two horizons.
constexpr std::string_view kSection =
    "X;Y;Z;Strati;Cutoff\r\n"
    "550551.8105;7821715.328;-8940;0;0.1\r\n"
    "550551.8105;7821752.867;-8945;0;0.2\r\n"
    "550551.8105;7821734.102;-8942;0;0.3\r\n"
    "550551.8105;7821752.867;-9100;60;0.4\r\n"
    "550551.8105;7821715.328;-9110;60;0.5\r\n";

TEST(Claudius, HorizonsAreOrderedAlongTheSectionWithUpwardNormals)
{
    ReferenceSet set;
    ASSERT_TRUE(parse_claudius_section(kSection, "claudius-XSection.csv", set).ok());
    ASSERT_EQ(set.polylines.size(), 2u);
    EXPECT_EQ(set.description[0], "claudius-XSection Strati 0");
    EXPECT_EQ(set.horizon_value, (std::vector<double>{0, 60}));
    const auto& top = set.polylines[0].points;
    ASSERT_EQ(top.size(), 3u);
    EXPECT_FALSE(set.polylines[0].closed);
    EXPECT_EQ(top[0].y(), 7821715.328);
    EXPECT_EQ(top[1].y(), 7821734.102);
    EXPECT_EQ(top[2].y(), 7821752.867);
    EXPECT_EQ(top[0].x(), 550551.8105) << "no precision lost at mine-grid scale";
    EXPECT_NEAR(std::abs(set.plane_normal[0].x()), 1.0, 1e-12);
    for (const auto& up : set.outward_in_plane) {
        for (const Vec3& n : up) EXPECT_GT(n.z(), 0.0);
    }
    expect_well_formed(set, 1e-12);

    ASSERT_TRUE(parse_claudius_section(kSection, "claudius-YSection.csv", set).ok());
    EXPECT_EQ(set.plane_index.back(), 1) << "the next section gets the next plane index";
}

TEST(Claudius, DipsAreTurnedToPointUp)
{
    ReferenceSet set;
    ASSERT_TRUE(
        parse_claudius_dips("X;Y;Z;OrientX;OrientY;OrientZ;Cutoff\n1;2;3;0;0.6;-0.8;0.5\n", "dips.csv", set).ok());
    ASSERT_EQ(set.orientations.size(), 1u);
    EXPECT_EQ(set.orientations[0].position, Vec3(1, 2, 3));
    EXPECT_TRUE(set.orientations[0].normal.isApprox(Vec3(0, -0.6, 0.8)));
}

TEST(Claudius, MalformedFilesAreRefused)
{
    ReferenceSet set;
    const auto message = [&](std::string_view text) { return parse_claudius_section(text, "s.csv", set).message(); };
    EXPECT_EQ(message("X,Y,Z,Strati,Cutoff\n"), "s.csv:1: header must be 'X;Y;Z;Strati;Cutoff'");
    EXPECT_EQ(message("X;Y;Z;Strati;Cutoff\n1;2;3;0\n1;3;3;0;0\n"), "s.csv:2: expected 5 fields, got 4");
    EXPECT_EQ(message("X;Y;Z;Strati;Cutoff\n1;2;3;0;0\n1;3;inf;0;0\n"), "s.csv:3: field 3 is not a finite number");
    EXPECT_EQ(message("X;Y;Z;Strati;Cutoff\n1;2;3;0;0\n1;3;3;0;0\n1;4;3;9;0\n"),
              "s.csv: horizon Strati 9 has fewer than 2 picks");
}

// Z of a horizon at a distance s along the section, by linear interpolation.
std::optional<double> height_at(const Polyline3& horizon, const Vec3& along, double s)
{
    for (size_t j = 0; j + 1 < horizon.points.size(); ++j) {
        const double s0 = horizon.points[j].dot(along);
        const double s1 = horizon.points[j + 1].dot(along);
        if (s0 <= s && s <= s1) {
            return horizon.points[j].z() + (s - s0) / (s1 - s0) * (horizon.points[j + 1].z() - horizon.points[j].z());
        }
    }
    return std::nullopt;
}

// The upward normal of horizon i's segment at distance s along the section.
const Vec3* up_at(const ReferenceSet& set, size_t i, const Vec3& along, double s)
{
    const auto& points = set.polylines[i].points;
    for (size_t j = 0; j + 1 < points.size(); ++j) {
        if (points[j].dot(along) <= s && s <= points[j + 1].dot(along)) return &set.outward_in_plane[i][j];
    }
    return nullptr;
}

TEST(Claudius, SharedFilesLoadAsOrderedHorizonsAndUpwardDips)
{
    const auto root = testing::shared_data_dir();
    if (root.empty() || !std::filesystem::is_directory(root / "implicit-benchmark")) {
        GTEST_SKIP() << "no ../shared/data/implicit-benchmark";
    }
    const auto set = load_claudius((root / "implicit-benchmark").string());
    ASSERT_TRUE(set.ok()) << set.status().to_string();

    // One horizon per file (A, B, C, D), all picks kept (rows counted in the files).
    ASSERT_EQ(set->polylines.size(), 4u);
    EXPECT_EQ(set->horizon_value, (std::vector<double>{0, 60, 250, 330}));
    const size_t picks[] = {259, 277, 268, 265};
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(set->polylines[i].points.size(), picks[i]) << set->description[i];
    expect_well_formed(*set, 1e-12);

    const Vec3 along = set->plane_normal[0].cross(Vec3::UnitZ());
    for (size_t i = 0; i < 4; ++i) {
        const auto& points = set->polylines[i].points;
        for (size_t j = 0; j + 1 < points.size(); ++j) {
            EXPECT_LT(points[j].dot(along), points[j + 1].dot(along)) << "ordered along the section";
        }
        for (const Vec3& up : set->outward_in_plane[i]) EXPECT_GT(up.z(), 0.0);
    }
    // Strati grows with age: each horizon lies below the younger ones wherever both exist.
    for (size_t older = 1; older < 4; ++older) {
        for (const Vec3& p : set->polylines[older].points) {
            const auto younger = height_at(set->polylines[older - 1], along, p.dot(along));
            if (younger) {
                EXPECT_GT(*younger, p.z()) << set->description[older] << " at " << p.transpose();
            }
        }
    }

    ASSERT_EQ(set->orientations.size(), 25u);
    int on_section = 0;
    for (const OrientationRecord& dip : set->orientations) {
        EXPECT_NEAR(dip.normal.norm(), 1.0, 1e-12);
        EXPECT_GT(dip.normal.z(), 0.0) << "points up, to the younger side";
        if (std::abs(set->plane_normal[0].dot(dip.position - set->polylines[0].points[0])) > 1.0) continue;
        // A dip on the section agrees with the horizons above and below it there.
        ++on_section;
        Vec3 in_section = dip.normal - dip.normal.dot(set->plane_normal[0]) * set->plane_normal[0];
        in_section.normalize();
        const double s = dip.position.dot(along);
        std::vector<size_t> above;  // horizons above the dip there; the others are below
        for (size_t i = 0; i < 4; ++i) {
            const auto z = height_at(set->polylines[i], along, s);
            ASSERT_TRUE(z.has_value());
            if (*z > dip.position.z()) above.push_back(i);
        }
        ASSERT_FALSE(above.empty());
        ASSERT_LT(above.size(), 4u) << "the dip lies between two horizons";
        for (const size_t i : {above.back(), above.back() + 1}) {
            const Vec3* up = up_at(*set, i, along, s);
            ASSERT_NE(up, nullptr);
            EXPECT_GT(in_section.dot(*up), 0.9) << set->description[i];
        }
    }
    EXPECT_EQ(on_section, 1) << "the file has one dip on the section line";
}

}  // namespace
}  // namespace contour::testdata
