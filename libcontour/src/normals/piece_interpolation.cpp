#include "piece_interpolation.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace contour::normals {
namespace {

constexpr double kReliabilityFloor = 0.05;

Vec3 any_perpendicular(const Vec3& v)
{
    const Vec3 axis = std::abs(v.x()) < 0.6 ? Vec3::UnitX() : (std::abs(v.y()) < 0.6 ? Vec3::UnitY() : Vec3::UnitZ());
    return v.cross(axis).normalized();
}


// The unit normal alpha unit(l x p) + beta p of a section-frame code (alpha, beta).
// m = l x p is perpendicular to the unit p, so the norm of the sum is
// |(alpha, beta)|: one scale for both terms, no second norm.
inline Vec3 decode_in_section(double alpha, double beta, const Vec3& l, const Vec3& p)
{
    const Vec3 m = l.cross(p);
    const double mm = m.squaredNorm();
    const double cc = alpha * alpha + beta * beta;
    if (!(mm > 1e-18) || !(cc > 1e-24)) return p;
    const double inv = 1.0 / std::sqrt(cc);
    return (alpha * inv / std::sqrt(mm)) * m + (beta * inv) * p;
}

}  // namespace

Vec3 encode_normal(const Vec3& normal, const Vec3& l, const PieceFrame& frame)
{
    if (frame.section_frame) {
        const Vec3 m = l.cross(frame.plane_normal);
        const double mn = m.norm();
        if (mn < 1e-9) return Vec3(0.0, 1.0, 0.0);  // segment along the plane normal: cannot happen on a section
        Vec3 code(normal.dot(m / mn), normal.dot(frame.plane_normal), 0.0);
        const double cn = code.norm();
        return cn > 1e-12 ? Vec3(code / cn) : Vec3(1.0, 0.0, 0.0);
    }
    Vec3 t = normal.cross(l);
    const double tn = t.norm();
    return tn > 1e-12 ? Vec3(t / tn) : any_perpendicular(l);
}

Vec3 decode_normal(const Vec3& code, const Vec3& l, const PieceFrame& frame)
{
    if (frame.section_frame) return decode_in_section(code.x(), code.y(), l, frame.plane_normal);
    const Vec3 n = l.cross(code);
    const double nn = n.norm();
    if (nn > 1e-12) return n / nn;
    return any_perpendicular(l);
}

void piece_controls(const Network& net, int32_t piece_index, const std::vector<NodeEstimate>& nodes, const PinLookup& pins,
                    const PieceFrame& frame, int32_t own_variable, std::vector<Control>& controls)
{
    const Piece& piece = net.pieces[static_cast<size_t>(piece_index)];
    const WorkingPolyline& w = net.polylines[static_cast<size_t>(piece.polyline)];
    const int32_t segments = w.segment_count();
    controls.clear();
    // A coplanar node carries only the in-section normal, at no confidence.
    const Vec3 in_section = frame.section_frame ? Vec3(1.0, 0.0, 0.0) : frame.plane_normal;
    auto node_code = [&](const NodeEstimate& e, int32_t s) {
        return e.coplanar ? in_section : encode_normal(e.normal, w.segment_direction(s), frame);
    };
    if (piece.node_begin >= 0) {
        const int32_t s = piece.segment(0, segments);
        const NodeEstimate& e = nodes[static_cast<size_t>(piece.node_begin)];
        controls.push_back({0.0, node_code(e, s), ControlKind::node, piece.node_begin, e.reliability, s});
    }
    double arc = 0.0;
    bool pinned = false;
    for (int32_t k = 0; pins.any_on(piece.polyline) && k < piece.segment_count; ++k) {
        const int32_t s = piece.segment(k, segments);
        const double length = w.segment_length(s);
        if (const Vec3* pin = pins(piece.polyline, s)) {
            controls.push_back({arc + 0.5 * length, encode_normal(pin->normalized(), w.segment_direction(s), frame),
                                ControlKind::pin, -1, 1.0, s});
            pinned = true;
        }
        arc += length;
    }
    if (piece.node_end >= 0) {
        const int32_t s = piece.segment(piece.segment_count - 1, segments);
        const NodeEstimate& e = nodes[static_cast<size_t>(piece.node_end)];
        controls.push_back({piece.length, node_code(e, s), ControlKind::node, piece.node_end, e.reliability, s});
    }
    if (piece.node_begin < 0 && piece.node_end < 0 && !pinned) {
        // Meets nothing and nobody pinned it: the in-section normal (world: the
        // plane normal as tangent gives the same), its sign a variable of its own.
        controls.push_back({0.0, in_section, ControlKind::free_piece, own_variable, 0.0, piece.segment(0, segments)});
    }
}

namespace {

// The common piece, spelt out in the section frame's two code components:
// two controls, the first at the piece's start, no pin on the polyline. The
// same blend and sign rule as the general loop below, without its search
// for the controls around each segment.
void interpolate_between_two(const Piece& piece, const WorkingPolyline& w, const Control& first, const Control& second,
                             double first_sign, double second_sign, const Vec3& p, std::span<Vec3> out)
{
    const int32_t segments = w.segment_count();
    const double second_x = second.code.x() * second_sign, second_y = second.code.y() * second_sign;
    double ax = first.code.x() * first_sign, ay = first.code.y() * first_sign;
    double bx = second_x, by = second_y;
    if (ax * bx + ay * by < 0.0) {  // the sign rule: the less reliable control gives way
        if (first.reliability >= second.reliability) bx = -bx, by = -by;
        else ax = -ax, ay = -ay;
    }
    const double ra = std::max(first.reliability, kReliabilityFloor);
    const double rb = std::max(second.reliability, kReliabilityFloor);
    const double from = first.arc;
    const double to = second.arc;
    double arc = 0.0;
    int32_t s = piece.first_segment;
    for (int32_t k = 0; k < piece.segment_count; ++k, s = s + 1 < segments ? s + 1 : 0) {
        const double length = w.segment_length(s);
        const double at = arc + 0.5 * length;
        arc += length;
        double cx = second_x, cy = second_y;  // at or past the second control: it alone
        if (at < to) {
            const double weight = to > from ? (at - from) / (to - from) : 0.5;
            const double wa = (1.0 - weight) * ra;
            const double wb = weight * rb;
            cx = wa * ax + wb * bx;
            cy = wa * ay + wb * by;
            if (cx * cx + cy * cy < 1e-18 * (wa + wb) * (wa + wb)) {
                cx = weight < 0.5 ? ax : bx;
                cy = weight < 0.5 ? ay : by;
            }
        }
        out[static_cast<size_t>(k)] = decode_in_section(cx, cy, w.segment_direction(s), p);
    }
}

}  // namespace

void interpolate_piece(const Network& net, int32_t piece_index, std::span<const Control> oriented,
                       const PieceFrame& frame, const PinLookup& pins, std::span<Vec3> out, std::span<const int8_t> signs)
{
    const Piece& piece = net.pieces[static_cast<size_t>(piece_index)];
    const WorkingPolyline& w = net.polylines[static_cast<size_t>(piece.polyline)];
    const int32_t segments = w.segment_count();
    const bool wraps = w.closed && piece.node_begin < 0 && oriented.size() > 1;
    const bool any_pin = pins.any_on(piece.polyline);
    // The oriented code of control k (a sign of +1 or -1 changes no bit but the sign).
    auto sign_of = [&](size_t k) { return signs.empty() ? 1.0 : static_cast<double>(signs[k]); };
    if (frame.section_frame && !any_pin && !wraps && oriented.size() == 2 && oriented[0].arc <= 0.0) {
        interpolate_between_two(piece, w, oriented[0], oriented[1], sign_of(0), sign_of(1), frame.plane_normal, out);
        return;
    }
    double arc = 0.0;
    size_t next = 0;  // first control with arc > the current position
    int32_t s = piece.first_segment;
    for (int32_t k = 0; k < piece.segment_count; ++k, s = s + 1 < segments ? s + 1 : 0) {
        const Vec3& l = w.segment_direction(s);
        const double length = w.segment_length(s);
        const double at = arc + 0.5 * length;
        arc += length;
        if (const Vec3* pin = any_pin ? pins(piece.polyline, s) : nullptr) {
            out[static_cast<size_t>(k)] = pin->normalized();  // a pinned normal is never changed
            continue;
        }
        while (next < oriented.size() && oriented[next].arc <= at) ++next;
        constexpr size_t kNone = ~size_t{0};
        const size_t before_index = next > 0 ? next - 1 : (wraps ? oriented.size() - 1 : kNone);
        const size_t after_index = next < oriented.size() ? next : (wraps ? 0 : kNone);
        const Control* before = before_index != kNone ? &oriented[before_index] : nullptr;
        const Control* after = after_index != kNone ? &oriented[after_index] : nullptr;
        Vec3 code;
        if (before == nullptr && after == nullptr) {
            code = frame.section_frame ? Vec3(1.0, 0.0, 0.0) : frame.plane_normal;
        } else if (before == nullptr || after == nullptr || before == after) {
            const size_t only = before != nullptr ? before_index : after_index;
            code = oriented[only].code * sign_of(only);
        } else {
            double from = before->arc;
            double to = after->arc;
            if (from > at) from -= piece.length;  // wrapped around a closed loop
            if (to < at) to += piece.length;
            const double weight = to > from ? (at - from) / (to - from) : 0.5;
            Vec3 a = before->code * sign_of(before_index);
            Vec3 b = after->code * sign_of(after_index);
            if (a.dot(b) < 0.0) {
                // The sign rule: align the less reliable control with the other.
                if (before->reliability >= after->reliability) b = -b;
                else a = -a;
            }
            // Weighted by reliability as well as distance: a node whose PCA is
            // poor (a shallow crossing) gives way to a sure one nearby.
            const double wa = (1.0 - weight) * std::max(before->reliability, kReliabilityFloor);
            const double wb = weight * std::max(after->reliability, kReliabilityFloor);
            // Decoding normalises, so the blend is left unscaled (wa + wb >= the floor).
            code = wa * a + wb * b;
            if (code.squaredNorm() < 1e-18 * (wa + wb) * (wa + wb)) code = weight < 0.5 ? a : b;
        }
        out[static_cast<size_t>(k)] = decode_normal(code, l, frame);
    }
}

}  // namespace contour::normals
