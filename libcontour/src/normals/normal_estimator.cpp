#include "contour/normals/normal_estimator.hpp"

#include "estimator_state.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <span>
#include <cmath>
#include <string>

namespace contour {

using normals::Control;
using normals::ControlKind;
using normals::EstimatorState;
using normals::Relation;

struct NormalEstimator::Impl : EstimatorState {};

namespace normals {

const Vec3* EstimatorState::pin_of(int32_t polyline, int32_t working_segment) const
{
    return PinLookup(net, pinned, pin_normal)(polyline, working_segment);
}

PinLookup EstimatorState::pin_lookup() const
{
    if (!improved) return {};  // the baseline ignores pins
    return PinLookup(net, pinned, pin_normal);
}

namespace {

// How far around a component its local centre reaches, as a part of the
// data's diagonal: about one drift-to-drift distance on a 150 m body.
constexpr double kLocalCentreReach = 0.05;
constexpr double kConfidentLink = 0.5;  // relations at least this sure bind a cluster (as in doubts.cpp)
// Relations through a pin rank from here up; estimates (|dot| times a
// reliability, both at most 1) stay below.
constexpr double kPinConfidence = 2.0;

void build_piece(EstimatorState& s, int32_t piece)
{
    const Piece& p = s.net.pieces[static_cast<size_t>(piece)];
    const int32_t component = s.net.component_of_piece[static_cast<size_t>(piece)];
    const PinLookup pins = s.pin_lookup();
    std::vector<Control>& controls = s.scratch_controls;
    piece_controls(s.net, piece, s.node_estimates, pins, s.frames[static_cast<size_t>(piece)], s.piece_variable(piece),
                   controls);
    s.controls.assign(static_cast<size_t>(piece), controls);
    s.piece_signs.clear(static_cast<size_t>(piece));  // controls changed: interpolate afresh
    s.piece_signature[static_cast<size_t>(piece)].count = -1;
    std::vector<Relation>& relations = s.scratch_relations;
    relations.clear();
    auto relate = [&](const Control& x, const Control& y, int32_t order) {
        const double dot = x.code.dot(y.code);
        Relation r;
        r.a = s.variable_of(x, component);
        r.b = s.variable_of(y, component);
        r.sign = dot >= 0.0 ? 1 : -1;
        const bool pinned = x.kind == ControlKind::pin || y.kind == ControlKind::pin;
        // Pins outrank every estimate; estimates weigh how well the tangent
        // carries over (|dot|) and how sure the nodes are.
        r.confidence = pinned ? kPinConfidence + std::abs(dot) : std::abs(dot) * std::sqrt(std::min(x.reliability, y.reliability));
        r.piece = piece;
        r.order = order;
        relations.push_back(r);
    };
    for (size_t k = 0; k + 1 < controls.size(); ++k) relate(controls[k], controls[k + 1], static_cast<int32_t>(k));
    const WorkingPolyline& w = s.net.polylines[static_cast<size_t>(p.polyline)];
    if (w.closed && p.node_begin < 0 && controls.size() > 1)
        relate(controls.back(), controls.front(), static_cast<int32_t>(controls.size()) - 1);
    s.piece_relations.assign(static_cast<size_t>(piece), relations);
}

// The global sign of an unanchored component: closed bodies by the divergence
// theorem, open surfaces up. Returns the score (> 0 keeps the current signs).
// The centre the divergence rule measures a component against: the mean of
// all data within a reach of the component. For a convex body that is near
// the body's centre; for a folded or bent one it stays inside the fold that
// the component belongs to, where the global centroid may lie outside the ore.
Vec3 local_centre(EstimatorState& s, std::span<const int32_t> pieces)
{
    const double reach = kLocalCentreReach * s.net.diagonal;
    Eigen::AlignedBox3d box;
    for (int32_t piece : pieces) {
        const Piece& p = s.net.pieces[static_cast<size_t>(piece)];
        const WorkingPolyline& w = s.net.polylines[static_cast<size_t>(p.polyline)];
        for (int32_t k = 0; k < p.segment_count; ++k) box.extend(w.segment_start(p.segment(k, w.segment_count())));
    }
    if (!s.ball_sums) s.ball_sums = std::make_unique<BallSums>(s.net.polylines);  // most networks never ask
    return s.local_centres.mean_within(*s.ball_sums, box.center(), 0.5 * box.diagonal().norm() + reach, s.net.centroid);
}

// (x - c) . n summed over a component, against its spread: for a closed
// surface the sum is three times the enclosed volume whatever c is, so it is
// positive exactly when the normals point out.
double flux_score(const EstimatorState& s, std::span<const int32_t> pieces, const Vec3& centre)
{
    double flux = 0.0;
    double flux_norm = 0.0;
    for (int32_t piece : pieces) {
        const Piece& p = s.net.pieces[static_cast<size_t>(piece)];
        const WorkingPolyline& w = s.net.polylines[static_cast<size_t>(p.polyline)];
        const int32_t segments = w.segment_count();
        const auto points = static_cast<int32_t>(w.points.size());
        const auto& normals = s.piece_normals[static_cast<size_t>(piece)];
        double piece_flux = 0.0;
        // Segment `seg` is the piece's k-th: in two runs, the second after a
        // closed polyline wraps to segment 0.
        auto add = [&](int32_t seg, int32_t k) {
            const Vec3& end = w.points[static_cast<size_t>(seg + 1 < points ? seg + 1 : 0)];
            const Vec3 arm = 0.5 * (w.points[static_cast<size_t>(seg)] + end) - centre;
            const double length = w.segment_length(seg);
            piece_flux += arm.dot(normals[static_cast<size_t>(k)]) * length;
            flux_norm += arm.norm() * length;
        };
        const int32_t first_run = std::min(p.segment_count, segments - p.first_segment);
        for (int32_t k = 0; k < first_run; ++k) add(p.first_segment + k, k);
        for (int32_t k = first_run; k < p.segment_count; ++k) add(k - first_run, k);
        flux += s.piece_flip[static_cast<size_t>(piece)] * piece_flux;
    }
    return flux_norm > 0.0 ? flux / flux_norm : 0.0;
}

// The flux against all the data's centroid plus, where the data falls apart
// into parts, against the data near these pieces; each in -1..1.
double closed_body_score(EstimatorState& s, std::span<const int32_t> pieces, bool local)
{
    double score = flux_score(s, pieces, s.net.centroid);
    if (local) score += flux_score(s, pieces, local_centre(s, pieces));
    return score;
}

double up_score(const EstimatorState& s, const ComponentState& c)
{
    double up = 0.0;
    double length_sum = 0.0;
    for (int32_t piece : c.pieces) {
        const Piece& p = s.net.pieces[static_cast<size_t>(piece)];
        const WorkingPolyline& w = s.net.polylines[static_cast<size_t>(p.polyline)];
        for (int32_t k = 0; k < p.segment_count; ++k) {
            const int32_t seg = p.segment(k, w.segment_count());
            const double length = w.segment_length(seg);
            up += s.piece_normal(piece, k).z() * length;
            length_sum += length;
        }
    }
    return length_sum > 0.0 ? up / length_sum : 0.0;
}

// The global sign of an unanchored component: > 0 keeps the current signs.
// Closed bodies: the flux rule, measured against the whole data's centroid
// and against the data near the component, added (each in -1..1). Open
// surfaces: up, unless nearly vertical.
double global_sign_score(EstimatorState& s, const ComponentState& c)
{
    if (s.options.surface == SurfaceKind::open_surface) {
        const double up = up_score(s, c);
        if (std::abs(up) >= 0.05) return up;
    }
    return closed_body_score(s, c.pieces, s.net.component_count > 1);
}

bool has_pin_control(std::span<const Control> controls)
{
    for (const Control& c : controls)
        if (c.kind == ControlKind::pin) return true;
    return false;
}

// Interpolates the pieces of a component with the current signs; a piece
// whose control signs are unchanged is kept, one whose signs all flipped is negated.
void interpolate_component(EstimatorState& s, int32_t component)
{
    const ComponentState& c = s.components[static_cast<size_t>(component)];
    const PinLookup pins = s.pin_lookup();
    for (int32_t piece : c.pieces) {
        PieceSignature& signature = s.piece_signature[static_cast<size_t>(piece)];
        int8_t& flip = s.piece_flip[static_cast<size_t>(piece)];
        // The common case, from one flat array: unchanged, or all signs flipped.
        if (signature.count >= 0) {
            bool same = true;
            bool negated = signature.count > 0;
            for (int8_t k = 0; k < signature.count; ++k) {
                const int8_t sign = s.outcome.sign[static_cast<size_t>(signature.variable[k])];
                same = same && signature.sign[k] == sign;
                negated = negated && signature.sign[k] == -sign;
            }
            if (same) continue;
            if (negated) {
                flip = static_cast<int8_t>(-flip);
                for (int8_t k = 0; k < signature.count; ++k) signature.sign[k] = static_cast<int8_t>(-signature.sign[k]);
                continue;
            }
        }
        const std::span<const Control> controls = s.controls[static_cast<size_t>(piece)];
        std::span<int8_t> before = s.piece_signs[static_cast<size_t>(piece)];
        const bool interpolated = s.piece_normals.size(static_cast<size_t>(piece)) > 0;
        // Compare with the signs the normals stand for now (before times flip).
        bool same = before.size() == controls.size() && interpolated;
        bool negated = same && !controls.empty() && !has_pin_control(controls);
        for (size_t k = 0; (same || negated) && k < controls.size(); ++k) {
            const int8_t sign = s.outcome.sign[static_cast<size_t>(s.variable_of(controls[k], component))];
            same = same && before[k] * flip == sign;
            negated = negated && before[k] * flip == -sign;
        }
        if (negated) {
            flip = static_cast<int8_t>(-flip);
        } else if (!same) {
            before = s.piece_signs.resize(static_cast<size_t>(piece), controls.size());
            for (size_t k = 0; k < controls.size(); ++k)
                before[k] = s.outcome.sign[static_cast<size_t>(s.variable_of(controls[k], component))];
            const auto segments = static_cast<size_t>(s.net.pieces[static_cast<size_t>(piece)].segment_count);
            interpolate_piece(s.net, piece, controls, s.frames[static_cast<size_t>(piece)], pins,
                              s.piece_normals.resize(static_cast<size_t>(piece), segments), before);
            flip = 1;
        }
        // Pieces with a pin, or more controls than the signature holds, keep the slow path.
        signature.count = -1;
        if (controls.size() <= PieceSignature::kMaxControls && !has_pin_control(controls) &&
            s.piece_normals.size(static_cast<size_t>(piece)) > 0) {
            signature.count = static_cast<int8_t>(controls.size());
            for (size_t k = 0; k < controls.size(); ++k) {
                signature.variable[k] = s.variable_of(controls[k], component);
                signature.sign[k] = static_cast<int8_t>(before[k] * flip);
            }
        }
    }
}

// Orders (root, piece) pairs by root, pieces ascending within a root: what
// std::sort gives, in linear time. Both the pieces (as they come) and the
// variables of a component are ascending.
void sort_by_root(std::vector<std::pair<int32_t, int32_t>>& pairs, const std::vector<int32_t>& variables,
                  std::vector<int32_t>& slot)
{
    for (int32_t v : variables) slot[static_cast<size_t>(v)] = 0;
    for (const auto& pair : pairs) ++slot[static_cast<size_t>(pair.first)];
    int32_t running = 0;
    for (int32_t v : variables) {
        const int32_t count = slot[static_cast<size_t>(v)];
        slot[static_cast<size_t>(v)] = running;
        running += count;
    }
    std::vector<std::pair<int32_t, int32_t>> sorted(pairs.size());
    for (const auto& pair : pairs) sorted[static_cast<size_t>(slot[static_cast<size_t>(pair.first)]++)] = pair;
    pairs.swap(sorted);
}

// Beyond a single tree: a confident cluster that hangs on the rest of its
// component by a weak link only takes the side its own flux says, when the
// flux says so more strongly than the link does. Returns whether any flipped.
bool settle_weak_clusters(EstimatorState& s, int32_t component, const std::vector<int32_t>& variables)
{
    const ComponentState& c = s.components[static_cast<size_t>(component)];
    std::vector<int32_t>& parent = s.cluster_parent;
    auto find = [&parent](int32_t x) {
        while (parent[static_cast<size_t>(x)] != x) {
            parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
            x = parent[static_cast<size_t>(x)];
        }
        return x;
    };
    for (int32_t v : variables) parent[static_cast<size_t>(v)] = v;
    bool weak_links = false;
    for (const Relation& r : c.sorted) {
        if (r.confidence < kConfidentLink) {
            weak_links = true;
            break;
        }
        const int32_t a = find(r.a);
        const int32_t b = find(r.b);
        if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
    }
    if (!weak_links) return false;
    // Pieces by cluster (the cluster of their first control), and each cluster's strongest weak link.
    std::vector<std::pair<int32_t, int32_t>> piece_roots;  // (root, piece)
    piece_roots.reserve(c.pieces.size());
    for (int32_t piece : c.pieces) {
        // The flat signature when it is kept: the controls themselves are a cache miss a piece.
        const PieceSignature& signature = s.piece_signature[static_cast<size_t>(piece)];
        if (signature.count == 0) continue;
        if (signature.count > 0) {
            piece_roots.emplace_back(find(signature.variable[0]), piece);
            continue;
        }
        const auto& controls = s.controls[static_cast<size_t>(piece)];
        if (controls.empty()) continue;
        piece_roots.emplace_back(find(s.variable_of(controls.front(), component)), piece);
    }
    sort_by_root(piece_roots, variables, s.cluster_slot);
    std::vector<double>& link = s.cluster_link;
    for (int32_t v : variables) link[static_cast<size_t>(v)] = 0.0;
    for (const Relation& r : c.sorted) {
        if (r.confidence >= kConfidentLink) continue;
        const int32_t a = find(r.a);
        const int32_t b = find(r.b);
        if (a == b) continue;
        link[static_cast<size_t>(a)] = std::max(link[static_cast<size_t>(a)], r.confidence);
        link[static_cast<size_t>(b)] = std::max(link[static_cast<size_t>(b)], r.confidence);
    }
    // The main cluster keeps its side: the pins' one, or else the longest.
    int32_t main_root = c.anchored ? find(s.anchor_of(component)) : -1;
    if (main_root < 0) {
        double longest = -1.0;
        for (size_t i = 0; i < piece_roots.size();) {
            double length = 0.0;
            size_t j = i;
            for (; j < piece_roots.size() && piece_roots[j].first == piece_roots[i].first; ++j)
                length += s.net.pieces[static_cast<size_t>(piece_roots[j].second)].length;
            if (length > longest) {
                longest = length;
                main_root = piece_roots[i].first;
            }
            i = j;
        }
    }
    bool flipped = false;
    std::vector<char>& flip = s.cluster_flip;
    for (int32_t v : variables) flip[static_cast<size_t>(v)] = 0;
    std::vector<int32_t> pieces;
    for (size_t i = 0; i < piece_roots.size();) {
        const int32_t root = piece_roots[i].first;
        pieces.clear();
        for (; i < piece_roots.size() && piece_roots[i].first == root; ++i) pieces.push_back(piece_roots[i].second);
        if (root == main_root) continue;
        // The score is the central flux plus the local one, each in -1..1: a
        // central flux of at least 1 - link leaves the local one no way to
        // flip the cluster, and its ball query is the dearer half.
        const double central = flux_score(s, pieces, s.net.centroid);
        if (central >= 1.0 - link[static_cast<size_t>(root)]) continue;
        const double score = central + flux_score(s, pieces, local_centre(s, pieces));
        if (score >= 0.0 || -score <= link[static_cast<size_t>(root)]) continue;
        flip[static_cast<size_t>(root)] = 1;
        flipped = true;
    }
    if (!flipped) return false;
    for (int32_t v : variables)
        if (flip[static_cast<size_t>(find(v))]) s.outcome.sign[static_cast<size_t>(v)] = static_cast<int8_t>(-s.outcome.sign[static_cast<size_t>(v)]);
    return true;
}

void orient_component(EstimatorState& s, int32_t component)
{
    ComponentState& c = s.components[static_cast<size_t>(component)];
    const std::vector<int32_t>& variables = c.variables;
    if (s.improved) {
        orient_by_confidence(variables, c.sorted, s.parent, s.parity, s.outcome);
    } else {
        std::vector<Relation> in_order;
        for (int32_t piece : c.pieces)
            in_order.insert(in_order.end(), s.piece_relations[static_cast<size_t>(piece)].begin(),
                            s.piece_relations[static_cast<size_t>(piece)].end());
        orient_breadth_first(variables, in_order, s.outcome.sign.size(), s.outcome);
    }

    // Anchored: make the anchor +1, so pins keep the sign the user gave.
    const int32_t anchor = s.anchor_of(component);
    c.anchored = false;
    for (const Relation& r : c.sorted) {
        if (r.confidence < kPinConfidence) break;  // only pins reach the anchor, and they sort first
        if (r.a == anchor || r.b == anchor) c.anchored = true;
    }
    if (c.anchored && s.outcome.sign[static_cast<size_t>(anchor)] < 0)
        for (int32_t v : variables) s.outcome.sign[static_cast<size_t>(v)] = static_cast<int8_t>(-s.outcome.sign[static_cast<size_t>(v)]);

    interpolate_component(s, component);
    if (!c.anchored) {
        const double score = global_sign_score(s, c);
        c.margin = std::abs(score);
        if (score < 0.0) {
            for (int32_t v : variables) s.outcome.sign[static_cast<size_t>(v)] = static_cast<int8_t>(-s.outcome.sign[static_cast<size_t>(v)]);
            for (int32_t piece : c.pieces) {
                s.piece_flip[static_cast<size_t>(piece)] = static_cast<int8_t>(-s.piece_flip[static_cast<size_t>(piece)]);
                PieceSignature& signature = s.piece_signature[static_cast<size_t>(piece)];
                for (int8_t k = 0; k < signature.count; ++k) signature.sign[k] = static_cast<int8_t>(-signature.sign[k]);
            }
        }
    }
    if (s.improved && settle_weak_clusters(s, component, variables)) interpolate_component(s, component);
    c.frustrated_stale = true;  // found when the reports are read
}

// Every relation the final orientation of a component contradicts.
void find_frustrated(EstimatorState& s, ComponentState& c)
{
    c.frustrated.clear();
    for (const Relation& r : c.sorted)
        if (s.outcome.sign[static_cast<size_t>(r.a)] * s.outcome.sign[static_cast<size_t>(r.b)] != r.sign) c.frustrated.push_back(r);
    c.frustrated_stale = false;
}

// Rebuilds the sorted relation list of a component from its pieces' lists,
// replacing only those of `changed` pieces (a linear merge, no full sort).
void resort_component(EstimatorState& s, int32_t component, const std::vector<int32_t>& changed)
{
    ComponentState& c = s.components[static_cast<size_t>(component)];
    std::vector<Relation> fresh;
    for (int32_t piece : changed)
        fresh.insert(fresh.end(), s.piece_relations[static_cast<size_t>(piece)].begin(),
                     s.piece_relations[static_cast<size_t>(piece)].end());
    std::sort(fresh.begin(), fresh.end(), [](const Relation& x, const Relation& y) { return stronger(x, y); });
    std::vector<char>& is_changed = s.piece_changed;
    for (int32_t piece : changed) is_changed[static_cast<size_t>(piece)] = 1;
    std::vector<Relation> kept;
    kept.reserve(c.sorted.size());
    for (const Relation& r : c.sorted)
        if (!is_changed[static_cast<size_t>(r.piece)]) kept.push_back(r);
    for (int32_t piece : changed) is_changed[static_cast<size_t>(piece)] = 0;
    c.sorted.resize(kept.size() + fresh.size());
    std::merge(kept.begin(), kept.end(), fresh.begin(), fresh.end(), c.sorted.begin(),
               [](const Relation& x, const Relation& y) { return stronger(x, y); });
}

// Lists that outgrew their slots during re-estimation left garbage behind.
void compact_piece_lists(EstimatorState& s)
{
    s.controls.compact();
    s.piece_relations.compact();
    s.piece_normals.compact();
    s.piece_signs.compact();
}

void mark_component_dirty(EstimatorState& s, int32_t component)
{
    for (int32_t l : s.components[static_cast<size_t>(component)].polylines) s.polyline_dirty[static_cast<size_t>(l)] = 1;
    s.reports_dirty = true;
}

void build_everything(EstimatorState& s)
{
    const PinLookup pins = s.pin_lookup();
    const NodePcaSettings pca{s.improved ? s.radius : 0.0, s.improved};
    for (int32_t n = 0; n < s.node_count(); ++n) s.node_estimates[static_cast<size_t>(n)] = estimate_node(s.net, n, pca, pins);
    for (int32_t p = 0; p < static_cast<int32_t>(s.net.pieces.size()); ++p) build_piece(s, p);
    for (int32_t c = 0; c < static_cast<int32_t>(s.components.size()); ++c) {
        ComponentState& comp = s.components[static_cast<size_t>(c)];
        comp.sorted.clear();
        size_t relations = 0;
        for (int32_t piece : comp.pieces) relations += s.piece_relations.size(static_cast<size_t>(piece));
        comp.sorted.reserve(relations);
        for (int32_t piece : comp.pieces)
            comp.sorted.insert(comp.sorted.end(), s.piece_relations[static_cast<size_t>(piece)].begin(),
                               s.piece_relations[static_cast<size_t>(piece)].end());
        std::sort(comp.sorted.begin(), comp.sorted.end(), [](const Relation& x, const Relation& y) { return stronger(x, y); });
        orient_component(s, c);
        mark_component_dirty(s, c);
    }
    compact_piece_lists(s);
}

// After the pins of one input segment changed: re-estimate the nodes whose
// neighbourhood holds it, rebuild the pieces around them, re-orient the component.
void refresh_after_pin(EstimatorState& s, int32_t polyline, int32_t input_segment)
{
    const WorkingPolyline& w = s.net.polylines[static_cast<size_t>(polyline)];
    std::vector<int32_t> nodes;
    std::vector<int32_t> pieces;
    for (int32_t ws = 0; ws < w.segment_count(); ++ws) {
        if (w.segment_original[static_cast<size_t>(ws)] != input_segment) continue;
        const int32_t piece = w.piece_of_segment[static_cast<size_t>(ws)];
        const Piece& p = s.net.pieces[static_cast<size_t>(piece)];
        pieces.push_back(piece);
        if (p.node_begin >= 0 && ws == p.segment(0, w.segment_count())) nodes.push_back(p.node_begin);
        if (p.node_end >= 0 && ws == p.segment(p.segment_count - 1, w.segment_count())) nodes.push_back(p.node_end);
    }
    const PinLookup pins = s.pin_lookup();
    const NodePcaSettings pca{s.improved ? s.radius : 0.0, s.improved};
    for (int32_t n : nodes) {
        s.node_estimates[static_cast<size_t>(n)] = estimate_node(s.net, n, pca, pins);
        for (const PieceEnd& end : s.net.nodes[static_cast<size_t>(n)].ends) pieces.push_back(end.piece);
    }
    std::sort(pieces.begin(), pieces.end());
    pieces.erase(std::unique(pieces.begin(), pieces.end()), pieces.end());
    for (int32_t piece : pieces) build_piece(s, piece);
    const int32_t component = s.net.component_of_piece[static_cast<size_t>(pieces.front())];
    resort_component(s, component, pieces);
    orient_component(s, component);
    mark_component_dirty(s, component);
    compact_piece_lists(s);
}

Vec3 normalized_or(const Vec3& v, const Vec3& fallback)
{
    const double n = v.norm();
    return n > 1e-12 ? Vec3(v * (1.0 / n)) : fallback;
}

void materialise_polyline(EstimatorState& s, int32_t l)
{
    const WorkingPolyline& w = s.net.polylines[static_cast<size_t>(l)];
    const int32_t segments = w.segment_count();
    std::vector<Vec3>& working = s.scratch_normals;
    working.resize(static_cast<size_t>(segments));
    const auto input_segments = static_cast<size_t>(w.input_segment_count());
    std::vector<Vec3>& seg_out = s.result.segment_normals[static_cast<size_t>(l)];
    seg_out.assign(input_segments, Vec3::Zero());
    // A piece's segments are consecutive, but a closed polyline's last piece
    // wraps to segment 0 (and a single piece may start mid-loop): copy them
    // run by run, a run ending where the piece does or the polyline does
    // (then the next run starts at the piece's offset there). Each is added
    // to its input segment's sum on the way.
    for (int32_t ws = 0; ws < segments;) {
        const int32_t piece = w.piece_of_segment[static_cast<size_t>(ws)];
        const Piece& p = s.net.pieces[static_cast<size_t>(piece)];
        const std::span<const Vec3> normals = s.piece_normals[static_cast<size_t>(piece)];
        const double flip = s.piece_flip[static_cast<size_t>(piece)];
        auto k = static_cast<size_t>((ws - p.first_segment + segments) % segments);
        const auto count = static_cast<size_t>(p.segment_count);
        for (; ws < segments && k < count; ++ws, ++k) {
            const Vec3 normal = flip * normals[k];
            working[static_cast<size_t>(ws)] = normal;
            seg_out[static_cast<size_t>(w.segment_original[static_cast<size_t>(ws)])] += normal;
        }
    }

    auto vertex_normal = [&](int32_t v) {
        Vec3 sum = Vec3::Zero();
        if (v < segments) sum += working[static_cast<size_t>(v)];
        if (v > 0) sum += working[static_cast<size_t>(v - 1)];
        else if (w.closed) sum += working[static_cast<size_t>(segments - 1)];
        return normalized_or(sum, working[static_cast<size_t>(std::min(v, segments - 1))]);
    };
    std::vector<Vec3>& vert_out = s.result.vertex_normals[static_cast<size_t>(l)];
    vert_out.resize(static_cast<size_t>(w.input_vertex_count));
    for (int32_t i = 0; i < w.input_vertex_count; ++i)
        vert_out[static_cast<size_t>(i)] = vertex_normal(w.vertex_of_input[static_cast<size_t>(i)]);

    const auto& flags = s.pinned[static_cast<size_t>(l)];
    const bool pins = s.improved && !flags.empty();
    for (size_t j = 0; j < input_segments; ++j) {
        if (pins && flags[j]) seg_out[j] = s.pin_normal[static_cast<size_t>(l)][j];  // stored unit
        else seg_out[j] = normalized_or(seg_out[j], vert_out[j]);  // zero-length input segments take the vertex's
    }
}

void materialise(EstimatorState& s)
{
    for (int32_t l = 0; l < static_cast<int32_t>(s.net.polylines.size()); ++l) {
        if (!s.polyline_dirty[static_cast<size_t>(l)]) continue;
        materialise_polyline(s, l);
        s.polyline_dirty[static_cast<size_t>(l)] = 0;
    }
    if (!s.reports_dirty) return;
    for (ComponentState& c : s.components)
        if (c.frustrated_stale) find_frustrated(s, c);
    s.result.nodes.resize(s.net.nodes.size());
    for (size_t n = 0; n < s.net.nodes.size(); ++n) {
        NodeReport& r = s.result.nodes[n];
        r.position = s.net.nodes[n].position + s.net.origin;
        r.normal = s.node_estimates[n].normal * s.outcome.sign[n];
        r.reliability = s.node_estimates[n].reliability;
        r.degree = static_cast<int32_t>(s.net.nodes[n].ends.size());
        r.has_pinned_neighbour = s.node_estimates[n].has_pin;
    }
    report_doubts(s, s.result.doubts, s.result.suggestions);
    s.result.stats.pinned_segments = s.pin_count;
    s.reports_dirty = false;
}

Status check_segment(const EstimatorState& s, int64_t polyline_id, int32_t segment, int32_t& index)
{
    index = polyline_of_id(s.net, polyline_id);
    if (index < 0) return Status::error(Errc::not_found, "no polyline with id " + std::to_string(polyline_id));
    const WorkingPolyline& w = s.net.polylines[static_cast<size_t>(index)];
    if (segment < 0 || segment >= w.input_segment_count())
        return Status::error(Errc::invalid_argument, "polyline " + std::to_string(polyline_id) + " has " +
                                                         std::to_string(w.input_segment_count()) + " segments; segment " +
                                                         std::to_string(segment) + " does not exist");
    const bool has_length = std::find(w.segment_original.begin(), w.segment_original.end(), segment) != w.segment_original.end();
    if (!has_length)
        return Status::error(Errc::invalid_argument, "segment " + std::to_string(segment) + " of polyline " +
                                                         std::to_string(polyline_id) + " has zero length");
    return Status::success();
}

}  // namespace
}  // namespace normals

NormalEstimator::NormalEstimator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
NormalEstimator::NormalEstimator(NormalEstimator&&) noexcept = default;
NormalEstimator& NormalEstimator::operator=(NormalEstimator&&) noexcept = default;
NormalEstimator::~NormalEstimator() = default;

Result<NormalEstimator> NormalEstimator::create(std::vector<Polyline3> polylines, const NormalOptions& options)
{
    CT_ASSIGN_OR_RETURN(NormalEstimator estimator, build(polylines, options));
    estimator.impl_->input = std::move(polylines);
    return estimator;
}

Result<NormalEstimator> NormalEstimator::build(const std::vector<Polyline3>& polylines, const NormalOptions& options)
{
    using namespace normals;
    if (options.neighbourhood_radius < 0.0 || !std::isfinite(options.neighbourhood_radius))
        return Status::error(Errc::invalid_argument, "neighbourhood radius must be finite and not negative");
    if (options.method != NormalMethod::improved && options.method != NormalMethod::standard_pca)
        return Status::error(Errc::invalid_argument, "unknown normal method");
    if (options.surface != SurfaceKind::closed_body && options.surface != SurfaceKind::open_surface)
        return Status::error(Errc::invalid_argument, "unknown surface kind");
    CT_ASSIGN_OR_RETURN(Network net, build_network(polylines, {options.crossing_tolerance, options.max_segment_length}));

    auto impl = std::make_unique<Impl>();
    EstimatorState& s = *impl;
    s.options = options;
    s.net = std::move(net);
    s.improved = options.method == NormalMethod::improved;
    s.radius = options.neighbourhood_radius > 0.0 ? options.neighbourhood_radius : 2.0 * s.net.tolerance;

    const size_t lines = s.net.polylines.size();
    s.pinned.assign(lines, {});
    s.pin_normal.assign(lines, {});
    s.node_estimates.assign(s.net.nodes.size(), {});
    s.frames.resize(s.net.pieces.size());
    for (size_t p = 0; p < s.net.pieces.size(); ++p)
        s.frames[p] = frame_of(s.net.polylines[static_cast<size_t>(s.net.pieces[p].polyline)], s.improved);
    size_t working_segments = 0;
    for (const Piece& p : s.net.pieces) working_segments += static_cast<size_t>(p.segment_count);
    s.controls.reset(s.net.pieces.size(), 2 * s.net.pieces.size());
    s.piece_relations.reset(s.net.pieces.size(), s.net.pieces.size());
    s.piece_normals.reset(s.net.pieces.size(), working_segments);
    s.piece_signs.reset(s.net.pieces.size(), 2 * s.net.pieces.size());
    s.piece_flip.assign(s.net.pieces.size(), 1);
    s.piece_signature.assign(s.net.pieces.size(), {});
    s.components.assign(static_cast<size_t>(s.net.component_count), {});
    {
        // Sized first, then filled by index: a component's lists would
        // otherwise grow by doubling.
        std::vector<int32_t> pieces_of(s.components.size(), 0);
        std::vector<int32_t> nodes_of(s.components.size(), 0);
        for (int32_t c : s.net.component_of_piece) ++pieces_of[static_cast<size_t>(c)];
        for (const Node& node : s.net.nodes)
            if (!node.ends.empty()) ++nodes_of[static_cast<size_t>(s.net.component_of_piece[static_cast<size_t>(node.ends.front().piece)])];
        for (size_t c = 0; c < s.components.size(); ++c) {
            s.components[c].pieces.resize(static_cast<size_t>(pieces_of[c]));
            s.components[c].nodes.resize(static_cast<size_t>(nodes_of[c]));
            pieces_of[c] = 0;  // from here: how many are filled
            nodes_of[c] = 0;
        }
        for (int32_t p = 0; p < static_cast<int32_t>(s.net.pieces.size()); ++p) {
            const auto component = static_cast<size_t>(s.net.component_of_piece[static_cast<size_t>(p)]);
            ComponentState& c = s.components[component];
            c.pieces[static_cast<size_t>(pieces_of[component]++)] = p;
            const int32_t line = s.net.pieces[static_cast<size_t>(p)].polyline;
            if (c.polylines.empty() || c.polylines.back() != line) c.polylines.push_back(line);
        }
        for (int32_t n = 0; n < s.node_count(); ++n) {
            const auto& ends = s.net.nodes[static_cast<size_t>(n)].ends;
            if (ends.empty()) continue;  // a node all of whose splits were absorbed: no variable needed
            const auto component = static_cast<size_t>(s.net.component_of_piece[static_cast<size_t>(ends.front().piece)]);
            s.components[component].nodes[static_cast<size_t>(nodes_of[component]++)] = n;
        }
    }
    for (ComponentState& c : s.components) {
        std::sort(c.polylines.begin(), c.polylines.end());
        c.polylines.erase(std::unique(c.polylines.begin(), c.polylines.end()), c.polylines.end());
    }
    for (int32_t c = 0; c < static_cast<int32_t>(s.components.size()); ++c) {
        ComponentState& comp = s.components[static_cast<size_t>(c)];
        // Ascending: nodes, then the anchor, then free pieces (a piece that
        // meets no node is a component of its own).
        comp.variables.reserve(comp.nodes.size() + 1 + (comp.nodes.empty() ? comp.pieces.size() : 0));
        comp.variables.assign(comp.nodes.begin(), comp.nodes.end());
        comp.variables.push_back(s.anchor_of(c));
        for (int32_t piece : comp.pieces) {
            const Piece& p = s.net.pieces[static_cast<size_t>(piece)];
            if (p.node_begin < 0 && p.node_end < 0) comp.variables.push_back(s.piece_variable(piece));
        }
    }
    const size_t variables = s.net.nodes.size() + s.components.size() + s.net.pieces.size();
    s.parent.assign(variables, 0);
    s.cluster_parent.assign(variables, 0);
    s.cluster_link.assign(variables, 0.0);
    s.cluster_flip.assign(variables, 0);
    s.cluster_slot.assign(variables, 0);
    s.piece_changed.assign(s.net.pieces.size(), 0);
    s.parity.assign(variables, 1);
    s.outcome.sign.assign(variables, 1);
    s.polyline_dirty.assign(lines, 1);
    s.result.vertex_normals.resize(lines);
    s.result.segment_normals.resize(lines);
    s.result.stats.polylines = static_cast<int32_t>(lines);
    s.result.stats.nodes = s.node_count();
    s.result.stats.pieces = static_cast<int32_t>(s.net.pieces.size());
    s.result.stats.components = s.net.component_count;
    s.result.stats.tolerance = s.net.tolerance;
    build_everything(s);
    return NormalEstimator(std::move(impl));
}

Status NormalEstimator::pin(const SegmentPin& pin)
{
    using namespace normals;
    EstimatorState& s = *impl_;
    int32_t l = 0;
    CT_RETURN_IF_ERROR(check_segment(s, pin.polyline_id, pin.segment, l));
    if (!pin.normal.allFinite() || pin.normal.norm() < 1e-12)
        return Status::error(Errc::invalid_argument, "pin on polyline " + std::to_string(pin.polyline_id) + " segment " +
                                                         std::to_string(pin.segment) + ": normal must be finite and non-zero");
    auto& flags = s.pinned[static_cast<size_t>(l)];
    if (flags.empty()) {
        const auto n = static_cast<size_t>(s.net.polylines[static_cast<size_t>(l)].input_segment_count());
        flags.assign(n, 0);
        s.pin_normal[static_cast<size_t>(l)].assign(n, Vec3::Zero());
    }
    if (!flags[static_cast<size_t>(pin.segment)]) ++s.pin_count;
    flags[static_cast<size_t>(pin.segment)] = 1;
    s.pin_normal[static_cast<size_t>(l)][static_cast<size_t>(pin.segment)] = pin.normal.normalized();
    if (!s.improved) {
        s.reports_dirty = true;  // the baseline keeps pins but does not use them
        return Status::success();
    }
    refresh_after_pin(s, l, pin.segment);
    return Status::success();
}

Status NormalEstimator::unpin(int64_t polyline_id, int32_t segment)
{
    using namespace normals;
    EstimatorState& s = *impl_;
    int32_t l = 0;
    CT_RETURN_IF_ERROR(check_segment(s, polyline_id, segment, l));
    auto& flags = s.pinned[static_cast<size_t>(l)];
    if (flags.empty() || !flags[static_cast<size_t>(segment)])
        return Status::error(Errc::not_found, "segment " + std::to_string(segment) + " of polyline " +
                                                  std::to_string(polyline_id) + " is not pinned");
    flags[static_cast<size_t>(segment)] = 0;
    --s.pin_count;
    if (std::find(flags.begin(), flags.end(), 1) == flags.end()) {
        flags.clear();
        s.pin_normal[static_cast<size_t>(l)].clear();
    }
    if (s.improved) refresh_after_pin(s, l, segment);
    s.reports_dirty = true;
    return Status::success();
}

Status NormalEstimator::freeze(int64_t polyline_id)
{
    using namespace normals;
    const int32_t index = polyline_of_id(impl_->net, polyline_id);
    if (index < 0) return Status::error(Errc::not_found, "no polyline with id " + std::to_string(polyline_id));
    const std::vector<Vec3> current = result().segment_normals[static_cast<size_t>(index)];
    const WorkingPolyline& w = impl_->net.polylines[static_cast<size_t>(index)];
    for (int32_t j = 0; j < static_cast<int32_t>(current.size()); ++j) {
        if (std::find(w.segment_original.begin(), w.segment_original.end(), j) == w.segment_original.end()) continue;
        CT_RETURN_IF_ERROR(pin({polyline_id, j, current[static_cast<size_t>(j)]}));
    }
    return Status::success();
}

Status NormalEstimator::unfreeze(int64_t polyline_id)
{
    const int32_t index = normals::polyline_of_id(impl_->net, polyline_id);
    if (index < 0) return Status::error(Errc::not_found, "no polyline with id " + std::to_string(polyline_id));
    const std::vector<char> flags = impl_->pinned[static_cast<size_t>(index)];
    for (int32_t j = 0; j < static_cast<int32_t>(flags.size()); ++j)
        if (flags[static_cast<size_t>(j)]) CT_RETURN_IF_ERROR(unpin(polyline_id, j));
    return Status::success();
}

std::vector<SegmentPin> NormalEstimator::pins() const
{
    std::vector<SegmentPin> out;
    for (size_t l = 0; l < impl_->pinned.size(); ++l)
        for (size_t j = 0; j < impl_->pinned[l].size(); ++j)
            if (impl_->pinned[l][j]) out.push_back({impl_->net.polylines[l].id, static_cast<int32_t>(j), impl_->pin_normal[l][j]});
    return out;
}

void NormalEstimator::recompute() { normals::build_everything(*impl_); }

const NormalResult& NormalEstimator::result()
{
    normals::materialise(*impl_);
    return impl_->result;
}

NormalResult NormalEstimator::take_result() &&
{
    normals::materialise(*impl_);
    return std::move(impl_->result);
}

const std::vector<Polyline3>& NormalEstimator::polylines() const { return impl_->input; }
const NormalOptions& NormalEstimator::options() const { return impl_->options; }

Result<NormalResult> estimate_normals(const std::vector<Polyline3>& polylines, const std::vector<SegmentPin>& pins,
                                      const NormalOptions& options)
{
    CT_ASSIGN_OR_RETURN(NormalEstimator estimator, NormalEstimator::build(polylines, options));
    for (const SegmentPin& pin : pins) CT_RETURN_IF_ERROR(estimator.pin(pin));
    return std::move(estimator).take_result();
}

}  // namespace contour
