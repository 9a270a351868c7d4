#include "node_pca.hpp"

#include "scatter.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace contour::normals {

int32_t segment_at_end(const Network& net, const PieceEnd& end)
{
    const Piece& piece = net.pieces[static_cast<size_t>(end.piece)];
    const int32_t segments = net.polylines[static_cast<size_t>(piece.polyline)].segment_count();
    return piece.segment(end.at_begin ? 0 : piece.segment_count - 1, segments);
}

Vec3 direction_from_node(const Network& net, const PieceEnd& end, double radius)
{
    const Piece& piece = net.pieces[static_cast<size_t>(end.piece)];
    const WorkingPolyline& w = net.polylines[static_cast<size_t>(piece.polyline)];
    const int32_t segments = w.segment_count();
    const auto n = static_cast<int32_t>(w.points.size());
    const bool forward = end.at_begin;
    // Segments walked from the node: forwards from the piece's first, or
    // backwards from its last; `near` and `away` are a segment's vertices
    // on the node's side and away from it.
    int32_t s = forward ? piece.first_segment : piece.segment(piece.segment_count - 1, segments);
    auto near = [&](int32_t seg) -> const Vec3& { return w.points[static_cast<size_t>(forward ? seg : (seg + 1 < n ? seg + 1 : 0))]; };
    auto away = [&](int32_t seg) -> const Vec3& { return w.points[static_cast<size_t>(forward ? (seg + 1 < n ? seg + 1 : 0) : seg)]; };
    const Vec3 origin = near(s);
    // The point at arc length `radius` from the node (or the piece's far end):
    // continuous in the data, so nearby inputs give nearby directions.
    Vec3 far = away(s);
    double walked = 0.0;
    for (int32_t k = 0; k < piece.segment_count; ++k) {
        const Vec3& from = near(s);
        const Vec3& to = away(s);
        const double length = w.segment_length(s);
        far = to;
        if (walked + length >= radius) {
            if (length > 0.0 && radius > 0.0) far = from + (to - from) * ((radius - walked) / length);
            break;
        }
        walked += length;
        s = forward ? (s + 1 < segments ? s + 1 : 0) : (s > 0 ? s - 1 : segments - 1);
    }
    const Vec3 chord = far - origin;
    const double length = chord.norm();
    return length > 0.0 ? Vec3(chord / length) : Vec3::Zero();
}

namespace {

bool all_in_one_plane(const Network& net, const Node& node)
{
    if (node.ends.empty()) return false;
    constexpr double kParallel = 0.996;  // within 5 degrees
    const WorkingPolyline& first = net.polylines[static_cast<size_t>(net.pieces[static_cast<size_t>(node.ends.front().piece)].polyline)];
    if (!first.planar) return false;
    for (const PieceEnd& end : node.ends) {
        const WorkingPolyline& w = net.polylines[static_cast<size_t>(net.pieces[static_cast<size_t>(end.piece)].polyline)];
        if (!w.planar || std::abs(w.plane_normal.dot(first.plane_normal)) < kParallel) return false;
    }
    return true;
}

}  // namespace

NodeEstimate estimate_node(const Network& net, int32_t node_index, const NodePcaSettings& settings, const PinLookup& pins)
{
    const Node& node = net.nodes[static_cast<size_t>(node_index)];
    Scatter scatter;
    NodeEstimate estimate;
    const Vec3* a_pin = nullptr;
    for (const PieceEnd& end : node.ends) {
        const Vec3 l = direction_from_node(net, end, settings.radius);
        scatter.add(l);  // y_i = x_i - x0 = l_i
        if (!settings.honour_pins) continue;
        const Piece& piece = net.pieces[static_cast<size_t>(end.piece)];
        if (!pins.any_on(piece.polyline)) continue;  // the usual case: no need to find the segment
        const Vec3* pinned = pins(piece.polyline, segment_at_end(net, end));
        if (pinned == nullptr) continue;
        // Oriented neighbourhood point: vectors orthogonal to the pinned normal,
        // the piece direction and the cross tangent it implies.
        const Vec3 n = pinned->normalized();
        Vec3 v = n.cross(l);
        if (v.norm() > 1e-12) v.normalize();
        const Vec3 u = v.cross(n);
        scatter.add_pair(u, v);
        estimate.has_pin = true;
        a_pin = pinned;
    }
    if (!estimate.has_pin && all_in_one_plane(net, node)) {
        estimate.coplanar = true;
        estimate.reliability = 0.0;
        estimate.normal = net.polylines[static_cast<size_t>(net.pieces[static_cast<size_t>(node.ends.front().piece)].polyline)].plane_normal;
        return estimate;
    }
    // The closed-form 3 x 3 solver: plenty accurate for a normal, and several
    // times faster than the iterative one.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(scatter.matrix());
    const Eigen::Vector3d lambda = solver.eigenvalues().cwiseMax(0.0);
    estimate.normal = solver.eigenvectors().col(0);
    if (lambda(2) <= 0.0 || lambda(1) <= 1e-12 * lambda(2)) {
        // One direction only (a single piece, or collinear pieces): no plane.
        estimate.reliability = 0.0;
        estimate.normal = Vec3::UnitZ();
    } else {
        // Spread within the plane against across it: 1 for a right-angle
        // crossing, falling as the pieces become tangent or non-planar.
        estimate.reliability =
            std::clamp(std::sqrt(lambda(1) / lambda(2)) * (1.0 - std::sqrt(lambda(0) / lambda(1))), 0.0, 1.0);
    }
    if (a_pin != nullptr) {
        // Agreement with the pin settles the node; the pin also gives the sign.
        if (estimate.normal.dot(*a_pin) < 0.0) estimate.normal = -estimate.normal;
        estimate.reliability = std::max(estimate.reliability, std::abs(estimate.normal.dot(a_pin->normalized())));
    }
    return estimate;
}

}  // namespace contour::normals
