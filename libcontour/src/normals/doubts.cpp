// Beyond the paper (its own stated future work): where the orientation is
// doubtful, and which few pins would settle the most.
//
// Relations of high confidence bind variables into "confident clusters"; a
// cluster's sign relative to the rest hangs on its weak links (or, for the
// main cluster of an unpinned component, on the global sign rule). A pin
// inside a cluster decides all of it, so clusters are ranked by the length
// they hold times how weakly, or how contradictorily, they are oriented.
#include "estimator_state.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace contour::normals {
namespace {

constexpr double kConfidentLink = 0.5;  // relations at least this sure bind clusters
constexpr double kClearMargin = 0.2;    // a global sign score this large is taken as settled

int32_t find(std::vector<int32_t>& parent, int32_t x)
{
    while (parent[static_cast<size_t>(x)] != x) {
        parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
        x = parent[static_cast<size_t>(x)];
    }
    return x;
}

int32_t input_segment_of(const EstimatorState& s, int32_t piece, int32_t working_segment)
{
    const Piece& p = s.net.pieces[static_cast<size_t>(piece)];
    return s.net.polylines[static_cast<size_t>(p.polyline)].segment_original[static_cast<size_t>(working_segment)];
}

// The working segment in the middle of a piece: where a pin is best placed.
int32_t middle_segment(const EstimatorState& s, int32_t piece)
{
    const Piece& p = s.net.pieces[static_cast<size_t>(piece)];
    const int32_t segments = s.net.polylines[static_cast<size_t>(p.polyline)].segment_count();
    return p.segment(p.segment_count / 2, segments);
}

void analyse_component(const EstimatorState& s, int32_t component, std::vector<int32_t>& parent,
                       std::vector<int32_t>& cluster_slot, std::vector<Doubt>& doubts, std::vector<PinSuggestion>& suggestions)
{
    const ComponentState& c = s.components[static_cast<size_t>(component)];
    const int32_t anchor = s.anchor_of(component);

    for (const Relation& r : c.frustrated) {
        const bool with_pin = r.a == anchor || r.b == anchor;
        const Piece& p = s.net.pieces[static_cast<size_t>(r.piece)];
        Doubt d;
        d.reason = with_pin ? DoubtReason::pin_conflict : DoubtReason::contradicting_cycle;
        d.node = r.a < s.node_count() ? r.a : (r.b < s.node_count() ? r.b : -1);
        d.polyline_id = s.net.polylines[static_cast<size_t>(p.polyline)].id;
        d.segment = input_segment_of(s, r.piece, middle_segment(s, r.piece));
        d.severity = with_pin ? 2.0 + r.confidence : r.confidence;
        doubts.push_back(d);
    }
    for (int32_t n : c.nodes) {
        const NodeEstimate& e = s.node_estimates[static_cast<size_t>(n)];
        if (e.reliability >= s.options.doubtful_reliability || e.has_pin) continue;
        const PieceEnd& end = s.net.nodes[static_cast<size_t>(n)].ends.front();
        const Piece& p = s.net.pieces[static_cast<size_t>(end.piece)];
        Doubt d;
        d.reason = DoubtReason::low_reliability;
        d.node = n;
        d.polyline_id = s.net.polylines[static_cast<size_t>(p.polyline)].id;
        d.segment = input_segment_of(s, end.piece, segment_at_end(s.net, end));
        d.severity = 1.0 - e.reliability / s.options.doubtful_reliability;
        doubts.push_back(d);
    }

    // Confident clusters.
    std::vector<int32_t> variables;
    variables.reserve(c.nodes.size() + 1 + c.pieces.size());
    variables.assign(c.nodes.begin(), c.nodes.end());
    variables.push_back(anchor);
    for (int32_t piece : c.pieces) variables.push_back(s.piece_variable(piece));
    for (int32_t v : variables) {
        parent[static_cast<size_t>(v)] = v;
        cluster_slot[static_cast<size_t>(v)] = -1;
    }
    for (const Relation& r : c.sorted) {
        if (r.confidence < kConfidentLink) break;  // sorted strongest first
        const int32_t a = find(parent, r.a);
        const int32_t b = find(parent, r.b);
        if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
    }
    struct Cluster {
        int32_t root = -1;
        double length = 0.0;
        int32_t longest_piece = -1;
        double strongest_link = 0.0;  // to another cluster
        double contradiction = 0.0;
    };
    std::vector<Cluster> clusters;
    auto cluster_of_variable = [&](int32_t v) -> Cluster& {
        const int32_t root = find(parent, v);
        int32_t& slot = cluster_slot[static_cast<size_t>(root)];
        if (slot < 0) {
            slot = static_cast<int32_t>(clusters.size());
            clusters.push_back({root});
        }
        return clusters[static_cast<size_t>(slot)];
    };
    for (int32_t piece : c.pieces) {
        const auto& controls = s.controls[static_cast<size_t>(piece)];
        const int32_t v = controls.empty() ? s.piece_variable(piece) : s.variable_of(controls.front(), component);
        Cluster& k = cluster_of_variable(v);
        const double length = s.net.pieces[static_cast<size_t>(piece)].length;
        k.length += length;
        if (k.longest_piece < 0 || length > s.net.pieces[static_cast<size_t>(k.longest_piece)].length) k.longest_piece = piece;
    }
    for (const Relation& r : c.sorted) {
        if (r.confidence >= kConfidentLink) continue;
        const int32_t a = find(parent, r.a);
        const int32_t b = find(parent, r.b);
        if (a == b) continue;
        cluster_of_variable(r.a).strongest_link = std::max(cluster_of_variable(r.a).strongest_link, r.confidence);
        cluster_of_variable(r.b).strongest_link = std::max(cluster_of_variable(r.b).strongest_link, r.confidence);
    }
    for (const Relation& r : c.frustrated) {
        cluster_of_variable(r.a).contradiction += r.confidence;
        if (find(parent, r.a) != find(parent, r.b)) cluster_of_variable(r.b).contradiction += r.confidence;
    }
    const int32_t anchored_root = c.anchored ? find(parent, anchor) : -1;
    size_t main_cluster = 0;
    for (size_t k = 1; k < clusters.size(); ++k)
        if (clusters[k].length > clusters[main_cluster].length) main_cluster = k;
    const double rule_doubt = c.anchored ? 0.0 : 1.0 - std::min(1.0, c.margin / kClearMargin);

    for (size_t k = 0; k < clusters.size(); ++k) {
        const Cluster& cluster = clusters[k];
        if (cluster.root == anchored_root || cluster.longest_piece < 0) continue;
        double uncertainty = 1.0 - std::min(1.0, cluster.strongest_link / kConfidentLink);
        if (!c.anchored) uncertainty = k == main_cluster ? rule_doubt : std::max(uncertainty, rule_doubt);
        const double score = cluster.length * (uncertainty + cluster.contradiction);
        if (score <= 0.0) continue;
        const int32_t piece = cluster.longest_piece;
        const int32_t ws = middle_segment(s, piece);
        const Piece& p = s.net.pieces[static_cast<size_t>(piece)];
        const int32_t segments = s.net.polylines[static_cast<size_t>(p.polyline)].segment_count();
        const int32_t k_in_piece = (ws - p.first_segment + segments) % segments;
        PinSuggestion suggestion;
        suggestion.polyline_id = s.net.polylines[static_cast<size_t>(p.polyline)].id;
        suggestion.segment = input_segment_of(s, piece, ws);
        suggestion.current_normal = s.piece_normal(piece, k_in_piece);
        suggestion.settled_length = cluster.length;
        suggestion.score = score;
        suggestions.push_back(suggestion);
        if (!c.anchored && k == main_cluster && rule_doubt > 0.5) {
            Doubt d;
            d.reason = DoubtReason::weak_orientation;
            d.polyline_id = suggestion.polyline_id;
            d.segment = suggestion.segment;
            d.severity = rule_doubt;
            doubts.push_back(d);
        }
    }
}

}  // namespace

void report_doubts(const EstimatorState& s, std::vector<Doubt>& doubts, std::vector<PinSuggestion>& suggestions)
{
    doubts.clear();
    suggestions.clear();
    std::vector<int32_t> parent(s.parent.size());
    std::vector<int32_t> cluster_slot(s.parent.size(), -1);
    for (int32_t c = 0; c < static_cast<int32_t>(s.components.size()); ++c)
        analyse_component(s, c, parent, cluster_slot, doubts, suggestions);
    std::stable_sort(doubts.begin(), doubts.end(), [](const Doubt& a, const Doubt& b) { return a.severity > b.severity; });
    std::stable_sort(suggestions.begin(), suggestions.end(),
                     [](const PinSuggestion& a, const PinSuggestion& b) { return a.score > b.score; });
    if (suggestions.size() > static_cast<size_t>(std::max(0, s.options.max_suggestions)))
        suggestions.resize(static_cast<size_t>(std::max(0, s.options.max_suggestions)));
}

}  // namespace contour::normals
