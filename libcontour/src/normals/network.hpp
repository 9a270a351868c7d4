// The intersection graph G(V, E) of paper section 5.1: nodes where polylines
// cross or pass within a tolerance, edges ("pieces") the polyline runs
// between them.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace contour::normals {

// A polyline as the estimator works on it: duplicates removed, long segments
// subdivided, a vertex inserted wherever it meets a node. Maps back to the
// input numbering so that results are reported per input vertex and segment.
struct WorkingPolyline {
    int64_t id = 0;
    bool closed = false;
    std::vector<Vec3> points;
    std::vector<int32_t> segment_original;  // per working segment: the input segment it lies on
    std::vector<int32_t> vertex_of_input;   // per input vertex: its working vertex
    std::vector<int32_t> node_of_vertex;    // per working vertex: node index or -1
    std::vector<int32_t> piece_of_segment;  // per working segment: the piece it belongs to
    // Per working segment, measured once the splits are in: length and unit
    // direction (UnitX for a zero-length segment), asked for over and over.
    std::vector<double> lengths;
    std::vector<Vec3> directions;
    int32_t input_vertex_count = 0;
    Vec3 plane_normal = Vec3::UnitZ();      // of the section the polyline was drawn on
    bool planar = false;                    // false also for a straight polyline

    int32_t segment_count() const
    {
        const auto n = static_cast<int32_t>(points.size());
        return closed ? n : n - 1;
    }
    int32_t input_segment_count() const { return closed ? input_vertex_count : input_vertex_count - 1; }
    const Vec3& segment_start(int32_t s) const { return points[static_cast<size_t>(s)]; }
    // A comparison, not a modulo: a division costs tens of cycles.
    const Vec3& segment_end(int32_t s) const
    {
        const size_t next = static_cast<size_t>(s) + 1;
        return points[next < points.size() ? next : 0];
    }
    double segment_length(int32_t s) const { return lengths[static_cast<size_t>(s)]; }
    const Vec3& segment_direction(int32_t s) const { return directions[static_cast<size_t>(s)]; }
};

// A run of consecutive working segments of one polyline between two nodes
// (or a free end, or all around a closed polyline that meets nothing).
struct Piece {
    int32_t polyline = 0;
    int32_t first_segment = 0;
    int32_t segment_count = 0;  // segments wrap around for closed polylines
    int32_t node_begin = -1;
    int32_t node_end = -1;
    double length = 0.0;

    // k < segment_count: the sum passes the polyline's end at most once.
    int32_t segment(int32_t k, int32_t polyline_segments) const
    {
        const int32_t s = first_segment + k;
        return s < polyline_segments ? s : s - polyline_segments;
    }
};

struct PieceEnd {
    int32_t piece = 0;
    bool at_begin = true;  // the piece leaves the node from its first vertex
};

struct Node {
    Vec3 position = Vec3::Zero();
    // Into Network::node_ends, sorted by (piece, at_begin) for determinism.
    std::span<const PieceEnd> ends;
};

struct Network {
    Network() = default;
    Network(Network&&) = default;
    Network& operator=(Network&&) = default;
    // Nodes' ends point into node_ends, so a copy would point into the original.
    Network(const Network&) = delete;
    Network& operator=(const Network&) = delete;

    std::vector<WorkingPolyline> polylines;
    std::vector<Node> nodes;
    // Every node's piece ends, node after node, in one array: a vector a node
    // cost an allocation and a free each.
    std::vector<PieceEnd> node_ends;
    // (input id, polyline index), ascending: finds a polyline by its id.
    std::vector<std::pair<int64_t, int32_t>> polyline_by_id;
    std::vector<Piece> pieces;
    std::vector<int32_t> component_of_piece;
    int32_t component_count = 0;
    double tolerance = 0.0;
    double diagonal = 0.0;
    // Working points, node positions and the centroid are relative to this
    // origin (the centre of the data's bounding box), so that mine-grid
    // coordinates (7e6 m) do not cost precision in the geometry.
    Vec3 origin = Vec3::Zero();
    Vec3 centroid = Vec3::Zero();  // of all vertices, relative to origin, for the global sign rule
};

struct NetworkSettings {
    double tolerance = 0.0;           // 0: 0.5 % of the diagonal
    double max_segment_length = 0.0;  // 0: 5 % of the diagonal
};

// Validates (finite coordinates, at least two distinct vertices, unique ids)
// and builds the network. Errors name the polyline and vertex.
Result<Network> build_network(const std::vector<Polyline3>& polylines, const NetworkSettings& settings);

// The index of the polyline with this id, or -1.
int32_t polyline_of_id(const Network& net, int64_t id);

// Bounding-box diagonal of all vertices (0 for no vertices).
double data_diagonal(const std::vector<Polyline3>& polylines);

}  // namespace contour::normals
