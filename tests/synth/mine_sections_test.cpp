#include "contour/synth/mine_sections.hpp"

#include "../core/test_support.hpp"
#include "contour/synth/bodies.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cmath>
#include <set>

namespace contour::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec2 window_coordinates(const SectionPlane& plane, const Vec3& p)
{
    return {(p - plane.origin).dot(plane.u), (p - plane.origin).dot(plane.v)};
}

bool on_border(const SectionPlane& plane, const Vec3& p)
{
    const Vec2 st = window_coordinates(plane, p);
    return std::abs(std::abs(st.x()) - plane.half_u) < 1e-9 || std::abs(std::abs(st.y()) - plane.half_v) < 1e-9;
}

TEST(MineSections, FamiliesHaveTheirOrientations)
{
    const auto lens = make_ellipsoidal_lens();
    ASSERT_TRUE(lens.ok());
    const MineSectionOptions options;
    const auto planes = mine_sections((*lens)->bounds(), options);
    ASSERT_TRUE(planes.ok()) << planes.status().to_string();
    const Vec3 strike(std::sin(30.0 * kPi / 180.0), std::cos(30.0 * kPi / 180.0), 0.0);
    int levels = 0, cross_cuts = 0, longitudinal = 0, raises = 0;
    double previous_rl = -INFINITY;
    std::set<std::string> names;
    for (const SectionPlane& plane : *planes) {
        EXPECT_TRUE(names.insert(plane.name).second) << plane.name;
        EXPECT_NEAR(plane.u.dot(plane.v), 0.0, 1e-12);
        const Vec3 normal = plane.normal();
        EXPECT_NEAR(normal.norm(), 1.0, 1e-12);
        if (plane.name[0] == 'L' && plane.name != "LONG") {
            ++levels;
            EXPECT_NEAR(std::abs(normal.z()), 1.0, 1e-12);
            const double rl = plane.origin.z();
            EXPECT_NEAR(std::remainder(rl, 12.0), 0.0, 1e-9);  // levels at whole multiples of the spacing
            EXPECT_GT(rl, previous_rl);
            EXPECT_EQ(plane.name.substr(1), std::to_string(static_cast<int>(std::lround(rl))));
            previous_rl = rl;
        } else if (plane.name.rfind("XC", 0) == 0) {
            ++cross_cuts;
            EXPECT_NEAR(std::abs(normal.dot(strike)), 1.0, 1e-12);
        } else if (plane.name == "LONG") {
            ++longitudinal;
            EXPECT_NEAR(normal.z(), 0.0, 1e-12);
            EXPECT_NEAR(normal.dot(strike), 0.0, 1e-12);
        } else {
            ++raises;
            EXPECT_EQ(plane.name, "RAISE60");
            EXPECT_NEAR(std::acos(std::abs(normal.z())) * 180.0 / kPi, 60.0, 1e-9);
        }
        // Every window reaches past the bounds by the margin.
        EXPECT_GE(plane.half_u, options.margin);
        EXPECT_GE(plane.half_v, options.margin);
    }
    const Eigen::AlignedBox3d box = (*lens)->bounds();
    EXPECT_EQ(levels, static_cast<int>(std::ceil(box.max().z() / 12.0) - std::floor(box.min().z() / 12.0) - 1.0));
    EXPECT_GE(cross_cuts, 9);  // a 150 m lens at 15 m spacing
    EXPECT_EQ(longitudinal, 1);
    EXPECT_EQ(raises, 1);
}

TEST(MineSections, OptionsSelectTheFamilies)
{
    const auto lens = make_ellipsoidal_lens();
    ASSERT_TRUE(lens.ok());
    MineSectionOptions only_levels;
    only_levels.cross_cuts = only_levels.longitudinal = only_levels.raise = false;
    only_levels.level_spacing = 6.0;
    const auto planes = mine_sections((*lens)->bounds(), only_levels);
    ASSERT_TRUE(planes.ok());
    ASSERT_FALSE(planes->empty());
    for (const SectionPlane& plane : *planes) EXPECT_NEAR(std::abs(plane.normal().z()), 1.0, 1e-12);

    MineSectionOptions bad;
    bad.level_spacing = -1.0;
    EXPECT_EQ(mine_sections((*lens)->bounds(), bad).status().code(), Errc::invalid_argument);
    bad = {};
    bad.raise_dip_deg = 0.0;
    EXPECT_EQ(mine_sections((*lens)->bounds(), bad).status().code(), Errc::invalid_argument);
    EXPECT_EQ(mine_sections(Eigen::AlignedBox3d(), {}).status().code(), Errc::invalid_argument);
    bad = {};
    bad.cross_cut_spacing = 1e-6;
    EXPECT_EQ(mine_sections((*lens)->bounds(), bad).status().code(), Errc::out_of_memory);
}

class EveryBodysSections : public ::testing::TestWithParam<int> {
protected:
    void SetUp() override
    {
        bodies_ = standard_bodies();
        body_ = bodies_[static_cast<size_t>(GetParam())].get();
        auto planes = mine_sections(body_->bounds(), {});
        ASSERT_TRUE(planes.ok());
        planes_ = std::move(planes).value();
        auto lines = mine_sections_of(*body_, {}, {.spacing = 1.0, .first_id = 1});
        ASSERT_TRUE(lines.ok()) << lines.status().to_string();
        lines_ = std::move(lines).value();
        ASSERT_FALSE(lines_.empty());
    }
    std::vector<std::unique_ptr<Body>> bodies_;
    const Body* body_ = nullptr;
    std::vector<SectionPlane> planes_;
    std::vector<SampledPolyline> lines_;
};

TEST_P(EveryBodysSections, LinesLieOnTheSurfaceAndInTheirWindows)
{
    const double size = body_->bounds().diagonal().norm();
    int64_t previous_id = 0;
    for (const SampledPolyline& sampled : lines_) {
        const Polyline3& line = sampled.line;
        EXPECT_GT(line.id, previous_id);
        previous_id = line.id;
        ASSERT_GE(line.provenance.sketch_id, 0);
        ASSERT_LT(line.provenance.sketch_id, static_cast<int64_t>(planes_.size()));
        const SectionPlane& plane = planes_[static_cast<size_t>(line.provenance.sketch_id)];
        EXPECT_EQ(line.provenance.station, plane.name);
        EXPECT_EQ(sampled.plane.name, plane.name);
        ASSERT_GE(line.points.size(), line.closed ? 3u : 2u);
        for (size_t k = 0; k < line.points.size(); ++k) {
            const Vec3& p = line.points[k];
            EXPECT_LT(std::abs(body_->value(p)), 1e-6 * size) << body_->name() << " " << plane.name;
            EXPECT_LT(std::abs((p - plane.origin).dot(plane.normal())), 1e-8);
            const Vec2 st = window_coordinates(plane, p);
            EXPECT_LE(std::abs(st.x()), plane.half_u + 1e-9);
            EXPECT_LE(std::abs(st.y()), plane.half_v + 1e-9);
            if (k + 1 < line.points.size() || line.closed) {
                EXPECT_LT((line.points[(k + 1) % line.points.size()] - p).norm(), 1.55) << body_->name();
            }
        }
        if (!line.closed) {
            EXPECT_TRUE(on_border(plane, line.points.front())) << body_->name() << " " << plane.name;
            EXPECT_TRUE(on_border(plane, line.points.back())) << body_->name() << " " << plane.name;
        }
    }
}

// Where two section planes cross on the surface, both sections pass: each has
// a vertex within the spacing of that point, so the two lines meet there.
TEST_P(EveryBodysSections, SectionsOfCrossingPlanesMeetOnTheSurface)
{
    const double spacing = 1.0;
    int crossings = 0;
    for (size_t i = 0; i < planes_.size(); ++i) {
        for (size_t j = i + 1; j < planes_.size(); ++j) {
            const Vec3 ni = planes_[i].normal();
            const Vec3 nj = planes_[j].normal();
            const Vec3 direction = ni.cross(nj);
            if (direction.norm() < 1e-6) continue;  // parallel planes
            const Vec3 centre = body_->bounds().center();
            Eigen::Matrix3d system;
            system << ni.transpose(), nj.transpose(), direction.normalized().transpose();
            const Vec3 rhs((planes_[i].origin - centre).dot(ni), (planes_[j].origin - centre).dot(nj), 0.0);
            const Vec3 base = centre + system.partialPivLu().solve(rhs);
            const Vec3 along = direction.normalized();
            const auto f = [&](double lambda) { return body_->value(base + lambda * along); };
            const auto inside_windows = [&](const Vec3& p) {
                for (const SectionPlane* plane : {&planes_[i], &planes_[j]}) {
                    const Vec2 st = window_coordinates(*plane, p);
                    if (std::abs(st.x()) > plane->half_u - spacing || std::abs(st.y()) > plane->half_v - spacing) {
                        return false;
                    }
                }
                return true;
            };
            // The line's point nearest the centre is `base`: the body lies within
            // the bounds' half diagonal of it.
            const double reach = 0.5 * body_->bounds().diagonal().norm();
            for (double lambda = -reach; lambda < reach; lambda += 1.0) {
                double a = lambda, b = lambda + 1.0;
                double fa = f(a);
                if ((fa < 0.0) == (f(b) < 0.0)) continue;
                for (int step = 0; step < 40; ++step) {
                    const double m = 0.5 * (a + b);
                    if ((f(m) < 0.0) == (fa < 0.0)) {
                        a = m;
                        fa = f(m);
                    } else {
                        b = m;
                    }
                }
                const Vec3 hit = base + 0.5 * (a + b) * along;
                if (!inside_windows(hit)) continue;
                ++crossings;
                for (const size_t plane : {i, j}) {
                    double nearest = INFINITY;
                    for (const SampledPolyline& line : lines_) {
                        if (line.line.provenance.sketch_id != static_cast<int64_t>(plane)) continue;
                        for (const Vec3& p : line.line.points) nearest = std::min(nearest, (p - hit).norm());
                    }
                    EXPECT_LE(nearest, spacing) << body_->name() << ": " << planes_[i].name << " x " << planes_[j].name
                                                << " at " << hit.transpose();
                }
            }
        }
    }
    EXPECT_GE(crossings, 40) << body_->name();
}

std::string body_name(const ::testing::TestParamInfo<int>& info)
{
    static const char* const names[] = {"EllipsoidalLens", "FoldedVein", "MergedLenses", "ThinSteepTabular",
                                        "BentLens"};
    return names[info.param];
}

INSTANTIATE_TEST_SUITE_P(Bodies, EveryBodysSections, ::testing::Range(0, 5), body_name);

}  // namespace
}  // namespace contour::synth
