#include "contour/synth/drift_windows.hpp"

#include "../core/test_support.hpp"
#include "contour/synth/bodies.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

namespace contour::synth {
namespace {

class DriftWindows : public ::testing::TestWithParam<int> {
protected:
    void SetUp() override
    {
        bodies_ = standard_bodies();
        body_ = bodies_[static_cast<size_t>(GetParam())].get();
        auto windows = drift_windows(*body_, layout_);
        ASSERT_TRUE(windows.ok()) << windows.status().to_string();
        windows_ = std::move(windows).value();
        auto arcs = slice_drift_windows(*body_, windows_, {.spacing = 1.0, .first_id = 1});
        ASSERT_TRUE(arcs.ok()) << arcs.status().to_string();
        arcs_ = std::move(arcs).value();
    }
    DriftLayout layout_;
    std::vector<std::unique_ptr<Body>> bodies_;
    const Body* body_ = nullptr;
    std::vector<DriftWindow> windows_;
    std::vector<SampledPolyline> arcs_;
};

TEST_P(DriftWindows, WindowsAreTheRibsBackAndFaceOfRoundsNearOre)
{
    ASSERT_GE(windows_.size(), 40u) << body_->name();
    const std::regex station("L[0-9]+-(OD|XC[0-9][0-9])");
    for (const DriftWindow& window : windows_) {
        const SectionPlane& plane = window.plane;
        EXPECT_TRUE(std::regex_match(window.station, station)) << window.station;
        EXPECT_EQ(plane.name.rfind(window.station, 0), 0u) << plane.name;
        const Vec3 normal = plane.normal();
        switch (window.surface) {
            case DriftSurface::left_rib:
            case DriftSurface::right_rib:
                EXPECT_NEAR(normal.z(), 0.0, 1e-12);
                EXPECT_NEAR(plane.half_u, 0.5 * layout_.advance, 1e-12);
                EXPECT_NEAR(plane.half_v, 0.5 * layout_.drift_height, 1e-12);
                break;
            case DriftSurface::back:
                EXPECT_NEAR(std::abs(normal.z()), 1.0, 1e-12);
                EXPECT_NEAR(plane.half_v, 0.5 * layout_.drift_width, 1e-12);
                // The back is at a level's floor plus the drift height.
                EXPECT_NEAR(std::remainder(plane.origin.z() - layout_.drift_height, layout_.level_spacing), 0.0, 1e-9);
                break;
            case DriftSurface::face:
                EXPECT_NEAR(normal.z(), 0.0, 1e-12);
                EXPECT_NEAR(plane.half_u, 0.5 * layout_.drift_width, 1e-12);
                break;
        }
    }
}

TEST_P(DriftWindows, EachMappedRoundIsNearOre)
{
    // Four windows a round: left rib, right rib, back, face.
    ASSERT_EQ(windows_.size() % 4, 0u);
    const double half_diagonal =
        0.5 * std::sqrt(layout_.advance * layout_.advance + layout_.drift_width * layout_.drift_width +
                        layout_.drift_height * layout_.drift_height);
    for (size_t first = 0; first < windows_.size(); first += 4) {
        EXPECT_EQ(windows_[first].surface, DriftSurface::left_rib);
        EXPECT_EQ(windows_[first + 1].surface, DriftSurface::right_rib);
        EXPECT_EQ(windows_[first + 2].surface, DriftSurface::back);
        EXPECT_EQ(windows_[first + 3].surface, DriftSurface::face);
        for (size_t k = 1; k < 4; ++k) EXPECT_EQ(windows_[first + k].station, windows_[first].station);
        // The round's centre lies between its ribs; the contact came within the
        // margin of some point of the round, no farther than its half diagonal.
        const Vec3 centre = 0.5 * (windows_[first].plane.origin + windows_[first + 1].plane.origin);
        EXPECT_NEAR((windows_[first].plane.origin - windows_[first + 1].plane.origin).norm(), layout_.drift_width,
                    1e-9);
        EXPECT_LT(body_->value(centre), layout_.ore_margin + half_diagonal + 0.5) << windows_[first].plane.name;
    }
}

TEST_P(DriftWindows, ContactArrivesAsManyShortOpenArcs)
{
    ASSERT_GE(arcs_.size(), 30u) << body_->name();
    size_t open = 0;
    for (const SampledPolyline& arc : arcs_) {
        const DriftWindow& window = windows_[static_cast<size_t>(arc.line.provenance.sketch_id)];
        EXPECT_EQ(arc.line.provenance.station, window.station);
        EXPECT_EQ(arc.plane.name, window.plane.name);
        // No longer than a lap of the window.
        EXPECT_LT(arc.line.length(), 4.0 * (window.plane.half_u + window.plane.half_v)) << window.plane.name;
        if (!arc.line.closed) ++open;
    }
    EXPECT_GE(static_cast<double>(open), 0.9 * static_cast<double>(arcs_.size())) << body_->name();
}

TEST_P(DriftWindows, ArcsMeetAtSharedWindowEdges)
{
    // Every arc end that is not on the floor edge of a rib or face, nor on the
    // start edge of a drift's first mapped round, is shared with an arc of a
    // neighbouring window (of the same drift, or of the drive at a junction).
    size_t ends = 0, met = 0;
    for (const SampledPolyline& arc : arcs_) {
        if (arc.line.closed) continue;
        for (const Vec3& end : {arc.line.points.front(), arc.line.points.back()}) {
            ++ends;
            for (const SampledPolyline& other : arcs_) {
                if (other.line.closed || other.line.provenance.sketch_id == arc.line.provenance.sketch_id) continue;
                if ((other.line.points.front() - end).norm() < 1e-6 || (other.line.points.back() - end).norm() < 1e-6) {
                    ++met;
                    break;
                }
            }
        }
    }
    ASSERT_GT(ends, 0u);
    EXPECT_GE(static_cast<double>(met), 0.5 * static_cast<double>(ends)) << body_->name();
}

std::string body_name(const ::testing::TestParamInfo<int>& info)
{
    static const char* const names[] = {"EllipsoidalLens", "FoldedVein", "MergedLenses", "ThinSteepTabular",
                                        "BentLens"};
    return names[info.param];
}

INSTANTIATE_TEST_SUITE_P(Bodies, DriftWindows, ::testing::Range(0, 5), body_name);

TEST(DriftLayout, InvalidLayoutIsRejected)
{
    const auto lens = make_ellipsoidal_lens();
    ASSERT_TRUE(lens.ok());
    DriftLayout layout;
    layout.advance = 0.0;
    EXPECT_EQ(drift_windows(**lens, layout).status().code(), Errc::invalid_argument);
    layout = {};
    layout.ore_margin = -1.0;
    EXPECT_EQ(drift_windows(**lens, layout).status().code(), Errc::invalid_argument);
    layout = {};
    layout.drift_azimuth_deg = NAN;
    EXPECT_EQ(drift_windows(**lens, layout).status().code(), Errc::invalid_argument);
    layout = {};
    layout.advance = 1e-6;
    EXPECT_EQ(drift_windows(**lens, layout).status().code(), Errc::out_of_memory);
}

TEST(DriftLayout, FamiliesCanBeLeftOut)
{
    const auto lens = make_ellipsoidal_lens();
    ASSERT_TRUE(lens.ok());
    DriftLayout only_ore_drives;
    only_ore_drives.cross_cuts = false;
    const auto windows = drift_windows(**lens, only_ore_drives);
    ASSERT_TRUE(windows.ok());
    ASSERT_FALSE(windows->empty());
    for (const DriftWindow& window : *windows) EXPECT_NE(window.station.find("-OD"), std::string::npos);
}

}  // namespace
}  // namespace contour::synth
