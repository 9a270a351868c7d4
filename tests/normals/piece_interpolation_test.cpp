#include "normals/piece_interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace contour::normals {
namespace {

// Closed sections of an ellipsoid (semi-axes 30, 24, 12) by x = const and by
// z = const planes, with in-plane noise: every section crosses every one of
// the other family twice.
std::vector<Polyline3> crossing_sections(std::mt19937_64& random)
{
    std::normal_distribution<double> noise(0.0, 0.05);
    const Vec3 axes(30.0, 24.0, 12.0);
    std::vector<Polyline3> lines;
    for (const int axis : {0, 2}) {
        const int u = (axis + 1) % 3;
        const int v = (axis + 2) % 3;
        for (int k = -1; k <= 1; ++k) {
            Polyline3 line;
            line.id = static_cast<int64_t>(lines.size()) + 1;
            line.closed = true;
            const double offset = 0.4 * k * axes[axis];
            const double shrink = std::sqrt(1.0 - 0.16 * k * k);
            for (int i = 0; i < 60; ++i) {
                const double angle = 2.0 * M_PI * i / 60 + 0.1 * (k + 2);
                Vec3 p(520000.0, 6700000.0, 1000.0);
                p[axis] += offset;
                p[u] += axes[u] * shrink * std::cos(angle) + noise(random);
                p[v] += axes[v] * shrink * std::sin(angle) + noise(random);
                line.points.push_back(p);
            }
            lines.push_back(std::move(line));
        }
    }
    return lines;
}

// The fast path for a piece between two nodes (two controls, the first at
// its start, no pin on the polyline) must give what the general loop gives.
// The general loop is forced by a pin elsewhere on the polyline: it pins
// none of this piece's segments, so the normals must agree to the bit.
TEST(PieceInterpolation, TwoControlFastPathEqualsTheGeneralLoop)
{
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> reliability(0.0, 1.0);
    int compared = 0;
    for (int trial = 0; trial < 4; ++trial) {
        const std::vector<Polyline3> lines = crossing_sections(random);
        Result<Network> net = build_network(lines, {0.5, 0.0});
        ASSERT_TRUE(net.ok()) << net.status().to_string();
        std::vector<std::vector<char>> flags(net->polylines.size());
        std::vector<std::vector<Vec3>> pinned(net->polylines.size());
        const PinLookup no_pins(*net, flags, pinned);
        for (int32_t p = 0; p < static_cast<int32_t>(net->pieces.size()); ++p) {
            const Piece& piece = net->pieces[static_cast<size_t>(p)];
            const WorkingPolyline& w = net->polylines[static_cast<size_t>(piece.polyline)];
            const PieceFrame frame = frame_of(w, true);
            if (piece.node_begin < 0 || piece.node_end < 0 || !frame.section_frame) continue;
            // Random section-frame codes and reliabilities: both signs of the
            // sign rule, and either control the surer.
            std::vector<Control> oriented(2);
            for (size_t k = 0; k < 2; ++k) {
                const Vec3 code = Vec3(unit(random), unit(random), 0.0).normalized();
                oriented[k] = {k == 0 ? 0.0 : piece.length, code, ControlKind::node, k == 0 ? piece.node_begin : piece.node_end,
                               trial == 0 && k == 0 ? 0.0 : reliability(random), piece.segment(k == 0 ? 0 : piece.segment_count - 1, w.segment_count())};
            }
            // A pin on the first input segment that no working segment of this piece lies on.
            int32_t elsewhere = -1;
            for (int32_t j = 0; j < w.input_segment_count() && elsewhere < 0; ++j) {
                bool on_piece = false;
                for (int32_t k = 0; k < piece.segment_count; ++k)
                    on_piece = on_piece || w.segment_original[static_cast<size_t>(piece.segment(k, w.segment_count()))] == j;
                if (!on_piece) elsewhere = j;
            }
            ASSERT_GE(elsewhere, 0);
            flags[static_cast<size_t>(piece.polyline)].assign(static_cast<size_t>(w.input_segment_count()), 0);
            pinned[static_cast<size_t>(piece.polyline)].assign(static_cast<size_t>(w.input_segment_count()), Vec3::UnitZ());
            flags[static_cast<size_t>(piece.polyline)][static_cast<size_t>(elsewhere)] = 1;
            const PinLookup pin_elsewhere(*net, flags, pinned);

            std::vector<Vec3> fast(static_cast<size_t>(piece.segment_count));
            std::vector<Vec3> general(fast.size());
            flags[static_cast<size_t>(piece.polyline)].clear();
            interpolate_piece(*net, p, oriented, frame, no_pins, fast);
            flags[static_cast<size_t>(piece.polyline)].assign(static_cast<size_t>(w.input_segment_count()), 0);
            flags[static_cast<size_t>(piece.polyline)][static_cast<size_t>(elsewhere)] = 1;
            interpolate_piece(*net, p, oriented, frame, pin_elsewhere, general);
            flags[static_cast<size_t>(piece.polyline)].clear();
            for (size_t k = 0; k < fast.size(); ++k)
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(fast[k][c], general[k][c]) << "trial " << trial << " piece " << p << " segment " << k;
            ++compared;
        }
    }
    EXPECT_GT(compared, 40);
}

}  // namespace
}  // namespace contour::normals
