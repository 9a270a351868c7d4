// Vectorization (paper section 4): a photographed logging sketch to clean
// polylines in the input image's pixel coordinates (x right, y down; a pixel's
// centre is at its integer coordinates, as in OpenCV).
//
// Steps, one file each in src/vectorize/: crop (rectangle or four corners with
// perspective rectification), grayscale, illumination flattening, bilateral
// filter, Otsu threshold, one erosion + one dilation, lookup-table thinning with
// Rosenfeld post-processing, classification of connected components (text,
// specks and smudges are not lines), tracing with junctions as shared end
// points, spur removal, Douglas-Peucker, splitting at sharp turns.
#pragma once

#include "contour/image.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"
#include "contour/vectorize/vectorize_options.hpp"

#include <array>
#include <optional>
#include <vector>

namespace contour {

// Which part of the photo holds the drawing.
struct CropRegion {
    enum class Mode : int32_t { whole = 0, rectangle = 1, corners = 2 };
    Mode mode = Mode::whole;
    int32_t x = 0, y = 0, width = 0, height = 0;  // rectangle: left, top, width, height in pixels
    // corners: the drawing's corners in the photo, top-left, top-right,
    // bottom-right, bottom-left of the drawing; rectified before processing.
    std::array<Vec2, 4> corners{};

    static CropRegion whole_image() { return {}; }
    static CropRegion rectangle_of(int32_t left, int32_t top, int32_t w, int32_t h);
    static CropRegion corners_of(const std::array<Vec2, 4>& corners);
};

// Lettering found on the sketch, reported instead of traced: the corners of
// its box in input-image pixels (clockwise from top-left of the working image).
struct TextRegion {
    std::array<Vec2, 4> corners{};
    int32_t components = 0;  // glyph-sized pieces of ink in it
};

struct VectorizeStats {
    int32_t components = 0;  // connected pieces of ink
    int32_t line_components = 0;
    int32_t text_components = 0;
    int32_t specks = 0;
    int32_t smudges = 0;
    double stroke_width = 0.0;  // median over line components, working-image pixels
    double threshold = 0.0;     // Otsu's, on the flattened image
};

struct VectorizeResult {
    std::vector<Polyline2> polylines;  // ids 0, 1, 2, ...; kind unknown (the sketch does not say)
    std::vector<TextRegion> text_regions;
    VectorizeStats stats;
};

// options: nullopt takes default_vectorize_options() of the cropped size.
Result<VectorizeResult> vectorize_image(const ImageView& image, const CropRegion& crop = CropRegion::whole_image(),
                                        const std::optional<VectorizeOptions>& options = std::nullopt);

// Smallest drawing the pipeline accepts (pixels per side).
inline constexpr int32_t kMinVectorizeSide = 16;

}  // namespace contour
