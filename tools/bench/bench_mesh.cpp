// Marching cubes near the zero set against a full grid, and simplification, on an orebody-sized
// lens (150 x 50 x 24 m) at mine-grid coordinates. Three fields: the analytic lens, where the
// extraction itself dominates; the RbfModel of the lens's mine-like sections (levels every
// 12 m, cross-cuts every 15 m), the field the pipeline really meshes; and the lens plus a
// scalar sum of 2000 r^3 kernels, a deliberately slow field.
#include "contour/mesh/marching_cubes.hpp"
#include "contour/mesh/simplify.hpp"
#include "contour/model/rbf_model.hpp"

#include "bench_main.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using contour::Vec3;

const Vec3 centre(520000.0, 6700000.0, 1000.0);
const Vec3 semi_axes(75, 25, 12);

// min(a) * (|(p - c) / a| - 1): 1-Lipschitz, zero on the ellipsoid.
double lens_value(const Vec3& p) { return semi_axes.minCoeff() * (((p - centre).array() / semi_axes.array()).matrix().norm() - 1); }

Eigen::AlignedBox3d lens_bounds() { return {centre - semi_axes - Vec3::Constant(3), centre + semi_axes + Vec3::Constant(3)}; }

class LensField : public contour::ScalarField {
public:
    double value(const Vec3& p) const override { return lens_value(p); }
    Eigen::AlignedBox3d bounds() const override { return lens_bounds(); }
};

// The lens plus a negligible sum over 2000 centres: the work of an RBF evaluation, the
// surface of the lens.
class KernelCostField : public contour::ScalarField {
public:
    KernelCostField()
    {
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int i = 0; i < 2000; ++i) {
            const Vec3 q(u(rng) * 75, u(rng) * 25, u(rng) * 12);
            x_.push_back(q.x());
            y_.push_back(q.y());
            z_.push_back(q.z());
            w_.push_back(u(rng) * 1e-12);
        }
    }
    double value(const Vec3& p) const override
    {
        const Vec3 local = p - centre;
        double sum = 0;
        for (size_t i = 0; i < w_.size(); ++i) {
            const double dx = local.x() - x_[i], dy = local.y() - y_[i], dz = local.z() - z_[i];
            const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
            sum += w_[i] * r * r * r;
        }
        return lens_value(p) + sum;
    }
    Eigen::AlignedBox3d bounds() const override { return lens_bounds(); }

private:
    std::vector<double> x_, y_, z_, w_;
};

// Closed sections of the lens: ellipses in horizontal levels and vertical cross-cuts, with
// the lens's exact outward normals, about a metre between vertices.
std::vector<contour::OrientedPolyline> lens_sections()
{
    std::vector<contour::OrientedPolyline> sections;
    const auto add_ellipse = [&](int axis, double at) {
        // The section of the lens by the plane x[axis] = at (local coordinates).
        const double s = 1 - (at / semi_axes[axis]) * (at / semi_axes[axis]);
        if (s <= 0.05) return;
        const int u = axis == 2 ? 0 : 1, v = axis == 2 ? 1 : 2;
        const double a = semi_axes[u] * std::sqrt(s), b = semi_axes[v] * std::sqrt(s);
        const int n = std::max(12, static_cast<int>(2 * M_PI * std::max(a, b)));
        contour::OrientedPolyline p;
        p.line.id = static_cast<int64_t>(sections.size()) + 1;
        p.line.closed = true;
        for (int k = 0; k < n; ++k) {
            const double t = 2 * M_PI * k / n;
            Vec3 q = Vec3::Zero();
            q[axis] = at;
            q[u] = a * std::cos(t);
            q[v] = b * std::sin(t);
            p.line.points.push_back(centre + q);
            p.normals.push_back((q.array() / semi_axes.array().square()).matrix().normalized());
        }
        sections.push_back(std::move(p));
    };
    for (int level = 0; level < 2; ++level) add_ellipse(2, -6 + 12.0 * level);         // every 12 m
    for (int cut = 0; cut < 10; ++cut) add_ellipse(0, -67.5 + 15.0 * cut);           // every 15 m
    return sections;
}

const contour::RbfModel& lens_model()
{
    static const contour::RbfModel model = [] {
        const std::vector<contour::OrientedPolyline> sections = lens_sections();
        return contour::RbfModel::build(sections).value();
    }();
    return model;
}

void run(benchmark::State& state, const contour::ScalarField& field)
{
    contour::MarchingCubesOptions options;
    options.cell_size = field.bounds().diagonal().norm() / static_cast<double>(state.range(0));
    options.sampling = state.range(1) == 0 ? contour::IsosurfaceSampling::narrow_band : contour::IsosurfaceSampling::full_grid;
    contour::MarchingCubesStats stats;
    size_t triangles = 0;
    for (auto _ : state) {
        auto mesh = contour::marching_cubes(field, options, &stats);
        if (!mesh.ok()) state.SkipWithError(mesh.status().message().c_str());
        triangles = mesh.ok() ? mesh->triangles.size() : 0;
        benchmark::DoNotOptimize(mesh);
    }
    state.SetLabel(state.range(1) == 0 ? "narrow band" : "full grid");
    state.counters["evaluations"] = static_cast<double>(stats.field_evaluations);
    state.counters["crossing_cells"] = static_cast<double>(stats.crossing_cells);
    state.counters["grid_nodes"] = static_cast<double>((stats.cells[0] + 1) * (stats.cells[1] + 1) * (stats.cells[2] + 1));
    state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_marching_cubes_analytic(benchmark::State& state) { run(state, LensField()); }
void BM_marching_cubes_rbf(benchmark::State& state)
{
    run(state, lens_model());
    state.counters["constraints"] = static_cast<double>(lens_model().stats().constraints);
}
void BM_marching_cubes_kernel_cost(benchmark::State& state)
{
    static const KernelCostField field;
    run(state, field);
}

// Args: cells per bounding-box diagonal, 0 = narrow band / 1 = full grid.
BENCHMARK(BM_marching_cubes_analytic)
    ->ArgsProduct({{100, 150, 300}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_marching_cubes_rbf)
    ->ArgsProduct({{100, 150, 300}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_marching_cubes_kernel_cost)
    ->Args({100, 0})->Args({100, 1})->Args({150, 0})->Args({150, 1})->Args({300, 0})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_simplify(benchmark::State& state)
{
    contour::MarchingCubesOptions options;
    options.cell_size = lens_bounds().diagonal().norm() / static_cast<double>(state.range(0));
    const contour::Mesh mesh = contour::marching_cubes(LensField(), options).value();
    contour::SimplifyOptions simplify;
    simplify.max_error = 0.1;  // metres
    contour::SimplifyStats stats;
    for (auto _ : state) {
        auto simple = contour::simplify_mesh(mesh, simplify, &stats);
        if (!simple.ok()) state.SkipWithError(simple.status().message().c_str());
        benchmark::DoNotOptimize(simple);
    }
    state.counters["triangles_before"] = static_cast<double>(stats.triangles_before);
    state.counters["triangles_after"] = static_cast<double>(stats.triangles_after);
    state.counters["measured_error_m"] = stats.measured_error;
    state.counters["attempts"] = stats.attempts;
}
BENCHMARK(BM_simplify)->Arg(150)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace

CONTOUR_BENCHMARK_MAIN()
