// A drift window's sketch: its SKETCH.json places the drawn arcs back on the
// true 3D arcs, for every kind of window, through the text file.
#include "contour/demo/drift_sketch.hpp"
#include "contour/demo/sketch_json_writer.hpp"
#include "contour/georef/sketch_json.hpp"
#include "contour/synth/bodies.hpp"

#include <gtest/gtest.h>

#include <set>

#include "../core/test_support.hpp"

namespace contour {
namespace {

TEST(DriftSketch, SketchJsonPlacesThePageLinesOnTheTrueArcsForEveryKind)
{
    const auto body = synth::make_folded_vein().value();
    const auto windows = synth::drift_windows(*body).value();
    std::set<synth::DriftSurface> seen;
    int checked = 0;
    for (size_t w = 0; w < windows.size() && seen.size() < 4; ++w) {
        if (seen.count(windows[w].surface) != 0) continue;
        const auto arcs = synth::slice_body(*body, windows[w].plane).value();
        if (arcs.empty()) continue;
        seen.insert(windows[w].surface);
        auto sketch = demo::drift_sketch(windows[w], arcs, 5);
        ASSERT_TRUE(sketch.ok()) << sketch.status().to_string();
        ASSERT_EQ(sketch->page_lines.size(), arcs.size() + 1);
        EXPECT_EQ(sketch->page_lines[0].kind, LineKind::drift_outline);
        // A photo taken at an angle: the pegs go through a homography.
        Eigen::Matrix3d h;
        h << 0.95, 0.04, 12.0, -0.03, 1.02, 8.0, 2e-5, -1e-5, 1.0;
        demo::place_pegs_in_photo(*sketch, h);
        const auto json = demo::format_sketch_json(sketch->description);
        ASSERT_TRUE(json.ok()) << json.status().to_string();
        const auto read = georef::parse_sketch_json(*json, "SKETCH.json");
        ASSERT_TRUE(read.ok()) << read.status().to_string() << "\n" << *json;
        EXPECT_EQ(read->station, windows[w].station);
        EXPECT_EQ(read->polyline_id_offset, 5000);
        std::vector<Polyline2> photo_lines(sketch->page_lines.begin() + 1, sketch->page_lines.end());
        for (Polyline2& line : photo_lines)
            for (Vec2& p : line.points) {
                const Eigen::Vector3d q = h * p.homogeneous();
                p = q.head<2>() / q.z();
            }
        const auto placed = georef::georeference(*read, photo_lines);
        ASSERT_TRUE(placed.ok()) << placed.status().to_string();
        ASSERT_EQ(placed->polylines.size(), arcs.size());
        for (size_t k = 0; k < arcs.size(); ++k) {
            ASSERT_EQ(placed->polylines[k].points.size(), arcs[k].line.points.size());
            EXPECT_EQ(placed->polylines[k].provenance.station, windows[w].station);
            for (size_t i = 0; i < arcs[k].line.points.size(); ++i)
                EXPECT_LT((placed->polylines[k].points[i] - arcs[k].line.points[i]).norm(), 1e-6)
                    << windows[w].plane.name << " arc " << k << " vertex " << i;
        }
        ++checked;
    }
    EXPECT_EQ(checked, 4) << "a window of each kind: left rib, right rib, back, face";
}

TEST(DriftSketch, TheWindowFillsThePageCentred)
{
    const auto body = synth::make_folded_vein().value();
    const auto windows = synth::drift_windows(*body).value();
    ASSERT_FALSE(windows.empty());
    demo::DriftSketchOptions options;
    const auto sketch = demo::drift_sketch(windows[0], {}, 1, options);
    ASSERT_TRUE(sketch.ok()) << sketch.status().to_string();
    Vec2 low = Vec2::Constant(1e9), high = -low;
    for (const demo::Peg& peg : sketch->pegs) {
        low = low.cwiseMin(peg.page_pixel);
        high = high.cwiseMax(peg.page_pixel);
    }
    EXPECT_NEAR(0.5 * (low.x() + high.x()), 0.5 * (options.width - 1), 1e-6);
    EXPECT_NEAR(0.5 * (low.y() + high.y()), 0.5 * (options.height - 1), 1e-6);
    EXPECT_TRUE(std::abs(high.x() - low.x() - options.fill * options.width) < 1e-6 ||
                std::abs(high.y() - low.y() - options.fill * options.height) < 1e-6);
}

TEST(DriftSketch, WriterRefusesWhatItDoesNotWrite)
{
    georef::SketchDescription plane;
    plane.kind = georef::SketchKind::plane;
    EXPECT_EQ(demo::format_sketch_json(plane).status().code(), Errc::unsupported);
    georef::SketchDescription scaled;
    scaled.kind = georef::SketchKind::face;
    scaled.scale = georef::ScalePlacement{};
    EXPECT_EQ(demo::format_sketch_json(scaled).status().code(), Errc::unsupported);
}

}  // namespace
}  // namespace contour
