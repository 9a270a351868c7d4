// How well vectorized polylines match a simulated sketch's ground truth.
#pragma once

#include "contour/sketchsim/sketch.hpp"
#include "contour/vectorize/vectorize.hpp"

#include <string>
#include <vector>

namespace contour::sketchsim {

struct SketchScore {
    // Skeleton level, sampled every half pixel along the lines.
    double precision = 0.0;  // share of found line length within tolerance of a true line
    double recall = 0.0;     // share of true line length within tolerance of a found line
    double found_length = 0.0, true_length = 0.0;
    // Polyline level: a line is matched when 95 % of it lies within tolerance.
    int32_t true_lines = 0, found_lines = 0;
    int32_t matched_true = 0, matched_found = 0;
    double hausdorff_median = 0.0;  // over true lines: distance from the line to the found ones (capped at 50 px)
    double hausdorff_max = 0.0;
    // Labels: a label is flagged when a text region covers its centre.
    int32_t labels = 0, labels_flagged = 0;
};

SketchScore score_sketch(const SimulatedSketch& truth, const std::vector<Polyline2>& found,
                         const std::vector<TextRegion>& text, double tolerance = 2.0);

std::string to_string(const SketchScore& score);

}  // namespace contour::sketchsim
