// Speed of the cross-contour normals (issue 3):
//   - the paper's size (38-76 nodes, 63-123 pieces): target <= 0.1 ms on one core;
//   - growth to 100 000 nodes: near-linear, under 1 s;
//   - re-estimation after one pin on a 10 000-node network: under 1 ms.
// The networks are sections of a lens by two or three plane families, as a
// mine's levels and cross-cuts cut an orebody.
#include "contour/normals/normal_estimator.hpp"

#include "bench_main.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using contour::Polyline3;
using contour::Vec3;

// Closed sections of an ellipsoid with semi-axes (a, b, c) by planes of
// constant coordinate `axis`, `count` of them spread across it.
void add_family(std::vector<Polyline3>& lines, const Vec3& axes, int axis, int count, double spacing)
{
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (int k = 0; k < count; ++k) {
        const double offset = axes[axis] * (-0.9 + 1.8 * (k + 0.5) / count);
        const double shrink = std::sqrt(1.0 - offset * offset / (axes[axis] * axes[axis]));
        const double perimeter = 2.0 * M_PI * std::sqrt(0.5 * (axes[u] * axes[u] + axes[v] * axes[v])) * shrink;
        const int vertices = std::max(12, static_cast<int>(perimeter / spacing));
        Polyline3 line;
        line.id = static_cast<int64_t>(lines.size()) + 1;
        line.closed = true;
        const double phase = 0.3 + 0.17 * static_cast<double>(line.id);
        for (int i = 0; i < vertices; ++i) {
            const double angle = 2.0 * M_PI * i / vertices + phase;
            Vec3 p(520000.0, 6700000.0, 1000.0);
            p[axis] += offset;
            p[u] += axes[u] * shrink * std::cos(angle);
            p[v] += axes[v] * shrink * std::sin(angle);
            line.points.push_back(p);
        }
        lines.push_back(std::move(line));
    }
}

// About 2 * n * n nodes: n x-sections crossing n z-sections twice each. The
// lens grows with n so that sections stay about 6 m apart, as a mine's do:
// 100 000 nodes is a large mine, not a denser sampling of one orebody.
std::vector<Polyline3> lens_grid(int n)
{
    const double scale = n / 23.0;
    const Vec3 axes(75.0 * scale, 25.0 * scale, 40.0 * scale);
    std::vector<Polyline3> lines;
    const double spacing = 1.0;  // a vertex a metre, as digitised sections have
    add_family(lines, axes, 0, n, spacing);
    add_family(lines, axes, 2, n, spacing);
    return lines;
}

std::vector<Polyline3> paper_size()
{
    const Vec3 axes(40.0, 20.0, 12.0);
    std::vector<Polyline3> lines;
    add_family(lines, axes, 0, 3, 2.0);
    add_family(lines, axes, 1, 3, 2.0);
    add_family(lines, axes, 2, 3, 2.0);
    return lines;
}

void report(benchmark::State& state, const contour::NormalResult& r)
{
    state.counters["nodes"] = r.stats.nodes;
    state.counters["pieces"] = r.stats.pieces;
    state.counters["polylines"] = r.stats.polylines;
    state.counters["components"] = r.stats.components;
    size_t vertices = 0;
    for (const auto& line : r.vertex_normals) vertices += line.size();
    state.counters["vertices"] = static_cast<double>(vertices);
}

void BM_normals_paper_size(benchmark::State& state)
{
    const std::vector<Polyline3> lines = paper_size();
    contour::NormalResult last;
    for (auto _ : state) {
        auto result = contour::estimate_normals(lines, {});
        if (!result.ok()) state.SkipWithError(result.status().message().c_str());
        last = std::move(result).value();
    }
    report(state, last);
}
BENCHMARK(BM_normals_paper_size)->Unit(benchmark::kMicrosecond);

// The crossing tolerance of digitised data (a metre or less), not 0.5 % of a
// mine-sized diagonal.
contour::NormalOptions mine_options()
{
    contour::NormalOptions options;
    options.crossing_tolerance = 0.5;
    options.max_segment_length = 4.0;
    return options;
}

void BM_normals_scaling(benchmark::State& state)
{
    const std::vector<Polyline3> lines = lens_grid(static_cast<int>(state.range(0)));
    contour::NormalResult last;
    for (auto _ : state) {
        auto result = contour::estimate_normals(lines, {}, mine_options());
        if (!result.ok()) state.SkipWithError(result.status().message().c_str());
        last = std::move(result).value();
    }
    report(state, last);
    state.counters["ns_per_node"] = benchmark::Counter(static_cast<double>(last.stats.nodes),
                                                       benchmark::Counter::kIsIterationInvariantRate |
                                                           benchmark::Counter::kInvert);
}
BENCHMARK(BM_normals_scaling)->Arg(5)->Arg(23)->Arg(71)->Arg(230)->Unit(benchmark::kMillisecond);

// One pin on a ~10 000-node network, alternating between two opposite
// normals so that every iteration really changes the orientation.
void BM_normals_repin_10k(benchmark::State& state)
{
    const std::vector<Polyline3> lines = lens_grid(71);
    auto estimator = contour::NormalEstimator::create(lines, mine_options());
    if (!estimator.ok()) {
        state.SkipWithError(estimator.status().message().c_str());
        return;
    }
    const bool read_back = state.range(0) != 0;
    const Vec3 n = estimator->result().segment_normals[5][3];
    int flip = 0;
    for (auto _ : state) {
        const Vec3 pin = (flip++ % 2 == 0) ? n : Vec3(-n);
        if (!estimator->pin({lines[5].id, 3, pin}).ok()) state.SkipWithError("pin failed");
        if (read_back) benchmark::DoNotOptimize(estimator->result().vertex_normals[5][3]);
    }
    report(state, estimator->result());
}
BENCHMARK(BM_normals_repin_10k)->Arg(0)->Arg(1)->ArgName("read_result")->Unit(benchmark::kMicrosecond);

}  // namespace

CONTOUR_BENCHMARK_MAIN()
