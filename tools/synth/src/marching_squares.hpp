// Marching squares: the zero set of a field over a rectangular window, as
// chains of points on the cell edges, each crossing refined on its edge.
#pragma once

#include "contour/polyline.hpp"

#include <functional>
#include <vector>

namespace contour::synth::detail {

// The window [-half_u, half_u] x [-half_v, half_v] in cells_u x cells_v cells.
struct WindowGrid {
    double half_u = 0.0;
    double half_v = 0.0;
    int cells_u = 1;
    int cells_v = 1;
};

struct Chain {
    std::vector<Vec2> points;  // window coordinates (s, t)
    bool closed = false;       // open chains start and end on the window border
};

using PlaneField = std::function<double(const Vec2&)>;

// Chains of field == 0 with the negative side (inside) on their left. Saddle
// cells are resolved by the field at the cell centre; crossings are refined to
// |field| <= value_tolerance.
std::vector<Chain> trace_zero_set(const PlaneField& field, const WindowGrid& grid, double value_tolerance);

}  // namespace contour::synth::detail
