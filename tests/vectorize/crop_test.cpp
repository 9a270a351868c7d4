// Cropping and rectification: output stays in input-image pixels.
#include "contour/sketchsim/score.hpp"
#include "contour/sketchsim/sketch.hpp"
#include "contour/vectorize/vectorize.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

namespace contour {
namespace {

sketchsim::SimulatedSketch clean_page(double perspective)
{
    sketchsim::SketchOptions o;
    o.seed = 7;
    o.width = 800;
    o.height = 600;
    o.perspective = perspective;
    o.labels = 1;
    o.specks = 0;
    o.smudges = 0;
    return sketchsim::generate_sketch(o);
}

TEST(Crop, FourCornersRectifyAndLinesComeBackInPhotoPixels)
{
    const sketchsim::SimulatedSketch sketch = clean_page(0.06);
    Result<VectorizeResult> result = vectorize_image(sketch.photo.view(), CropRegion::corners_of(sketch.page_corners));
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    const sketchsim::SketchScore s = sketchsim::score_sketch(sketch, result->polylines, result->text_regions);
    EXPECT_GE(s.precision, 0.98) << sketchsim::to_string(s);
    EXPECT_GE(s.recall, 0.98) << sketchsim::to_string(s);
    EXPECT_EQ(s.labels_flagged, s.labels) << sketchsim::to_string(s);
}

TEST(Crop, RectangleOffsetsLinesAndMarksThoseCutAtItsBorder)
{
    const sketchsim::SimulatedSketch sketch = clean_page(0.0);
    Result<VectorizeResult> whole = vectorize_image(sketch.photo.view());
    ASSERT_TRUE(whole.ok());
    // The right half: every line found there lies on a true line, in photo pixels.
    const CropRegion half = CropRegion::rectangle_of(400, 0, 400, 600);
    Result<VectorizeResult> right = vectorize_image(sketch.photo.view(), half);
    ASSERT_TRUE(right.ok()) << right.status().to_string();
    ASSERT_FALSE(right->polylines.empty());
    const sketchsim::SketchScore s = sketchsim::score_sketch(sketch, right->polylines, right->text_regions);
    EXPECT_GE(s.precision, 0.98) << sketchsim::to_string(s);
    bool cut = false;
    for (const Polyline2& line : right->polylines) {
        for (const Vec2& p : line.points) EXPECT_GE(p.x(), 400.0);
        cut = cut || line.touches_border;
    }
    EXPECT_TRUE(cut);  // the outline and contacts run across x = 400
}

TEST(Crop, RefusesRegionsOutsideTheImageOrOutOfOrder)
{
    const sketchsim::SimulatedSketch sketch = clean_page(0.0);
    const ImageView view = sketch.photo.view();
    const Result<VectorizeResult> outside = vectorize_image(view, CropRegion::rectangle_of(700, 0, 200, 100));
    EXPECT_EQ(outside.status().code(), Errc::invalid_argument);
    EXPECT_NE(outside.status().message().find("does not lie inside"), std::string::npos);
    EXPECT_EQ(vectorize_image(view, CropRegion::rectangle_of(0, 0, 0, 100)).status().code(), Errc::invalid_argument);
    EXPECT_EQ(vectorize_image(view, CropRegion::rectangle_of(0, 0, 8, 8)).status().code(), Errc::invalid_argument);
    // Counter-clockwise (top-left, bottom-left, ...) is a user's mistake worth naming.
    const std::array<Vec2, 4> wrong = {Vec2(10, 10), Vec2(10, 500), Vec2(700, 500), Vec2(700, 10)};
    const Result<VectorizeResult> reversed = vectorize_image(view, CropRegion::corners_of(wrong));
    EXPECT_EQ(reversed.status().code(), Errc::invalid_argument);
    EXPECT_NE(reversed.status().message().find("top-left, top-right"), std::string::npos);
    const std::array<Vec2, 4> off_image = {Vec2(10, 10), Vec2(900, 10), Vec2(700, 500), Vec2(10, 500)};
    EXPECT_EQ(vectorize_image(view, CropRegion::corners_of(off_image)).status().code(), Errc::invalid_argument);
    const std::array<Vec2, 4> not_finite = {Vec2(10, 10), Vec2(std::nan(""), 10), Vec2(700, 500), Vec2(10, 500)};
    EXPECT_EQ(vectorize_image(view, CropRegion::corners_of(not_finite)).status().code(), Errc::invalid_argument);
}

}  // namespace
}  // namespace contour
