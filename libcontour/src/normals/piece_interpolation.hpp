// Normals along one polyline piece (paper section 5.2): tangents known at the
// piece's control points (its end nodes and pinned segments) are interpolated
// by arc length with the sign rule, and n_i = l_i x t_i.
//
// Beyond the paper: for a planar section the tangent is carried in the
// section's own frame (p, l x p) rather than in world coordinates, so a piece
// that turns a corner between two nodes keeps the surface's dip against the
// section instead of losing it. Controls are stored as "codes": (alpha, beta,
// 0) with n = alpha * unit(l x p) + beta * p in the section frame, or the
// world tangent t with n = l x t.
#pragma once

#include "network.hpp"
#include "node_pca.hpp"

#include <span>
#include <vector>

namespace contour::normals {

enum class ControlKind : int8_t { node = 0, pin = 1, free_piece = 2 };

struct Control {
    double arc = 0.0;           // position along the piece
    Vec3 code = Vec3::Zero();   // unit, see above
    ControlKind kind = ControlKind::node;
    int32_t variable = -1;      // node index (kind node) or the piece's own variable
    double reliability = 1.0;
    int32_t working_segment = -1;  // the segment it sits on (pins)
};

struct PieceFrame {
    bool section_frame = true;  // false: world tangents (non-planar polyline or standard PCA)
    Vec3 plane_normal = Vec3::UnitZ();
};

inline PieceFrame frame_of(const WorkingPolyline& w, bool improved) { return {improved && w.planar, w.plane_normal}; }

Vec3 encode_normal(const Vec3& normal, const Vec3& direction, const PieceFrame& frame);
Vec3 decode_normal(const Vec3& code, const Vec3& direction, const PieceFrame& frame);

// The controls of a piece in arc order, into `controls` (cleared first).
// `own_variable` is used for a piece with no node and no pin, whose
// orientation is then a variable of its own.
void piece_controls(const Network& net, int32_t piece, const std::vector<NodeEstimate>& nodes, const PinLookup& pins,
                    const PieceFrame& frame, int32_t own_variable, std::vector<Control>& controls);

// Segment normals of the piece (one per segment, in piece order: the span
// holds the piece's segment count) from its controls, each code oriented by
// its sign (signs[k], +1 or -1; all +1 when `signs` is empty: the codes are
// already oriented), weighted by distance and reliability.
// Where two neighbouring controls disagree in sign, the less reliable one
// is flipped for that stretch: the disagreement is reported elsewhere.
void interpolate_piece(const Network& net, int32_t piece, std::span<const Control> controls, const PieceFrame& frame,
                       const PinLookup& pins, std::span<Vec3> segment_normals, std::span<const int8_t> signs = {});

}  // namespace contour::normals
