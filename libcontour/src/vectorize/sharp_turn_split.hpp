// Step 10: lines wrongly joined by the tracing (a contact running into the
// drift outline) are broken where the simplified polyline turns sharply: a
// hand-drawn line does not turn by more than a right angle in one vertex.
#pragma once

#include "spur_removal.hpp"

#include <vector>

namespace contour::detail {

// Splits at every vertex turning by more than max_turn_degrees. A closed chain
// with such a vertex opens there.
std::vector<Chain> split_at_sharp_turns(const Chain& chain, double max_turn_degrees);

}  // namespace contour::detail
