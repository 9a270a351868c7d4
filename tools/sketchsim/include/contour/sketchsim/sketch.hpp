// Simulated logging sketches: known polylines (drift outlines, geological
// contacts, hatching, a scale bar) and labels drawn on a realistic page, then
// "photographed" (perspective, cap-lamp light, shadow, blur, noise, JPEG).
// The ground truth comes back with the photo, in photo pixels (x right, y
// down, a pixel's centre at its integer coordinates).
//
// For tests and benchmarks of vectorization and capture; not part of the core.
#pragma once

#include "contour/image.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace contour::sketchsim {

struct SketchOptions {
    uint64_t seed = 1;
    int32_t width = 1600;  // photo size in pixels
    int32_t height = 1200;
    bool pencil = false;         // graphite (grey, grainy, thinner) instead of ink
    bool squared_paper = false;  // light-blue grid under the drawing
    double perspective = 0.0;    // 0: the page fills the photo; up to ~0.08: corner jitter, fraction of the side
    double light_falloff = 0.0;  // 0..0.6: darkening away from the cap-lamp spot
    double shadow = 0.0;         // 0..0.5: darkening of one side of a soft edge
    double blur_sigma = 0.0;     // pixels
    double noise_sigma = 0.0;    // grey levels
    int32_t jpeg_quality = 0;    // 0: no JPEG round trip
    int32_t labels = 3;
    int32_t specks = 10;
    int32_t smudges = 1;
    bool hatching = true;
    bool scale_bar = true;
    bool face_outline = true;  // a drift face profile with contacts ending on its walls
};

// A varied but reproducible member of a test set: seed picks every option.
SketchOptions varied_sketch_options(uint64_t seed, int32_t width = 1600, int32_t height = 1200);

struct LabelBox {
    std::string text;
    std::array<Vec2, 4> corners{};  // photo pixels, top-left, top-right, bottom-right, bottom-left of the text
};

struct SimulatedSketch {
    Image photo;                   // bgr8, as the camera saw it (after the JPEG round trip, if any)
    std::vector<uint8_t> encoded;  // the JPEG (or, without JPEG, PNG) file's bytes
    std::vector<Polyline2> lines;  // ground-truth centre lines, kind set
    std::vector<LabelBox> labels;
    std::array<Vec2, 4> page_corners{};  // the drawing's corners in the photo, TL, TR, BR, BL
    Eigen::Matrix3d page_to_photo = Eigen::Matrix3d::Identity();  // homography, page pixels to photo pixels
    double stroke_width = 0.0;           // page pixels
};

// Throws std::invalid_argument for sizes below 64 pixels (a tool, not the core).
SimulatedSketch generate_sketch(const SketchOptions& options);

// Draws exactly the given lines (page pixels, kind set, ids kept) instead of
// random ones, then labels and dirt where no line runs, and photographs the
// page as generate_sketch does; face_outline, hatching and scale_bar are not
// used. The same options give the same photo (OpenCV's RNG is reseeded from
// options.seed). The returned lines are the given ones in photo pixels, in their order.
// Errors (no throw): Errc::invalid_argument for a page below 64 pixels, a line
// of fewer than two points or a point that is not finite or off any page;
// Errc::internal if OpenCV fails.
Result<SimulatedSketch> render_given_lines(std::span<const Polyline2> lines, const SketchOptions& options);

}  // namespace contour::sketchsim
