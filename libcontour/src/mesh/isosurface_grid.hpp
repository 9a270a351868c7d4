// The lattice marching cubes samples: node positions, node/edge/cell keys, node values.
//
// Keys pack (i, j, k) into 20 bits each, so sorting keys sorts cells in slab order (k, then j,
// then i) and an edge key is its lower node's key times four plus its axis. Both samplers
// (narrow band and full grid) share this, which is what makes their outputs identical.
#pragma once

#include "contour/polyline.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace contour::detail {

struct IsosurfaceGrid {
    Eigen::AlignedBox3d region;
    Vec3 first_node = Vec3::Zero();  // absolute position of node (0, 0, 0)
    double cell_size = 0;
    std::array<int64_t, 3> cells{};  // node indices run 0..cells[a]; nodes 0 and cells[a] lie outside the region

    static constexpr int key_bits = 20;

    static uint64_t node_key(int64_t i, int64_t j, int64_t k)
    {
        return (static_cast<uint64_t>(k) << (2 * key_bits)) | (static_cast<uint64_t>(j) << key_bits) |
               static_cast<uint64_t>(i);
    }
    static std::array<int64_t, 3> node_index(uint64_t key)
    {
        const uint64_t mask = (uint64_t{1} << key_bits) - 1;
        return {static_cast<int64_t>(key & mask), static_cast<int64_t>((key >> key_bits) & mask),
                static_cast<int64_t>(key >> (2 * key_bits))};
    }
    static uint64_t edge_key(uint64_t lower_node, int axis) { return (lower_node << 2) | static_cast<uint64_t>(axis); }

    Vec3 node_position(int64_t i, int64_t j, int64_t k) const
    {
        return first_node + cell_size * Vec3(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k));
    }

    // Signed distance to the region: negative inside. Exact, so 1-Lipschitz.
    double region_distance(const Vec3& p) const
    {
        const Vec3 q = (p - region.center()).cwiseAbs() - region.sizes() / 2;
        return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }

    // The value marching cubes sees: f clipped to the region. Outside the region the distance
    // alone is used (f is not needed to know the node is outside).
    static double clipped(double field_value, double region_distance) { return std::max(field_value, region_distance); }
};

// Node values of the 8 corners of cell (i, j, k), in cube_polygonizer's corner order.
template <class Lookup>
std::array<double, 8> cell_corner_values(int64_t i, int64_t j, int64_t k, int64_t step, const Lookup& value_at)
{
    std::array<double, 8> values{};
    for (int c = 0; c < 8; ++c)
        values[static_cast<size_t>(c)] = value_at(i + step * (c & 1), j + step * ((c >> 1) & 1), k + step * ((c >> 2) & 1));
    return values;
}

}  // namespace contour::detail
