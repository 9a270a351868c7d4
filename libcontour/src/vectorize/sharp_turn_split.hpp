// Step 10: lines wrongly joined by the tracing (a contact running into the
// drift outline) are broken where the simplified polyline turns sharply: a
// hand-drawn line does not turn by more than a right angle at one place.
#pragma once

#include "spur_removal.hpp"

#include <vector>

namespace contour::detail {

// Splits where the line turns by more than max_turn_degrees, measured between
// the chords `window` long before and after each vertex: where two strokes
// meet at an acute angle, thinning rounds the tip into a few vertices that
// each turn less. Of sharp vertices closer than `window`, the sharpest is the
// cut. A closed chain with such a vertex opens there.
std::vector<Chain> split_at_sharp_turns(const Chain& chain, double max_turn_degrees, double window);

}  // namespace contour::detail
