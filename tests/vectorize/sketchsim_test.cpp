// The simulated-sketch generator: every option it offers shows in the photo,
// and the ground truth carries what was drawn.
#include "contour/sketchsim/sketch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace contour {
namespace {

sketchsim::SketchOptions plain_options()
{
    sketchsim::SketchOptions o;
    o.seed = 5;
    o.width = 600;
    o.height = 450;
    o.labels = 0;
    o.specks = 0;
    o.smudges = 0;
    return o;
}

// A page with only the given straight line (or none), photographed with o.
sketchsim::SimulatedSketch page_of(const sketchsim::SketchOptions& o, bool with_line)
{
    Polyline2 line;
    line.points = {Vec2(100, 225), Vec2(500, 225)};
    line.kind = LineKind::contact;
    std::vector<Polyline2> lines;
    if (with_line) lines.push_back(line);
    Result<sketchsim::SimulatedSketch> sketch = sketchsim::render_given_lines(lines, o);
    EXPECT_TRUE(sketch.ok()) << sketch.status().to_string();
    return std::move(*sketch);
}

double grey(const Image& photo, int x, int y)
{
    const uint8_t* p = photo.view().row(y) + 3 * x;
    return (p[0] + p[1] + p[2]) / 3.0;
}

// Mean grey of each column, over the middle rows.
std::vector<double> column_profile(const Image& photo)
{
    std::vector<double> profile(static_cast<size_t>(photo.width()), 0.0);
    for (int y = photo.height() / 4; y < 3 * photo.height() / 4; ++y)
        for (int x = 0; x < photo.width(); ++x) profile[static_cast<size_t>(x)] += grey(photo, x, y);
    for (double& v : profile) v /= photo.height() / 2;
    return profile;
}

// Spread of 30 x 30 block means: how uneven the light is.
double light_spread(const Image& photo)
{
    double lo = 1e9, hi = -1e9;
    for (int by = 0; by + 30 <= photo.height(); by += 30)
        for (int bx = 0; bx + 30 <= photo.width(); bx += 30) {
            double sum = 0;
            for (int y = by; y < by + 30; ++y)
                for (int x = bx; x < bx + 30; ++x) sum += grey(photo, x, y);
            lo = std::min(lo, sum / 900);
            hi = std::max(hi, sum / 900);
        }
    return hi - lo;
}

// Mean absolute difference of horizontally adjacent pixels: noise.
double roughness(const Image& photo)
{
    double sum = 0;
    for (int y = 0; y < photo.height(); ++y)
        for (int x = 1; x < photo.width(); ++x) sum += std::abs(grey(photo, x, y) - grey(photo, x - 1, y));
    return sum / (photo.height() * (photo.width() - 1.0));
}

// Steepest vertical step across the line at x = 300: blur softens it.
double edge_steepness(const Image& photo)
{
    double steepest = 0;
    for (int y = 200; y < 250; ++y)
        steepest = std::max(steepest, std::abs(grey(photo, 300, y + 1) - grey(photo, 300, y)));
    return steepest;
}

TEST(Sketchsim, GroundTruthHasEveryKindOfLineAndTheLabels)
{
    sketchsim::SketchOptions o = plain_options();
    o.labels = 3;
    o.specks = 10;
    o.smudges = 1;
    const sketchsim::SimulatedSketch sketch = sketchsim::generate_sketch(o);
    std::set<LineKind> kinds;
    for (const Polyline2& line : sketch.lines) kinds.insert(line.kind);
    EXPECT_EQ(kinds, (std::set<LineKind>{LineKind::contact, LineKind::drift_outline, LineKind::hatching,
                                         LineKind::scale_bar}));
    EXPECT_EQ(sketch.labels.size(), 3u);
    for (const sketchsim::LabelBox& label : sketch.labels) EXPECT_FALSE(label.text.empty());
    o.hatching = o.scale_bar = o.face_outline = false;
    for (const Polyline2& line : sketchsim::generate_sketch(o).lines) EXPECT_EQ(line.kind, LineKind::contact);
}

TEST(Sketchsim, PhotoShowsEveryOption)
{
    const sketchsim::SketchOptions base = plain_options();
    const sketchsim::SimulatedSketch plain = page_of(base, true);
    // Without JPEG the file is a PNG; with it, a JPEG.
    ASSERT_GE(plain.encoded.size(), 4u);
    EXPECT_EQ(plain.encoded[0], 0x89);
    sketchsim::SketchOptions o = base;
    o.jpeg_quality = 70;
    const sketchsim::SimulatedSketch jpeg = page_of(o, true);
    EXPECT_TRUE(jpeg.encoded[0] == 0xFF && jpeg.encoded[1] == 0xD8);

    // Squared paper: grid lines darken whole columns of an empty page.
    o = base;
    o.squared_paper = true;
    for (const bool squared : {false, true}) {
        o.squared_paper = squared;
        std::vector<double> profile = column_profile(page_of(o, false).photo);
        std::vector<double> sorted = profile;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<ptrdiff_t>(sorted.size() / 2), sorted.end());
        const double median = sorted[sorted.size() / 2];
        const auto dark = std::count_if(profile.begin(), profile.end(), [&](double v) { return v < median - 3; });
        if (squared)
            EXPECT_GE(dark, 15);
        else
            EXPECT_EQ(dark, 0);
    }

    // Ink is coloured (blue-black), graphite grey.
    const uint8_t* ink = plain.photo.view().row(225) + 3 * 300;
    EXPECT_GT(ink[0] - ink[2], 15);
    o = base;
    o.pencil = true;
    const sketchsim::SimulatedSketch pencil = page_of(o, true);
    const uint8_t* graphite = pencil.photo.view().row(225) + 3 * 300;
    EXPECT_LT(std::abs(graphite[0] - graphite[2]), 8);
    EXPECT_LT(graphite[1], 160);

    // The cap lamp's fall-off and a shadow make the light uneven.
    const double even = light_spread(page_of(base, false).photo);
    o = base;
    o.light_falloff = 0.5;
    EXPECT_GT(light_spread(page_of(o, false).photo), even + 30);
    o = base;
    o.shadow = 0.4;
    EXPECT_GT(light_spread(page_of(o, false).photo), even + 30);

    // Noise roughens the page, blur softens the line's edge.
    o = base;
    o.noise_sigma = 6;
    EXPECT_GT(roughness(page_of(o, false).photo), roughness(page_of(base, false).photo) + 2);
    o = base;
    o.blur_sigma = 2;
    EXPECT_LT(edge_steepness(page_of(o, true).photo), 0.6 * edge_steepness(plain.photo));
}

TEST(Sketchsim, PerspectivePutsThePageOnATableAndMapsTheTruth)
{
    sketchsim::SketchOptions o = plain_options();
    o.perspective = 0.06;
    const sketchsim::SimulatedSketch sketch = page_of(o, true);
    const std::array<Vec2, 4> frame = {Vec2(0, 0), Vec2(599, 0), Vec2(599, 449), Vec2(0, 449)};
    const Vec2 page_corner[4] = {Vec2(0, 0), Vec2(599, 0), Vec2(599, 449), Vec2(0, 449)};
    for (size_t k = 0; k < 4; ++k) {
        EXPECT_GT((sketch.page_corners[k] - frame[k]).norm(), 5.0) << k;
        const Eigen::Vector3d q = sketch.page_to_photo * Eigen::Vector3d(page_corner[k].x(), page_corner[k].y(), 1);
        // The warp's corners pass through float (cv::getPerspectiveTransform).
        EXPECT_NEAR(q.x() / q.z(), sketch.page_corners[k].x(), 1e-3);
        EXPECT_NEAR(q.y() / q.z(), sketch.page_corners[k].y(), 1e-3);
    }
    EXPECT_LT(grey(sketch.photo, 1, 1), 100);  // the dark table around the page
    // The true line, mapped into the photo, runs over ink.
    const Vec2 mid = 0.5 * (sketch.lines[0].points.front() + sketch.lines[0].points.back());
    EXPECT_LT(grey(sketch.photo, static_cast<int>(std::lround(mid.x())), static_cast<int>(std::lround(mid.y()))), 120);
}

}  // namespace
}  // namespace contour
