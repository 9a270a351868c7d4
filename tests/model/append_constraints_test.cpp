// append_constraints against a fresh sample_constraints of the same polylines: bit for bit.
#include "constraint_sampling.hpp"

#include "analytic_ellipsoid.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <vector>

namespace contour::model_detail {
namespace {

void expect_same(const SampledConstraints& appended, const SampledConstraints& fresh)
{
    ASSERT_EQ(appended.set.constraints.size(), fresh.set.constraints.size());
    for (size_t i = 0; i < fresh.set.constraints.size(); ++i) {
        const Constraint &a = appended.set.constraints[i], &f = fresh.set.constraints[i];
        ASSERT_EQ(a.key, f.key) << "constraint " << i;
        ASSERT_EQ(a.position, f.position) << "constraint " << i;  // exactly: no tolerance
        ASSERT_EQ(a.value, f.value) << "constraint " << i;
    }
    EXPECT_EQ(appended.set.stats.samples, fresh.set.stats.samples);
    EXPECT_EQ(appended.set.stats.merged, fresh.set.stats.merged);
    EXPECT_EQ(appended.set.stats.offsets_shortened, fresh.set.stats.offsets_shortened);
    EXPECT_EQ(appended.set.stats.offsets_dropped, fresh.set.stats.offsets_dropped);
    EXPECT_EQ(appended.polylines, fresh.polylines);
    EXPECT_EQ(appended.keep, fresh.keep);
    EXPECT_EQ(appended.kept_sample, fresh.kept_sample);
    EXPECT_EQ(appended.first_constraint, fresh.first_constraint);
}

OrientedPolyline straight_line(int64_t id, const Vec3& start, const Vec3& step, int vertices, const Vec3& normal)
{
    OrientedPolyline line;
    line.line.id = id;
    for (int i = 0; i < vertices; ++i) {
        line.line.points.push_back(start + i * step);
        line.normals.push_back(normal);
    }
    return line;
}

TEST(AppendConstraints, MineSectionsAppendedOneByOneEqualAFreshSampling)
{
    const testing::Ellipsoid body{Vec3(520000, 6700000, 1000), Vec3(75, 25, 12)};
    const auto sections = testing::mine_sections(body, 12, 15, 120);
    const auto frame = make_model_frame(sections, {});
    ASSERT_TRUE(frame.ok());
    const std::span<const OrientedPolyline> all(sections);
    const size_t start = sections.size() - 4;
    auto sampled = sample_constraints(all.first(start), *frame);
    ASSERT_TRUE(sampled.ok()) << sampled.status().to_string();
    for (size_t count = start + 1; count <= sections.size(); ++count) {
        auto appended = append_constraints(*sampled, all.first(count), *frame);
        const auto fresh = sample_constraints(all.first(count), *frame);
        ASSERT_TRUE(appended.ok() && fresh.ok()) << appended.status().to_string();
        expect_same(*appended, *fresh);
        sampled = std::move(appended);
    }
}

TEST(AppendConstraints, ANewSurfaceNearAnEarlierOneShortensItsOffsetsAsAFreshSamplingDoes)
{
    // Sheets 0.5 m apart, back to back (a thin body), eps = 0.4: the second one shortens the first
    // one's inside offsets, which the append must place again; a third sheet over the first merges.
    ModelFrame frame;
    frame.spacing = 1, frame.offset = 0.4, frame.merge_radius = 0.1, frame.coarsest_cell = 10;
    const std::vector<OrientedPolyline> lines{
        straight_line(1, Vec3(0, 0, 0), Vec3(1, 0, 0), 11, Vec3(0, -1, 0)),
        straight_line(2, Vec3(0, 0.5, 0), Vec3(1, 0, 0), 11, Vec3(0, 1, 0)),
        straight_line(3, Vec3(4, 0.05, 0), Vec3(0.5, 0, 0), 9, Vec3(0, -1, 0)),
        straight_line(4, Vec3(30, 0, 0), Vec3(0, 1, 0), 5, Vec3(1, 0, 0)),  // far away: changes nothing earlier
    };
    const std::span<const OrientedPolyline> all(lines);
    auto sampled = sample_constraints(all.first(1), frame);
    ASSERT_TRUE(sampled.ok());
    EXPECT_EQ(sampled->set.stats.offsets_shortened, 0u);
    for (size_t count = 2; count <= lines.size(); ++count) {
        auto appended = append_constraints(*sampled, all.first(count), frame);
        const auto fresh = sample_constraints(all.first(count), frame);
        ASSERT_TRUE(appended.ok() && fresh.ok());
        expect_same(*appended, *fresh);
        if (count == 2) {
            // The first sheet's inside points moved: the test exercises the placing again.
            EXPECT_GT(appended->set.stats.offsets_shortened, 11u);
            EXPECT_NE(appended->set.constraints[2].value, sampled->set.constraints[2].value);
        }
        if (count == 3) {
            EXPECT_GT(appended->set.stats.merged, 0u);
        }
        sampled = std::move(appended);
    }
}

TEST(AppendConstraints, EarlierPolylinesWithNewNormalsGetTheirOffsetsPlacedAgain)
{
    // As after re-estimated normals: two earlier sections turn a little, and one more arrives.
    const testing::Ellipsoid body{Vec3(520000, 6700000, 1000), Vec3(75, 25, 12)};
    const auto sections = testing::mine_sections(body, 12, 15, 120);
    const auto frame = make_model_frame(sections, {});
    ASSERT_TRUE(frame.ok());
    const std::span<const OrientedPolyline> all(sections);
    const size_t earlier_count = sections.size() - 1;
    const auto earlier = sample_constraints(all.first(earlier_count), *frame);
    ASSERT_TRUE(earlier.ok());
    std::vector<OrientedPolyline> turned(sections);
    std::vector<uint8_t> renormalled(earlier_count, 0);
    const Eigen::AngleAxisd turn(0.05, Vec3::UnitZ());
    for (size_t p : {size_t{0}, earlier_count / 2}) {
        renormalled[p] = 1;
        for (Vec3& n : turned[p].normals) n = turn * n;
    }
    const auto appended = append_constraints(*earlier, turned, *frame, renormalled);
    const auto fresh = sample_constraints(turned, *frame);
    ASSERT_TRUE(appended.ok() && fresh.ok()) << appended.status().to_string();
    expect_same(*appended, *fresh);
    // The turned polyline's off-surface points did move: the test sees the placing again.
    EXPECT_NE(appended->set.constraints[1].position, earlier->set.constraints[1].position);
    // A renormalled polyline that samples differently is a caller's error, not a silent mix.
    std::vector<OrientedPolyline> moved(turned);
    moved[0].line.points.push_back(moved[0].line.points.back() + Vec3(5, 0, 0));
    moved[0].normals.push_back(moved[0].normals.back());
    EXPECT_EQ(append_constraints(*earlier, moved, *frame, renormalled).status().code(), Errc::internal);
}

TEST(AppendConstraints, RefusesWhatItCannotAppendTo)
{
    ModelFrame frame;
    frame.spacing = 1, frame.offset = 0.4, frame.merge_radius = 0.1, frame.coarsest_cell = 10;
    const std::vector<OrientedPolyline> lines{straight_line(1, Vec3(0, 0, 0), Vec3(1, 0, 0), 5, Vec3(0, 1, 0)),
                                              straight_line(2, Vec3(0, 3, 0), Vec3(1, 0, 0), 5, Vec3(0, 1, 0))};
    const auto both = sample_constraints(lines, frame);
    ASSERT_TRUE(both.ok());
    EXPECT_EQ(append_constraints(*both, std::span(lines).first(1), frame).status().code(), Errc::internal);
    // A duplicate id among the appended polylines is the same error as for a fresh sampling.
    const auto one = sample_constraints(std::span(lines).first(1), frame);
    ASSERT_TRUE(one.ok());
    std::vector<OrientedPolyline> twice{lines[0], lines[0]};
    EXPECT_EQ(append_constraints(*one, twice, frame).status().code(), Errc::invalid_argument);
}

}  // namespace
}  // namespace contour::model_detail
