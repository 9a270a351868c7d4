// The state behind NormalEstimator, shared by its translation units.
//
// Variables (unknown signs) are numbered: nodes [0, N), one anchor per
// component [N, N + C), one per piece [N + C, N + C + P) for pieces that meet
// no node.
#pragma once

#include "ball_sums.hpp"
#include "contour/normals/normal_estimator.hpp"
#include "flat_lists.hpp"
#include "network.hpp"
#include "node_pca.hpp"
#include "orientation.hpp"
#include "piece_interpolation.hpp"

#include <memory>
#include <vector>

namespace contour::normals {

struct ComponentState {
    std::vector<int32_t> nodes;
    std::vector<int32_t> pieces;
    std::vector<int32_t> polylines;
    std::vector<int32_t> variables;    // nodes, anchor, free pieces: the unknown signs, ascending
    std::vector<Relation> sorted;      // the component's relations, strongest first
    std::vector<Relation> frustrated;  // relations the final orientation contradicts
    bool frustrated_stale = true;      // orientation changed since `frustrated` was found
    bool anchored = false;             // oriented by pins
    double margin = 0.0;               // |global sign score| when not anchored
};

// A piece's control variables and the signs its normals stand for now
// (piece_signs times piece_flip), flat, so that re-orienting a large
// component compares signs without visiting every piece's vectors.
// count -1: not kept (a pin among the controls, more than kMaxControls, or stale).
struct PieceSignature {
    static constexpr size_t kMaxControls = 2;
    int32_t variable[kMaxControls] = {-1, -1};
    int8_t sign[kMaxControls] = {0, 0};
    int8_t count = -1;
};

struct EstimatorState {
    NormalOptions options;
    std::vector<Polyline3> input;  // empty for estimate_normals, which never reads it back
    Network net;
    bool improved = true;
    double radius = 0.0;

    // Pins per polyline and input segment (empty vectors: no pin on that polyline).
    std::vector<std::vector<char>> pinned;
    std::vector<std::vector<Vec3>> pin_normal;
    int32_t pin_count = 0;

    std::vector<NodeEstimate> node_estimates;
    std::vector<PieceFrame> frames;
    FlatLists<Control> controls;           // per piece
    FlatLists<Relation> piece_relations;   // per piece
    // Per segment of a piece, as interpolated with the control signs in
    // piece_signs; the oriented normal is that times piece_flip. When only a
    // piece's overall sign changes, the flip is toggled instead of
    // interpolating again (interpolation is odd in the signs, so the result
    // is the same to the bit) and without touching every normal.
    // Per piece; a piece's normals are empty until it is first interpolated.
    FlatLists<Vec3> piece_normals;
    FlatLists<int8_t> piece_signs;
    std::vector<int8_t> piece_flip;
    std::vector<PieceSignature> piece_signature;
    std::vector<ComponentState> components;

    std::vector<int32_t> parent;
    std::vector<int8_t> parity;
    std::vector<int32_t> cluster_parent;  // scratch of settle_weak_clusters
    std::vector<double> cluster_link;
    std::vector<char> cluster_flip;
    std::vector<int32_t> cluster_slot;
    std::vector<char> piece_changed;  // scratch of resort_component
    std::vector<Control> scratch_controls;
    std::vector<Relation> scratch_relations;
    std::vector<Vec3> scratch_normals;  // of materialise_polyline
    std::unique_ptr<BallSums> ball_sums;  // for the local centre of the global sign rule, built on first use
    BallMeans local_centres;
    OrientationOutcome outcome;

    NormalResult result;
    std::vector<char> polyline_dirty;
    bool reports_dirty = true;

    int32_t node_count() const { return static_cast<int32_t>(net.nodes.size()); }
    int32_t anchor_of(int32_t component) const { return node_count() + component; }
    int32_t piece_variable(int32_t piece) const
    {
        return node_count() + static_cast<int32_t>(components.size()) + piece;
    }
    int32_t variable_of(const Control& c, int32_t component) const
    {
        return c.kind == ControlKind::pin ? anchor_of(component) : c.variable;
    }
    Vec3 piece_normal(int32_t piece, int32_t k) const
    {
        const Vec3& n = piece_normals[static_cast<size_t>(piece)][static_cast<size_t>(k)];
        return piece_flip[static_cast<size_t>(piece)] > 0 ? n : Vec3(-n);
    }
    const Vec3* pin_of(int32_t polyline, int32_t working_segment) const;
    PinLookup pin_lookup() const;
};

// Doubtful places and the pins that would settle the most (doubts.cpp).
void report_doubts(const EstimatorState& state, std::vector<Doubt>& doubts, std::vector<PinSuggestion>& suggestions);

}  // namespace contour::normals
