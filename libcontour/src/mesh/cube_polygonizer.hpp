// The surface inside one grid cell as closed loops of crossed cell edges.
//
// Corner c sits at offset (c & 1, c >> 1 & 1, c >> 2 & 1); a corner is inside when its value is
// negative (zero counts as outside). Edge e = 4 * axis + q runs along `axis` from the corner
// with offset q & 1 on axis + 1 and q >> 1 on axis + 2 (axes mod 3). Each face contributes the
// segments joining its crossed edges; ambiguous faces use the asymptotic decider, a function of
// that face's four values alone, so the two cells sharing a face draw the same segments and the
// mesh is watertight. Loops and triangles run counter-clockwise seen from outside (f > 0).
#pragma once

#include <array>
#include <cstdint>

namespace contour::detail {

struct CellPolygons {
    int loop_count = 0;
    std::array<uint8_t, 4> loop_length{};  // at most four loops in a cube
    std::array<uint8_t, 12> edges{};       // the loops one after another
    // Each loop triangulated without a diagonal between two edges of one cube face: the cell
    // across that face may hold the same two vertices, and a diagonal drawn on both sides
    // would be an edge of four triangles. A loop that admits no such triangulation (possible
    // only with two or more ambiguous faces) is fanned around an extra vertex inside the cell,
    // numbered `centre_vertex`.
    int triangle_count = 0;
    std::array<std::array<uint8_t, 3>, 12> triangles{};
    int centre_loop = -1;  // the loop fanned around the centre vertex, if any
};

inline constexpr uint8_t centre_vertex = 12;

CellPolygons polygonize_cell(const std::array<double, 8>& corner_values);

// Whether two cell edges lie on a common cube face.
bool edges_share_face(int a, int b);

// The corners at the two ends of cell edge `edge` (the lower along its axis first).
std::array<int, 2> cell_edge_corners(int edge);

inline bool is_inside(double value) { return value < 0; }

}  // namespace contour::detail
