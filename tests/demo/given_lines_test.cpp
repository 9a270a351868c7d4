// sketchsim::render_given_lines: exactly the given lines, photographed, and
// recoverable by the vectorizer.
#include "contour/sketchsim/score.hpp"
#include "contour/sketchsim/sketch.hpp"
#include "contour/vectorize/vectorize.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <vector>

#include "../core/test_support.hpp"

namespace contour {
namespace {

std::vector<Polyline2> drift_face_page()
{
    std::vector<Polyline2> lines;
    Polyline2 outline;
    outline.id = 7;
    outline.closed = true;
    outline.kind = LineKind::drift_outline;
    outline.points = {{150, 120}, {850, 120}, {850, 680}, {150, 680}};
    lines.push_back(outline);
    for (int k = 0; k < 2; ++k) {
        Polyline2 contact;
        contact.id = 20 + k;
        contact.kind = LineKind::contact;
        for (int i = 0; i <= 70; ++i) {
            const double x = 150 + 10.0 * i;
            contact.points.emplace_back(x, 300 + 200 * k + 40 * std::sin(x / 90.0 + k));
        }
        lines.push_back(contact);
    }
    return lines;
}

sketchsim::SketchOptions photo_options()
{
    sketchsim::SketchOptions o;
    o.seed = 3;
    o.width = 1000;
    o.height = 800;
    o.perspective = 0.03;
    o.light_falloff = 0.3;
    o.blur_sigma = 0.6;
    o.noise_sigma = 3.0;
    o.jpeg_quality = 85;
    o.labels = 2;
    return o;
}

TEST(GivenLines, VectorizingThePhotoRecoversTheGivenLines)
{
    const std::vector<Polyline2> given = drift_face_page();
    const Result<sketchsim::SimulatedSketch> sketch = sketchsim::render_given_lines(given, photo_options());
    ASSERT_TRUE(sketch.ok()) << sketch.status().to_string();
    ASSERT_EQ(sketch->lines.size(), given.size());
    const Result<VectorizeResult> found = vectorize_image(sketch->photo.view());
    ASSERT_TRUE(found.ok()) << found.status().to_string();
    const sketchsim::SketchScore score = sketchsim::score_sketch(*sketch, found->polylines, found->text_regions);
    EXPECT_GT(score.recall, 0.95) << sketchsim::to_string(score);
    EXPECT_GT(score.precision, 0.95) << sketchsim::to_string(score);
    EXPECT_LT(score.hausdorff_median, 2.0) << sketchsim::to_string(score);
}

TEST(GivenLines, ReturnsTheGivenLinesInPhotoPixelsWithTheirIdsAndKinds)
{
    const std::vector<Polyline2> given = drift_face_page();
    const Result<sketchsim::SimulatedSketch> sketch = sketchsim::render_given_lines(given, photo_options());
    ASSERT_TRUE(sketch.ok()) << sketch.status().to_string();
    for (size_t k = 0; k < given.size(); ++k) {
        const Polyline2& out = sketch->lines[k];
        EXPECT_EQ(out.id, given[k].id);
        EXPECT_EQ(out.kind, given[k].kind);
        EXPECT_EQ(out.closed, given[k].closed);
        ASSERT_EQ(out.points.size(), given[k].points.size());
        for (size_t i = 0; i < out.points.size(); ++i) {
            const Eigen::Vector3d q = sketch->page_to_photo * given[k].points[i].homogeneous();
            EXPECT_NEAR((q.head<2>() / q.z() - out.points[i]).norm(), 0.0, 1e-9);
        }
    }
    // Perspective: the photo is not the page.
    EXPECT_GT((sketch->lines[0].points[0] - given[0].points[0]).norm(), 1.0);
}

TEST(GivenLines, SameSeedSamePhoto)
{
    const std::vector<Polyline2> given = drift_face_page();
    const auto a = sketchsim::render_given_lines(given, photo_options());
    const auto b = sketchsim::render_given_lines(given, photo_options());
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->encoded, b->encoded);
    sketchsim::SketchOptions other = photo_options();
    other.seed = 4;
    const auto c = sketchsim::render_given_lines(given, other);
    ASSERT_TRUE(c.ok());
    EXPECT_NE(a->encoded, c->encoded);
}

TEST(GivenLines, RefusesBadInputWithAStatus)
{
    std::vector<Polyline2> lines = drift_face_page();
    sketchsim::SketchOptions small = photo_options();
    small.width = 32;
    EXPECT_EQ(sketchsim::render_given_lines(lines, small).status().code(), Errc::invalid_argument);
    lines[1].points.resize(1);
    EXPECT_EQ(sketchsim::render_given_lines(lines, photo_options()).status().code(), Errc::invalid_argument);
    lines = drift_face_page();
    lines[2].points[3].x() = NAN;
    EXPECT_EQ(sketchsim::render_given_lines(lines, photo_options()).status().code(), Errc::invalid_argument);
}

}  // namespace
}  // namespace contour
