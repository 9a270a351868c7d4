// Parameters of every vectorization step in one place, with defaults derived
// from the size of the (cropped) drawing. Three kinds of parameter: sizes of
// things drawn on the sheet (cells, lettering, shortest line) scale with the
// drawing; sizes of the camera's pixel (noise filter, simplification, border
// band) do not; the rest are angles, grey levels or multiples of the stroke
// width measured on the page. The crop is the call's own argument.
#pragma once

#include "contour/vectorize/thinning.hpp"

#include <cstdint>

namespace contour {

struct VectorizeOptions {
    // Illumination flattening: the paper background is estimated at this many
    // pixels per cell (larger than any stroke is wide) and divided out, so a
    // cap-lamp spot or a shadow does not defeat the global threshold.
    int32_t background_cell = 32;
    // Bilateral filter (cv::bilateralFilter): smooths paper texture and JPEG
    // noise while keeping stroke edges.
    int32_t bilateral_diameter = 5;
    double bilateral_sigma_color = 25.0;
    double bilateral_sigma_space = 3.0;
    // Otsu's threshold is capped here (flattened paper is near 255): a nearly
    // blank page is not bimodal, and its noise must not become ink.
    double max_threshold = 215.0;
    // One erosion and one dilation of the page with a square of this odd side:
    // fills pinholes and gaps narrower than it inside a stroke.
    int32_t morphology_size = 3;
    // Guo-Hall keeps diagonal strokes two pixels thick that Zhang-Suen erases.
    ThinningRule thinning_rule = ThinningRule::guo_hall;
    // Lettering: components whose bounding box is at most this tall and wide.
    double text_max_size = 40.0;
    // Lines shorter than this (skeleton pixels) are specks, not lines.
    double min_line_length = 24.0;
    // Smudges: components whose mean stroke width exceeds this many times
    // the page's median stroke width.
    double smudge_width_ratio = 2.5;
    // Spurs (a free end joined to a junction) shorter than this many median
    // stroke widths are thinning artefacts, not lines.
    double spur_width_ratio = 2.5;
    // Douglas-Peucker tolerance in pixels.
    double simplify_tolerance = 0.9;
    // A polyline is split where it turns by more than this (degrees): lines
    // that meet at such an angle were drawn as two.
    double split_angle_degrees = 110.0;
    // Ink within this many pixels of the crop border is not traced (the edge
    // of a photographed page is dark); a line ending within two pixels of that
    // band touches the border.
    double border_margin = 3.0;
};

// Defaults for a drawing of width x height pixels (after cropping).
VectorizeOptions default_vectorize_options(int32_t width, int32_t height);

}  // namespace contour
