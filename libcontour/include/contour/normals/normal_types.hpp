// Inputs and outputs of the cross-contour normal estimation (paper section 5).
#pragma once

#include "contour/polyline.hpp"

#include <cstdint>
#include <vector>

namespace contour {

// How normals are estimated. `improved` is the method of this library; the
// other presets reproduce the paper's baseline for comparison (its Table 1).
enum class NormalMethod : int32_t {
    // Improved PCA honouring pins, tangent interpolation in each section's own
    // frame, reliability-ordered reorientation seeded from the pins.
    improved = 0,
    // "Standard PCA": pins ignored, tangents interpolated in world space as in
    // the paper's section 5.2, plain breadth-first reorientation from the first node.
    standard_pca = 1,
};

// What the polylines outline; decides the global sign of a part without pins.
enum class SurfaceKind : int32_t {
    closed_body = 0,   // normals point out of the enclosed volume
    open_surface = 1,  // normals point up (positive RL); see docs/NORMALS.md
};

struct NormalOptions {
    NormalMethod method = NormalMethod::improved;
    SurfaceKind surface = SurfaceKind::closed_body;
    // Polylines passing within this distance (metres) cross. 0: 0.5 % of the
    // data's bounding-box diagonal.
    double crossing_tolerance = 0.0;
    // Segments longer than this are subdivided before the network is built.
    // 0: 5 % of the diagonal.
    double max_segment_length = 0.0;
    // Neighbourhood radius for the directions at a node (chords, robust to
    // digitisation noise). 0: twice the crossing tolerance.
    double neighbourhood_radius = 0.0;
    // Nodes with PCA reliability below this are reported as doubtful.
    double doubtful_reliability = 0.25;
    // At most this many pin suggestions are returned.
    int32_t max_suggestions = 10;
};

// An a-priori normal for one segment (the segment that starts at `segment`,
// numbered as in the input polyline). It never flips.
struct SegmentPin {
    int64_t polyline_id = 0;
    int32_t segment = 0;
    Vec3 normal = Vec3::Zero();
};

// One node of the intersection graph G(V, E).
struct NodeReport {
    Vec3 position = Vec3::Zero();
    Vec3 normal = Vec3::Zero();  // oriented, unit
    double reliability = 0.0;    // 0..1: how well the neighbourhood fits a plane
    int32_t degree = 0;          // polyline pieces meeting here
    bool has_pinned_neighbour = false;
};

enum class DoubtReason : int32_t {
    low_reliability = 1,      // the neighbourhood at the node hardly fits a plane
    contradicting_cycle = 2,  // orientation around a cycle of the graph disagrees
    pin_conflict = 3,         // two pins disagree along the pieces between them
    weak_orientation = 4,     // oriented only through weak evidence
};

struct Doubt {
    DoubtReason reason = DoubtReason::low_reliability;
    int32_t node = -1;          // a node index into NormalResult::nodes, or -1
    int64_t polyline_id = 0;    // the polyline concerned
    int32_t segment = -1;       // a segment of it, or -1
    double severity = 0.0;      // higher: look here first
};

// Where one pin would settle the most: pin `segment` of `polyline_id`.
struct PinSuggestion {
    int64_t polyline_id = 0;
    int32_t segment = 0;
    Vec3 current_normal = Vec3::Zero();  // the estimate now: confirm it, or pin its opposite
    double settled_length = 0.0;         // metres of polylines whose orientation the pin decides
    double score = 0.0;                  // the ranking value, higher first
};

struct NormalStats {
    int32_t polylines = 0;
    int32_t nodes = 0;        // intersection nodes
    int32_t pieces = 0;       // polyline pieces between nodes (graph edges)
    int32_t components = 0;   // connected parts of the graph
    int32_t pinned_segments = 0;
    double tolerance = 0.0;   // the crossing tolerance used
};

struct NormalResult {
    // Per input polyline (same order), per input vertex / segment: unit outward normals.
    std::vector<std::vector<Vec3>> vertex_normals;
    std::vector<std::vector<Vec3>> segment_normals;
    std::vector<NodeReport> nodes;
    std::vector<Doubt> doubts;              // most severe first
    std::vector<PinSuggestion> suggestions; // best first
    NormalStats stats;
};

}  // namespace contour
