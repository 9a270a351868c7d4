// The implicit model's solve, batched evaluation and incremental updates for
// 500 to 50 000 constraints. Data: an ellipsoidal lens mapped like a mine
// (levels 12 m apart, cross-cuts every 15 m, samples every 1.6 m, eps 0.4 m);
// larger N means a larger orebody with the same sampling, as in a growing mine.
#include "analytic_ellipsoid.hpp"
#include "contour/model/rbf_model.hpp"

#include "bench_main.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <numbers>
#include <optional>

namespace {

using contour::OrientedPolyline;
using contour::RbfModel;
using contour::RbfSolver;
using contour::Vec3;

struct Data {
    contour::testing::Ellipsoid body;
    std::vector<OrientedPolyline> sections;
    size_t constraints = 0;
};

contour::ModelOptions options_for(RbfSolver solver)
{
    contour::ModelOptions options;
    options.solve.solver = solver;
    options.solve.dense_limit = 4000;
    options.constraints.spacing = 1.6;
    options.constraints.offset = 0.4;
    return options;
}

std::vector<OrientedPolyline> lens_sections(const contour::testing::Ellipsoid& body)
{
    // About one vertex every 2 m of perimeter, as a traced sketch after Douglas-Peucker.
    const double perimeter =
        2 * std::numbers::pi * std::sqrt((body.axes.x() * body.axes.x() + body.axes.y() * body.axes.y()) / 2);
    return contour::testing::mine_sections(body, 12, 15, static_cast<int>(perimeter / 2));
}

// A lens scaled until its sections give about `target` constraints.
const Data& data_with(size_t target)
{
    static std::map<size_t, Data> cache;
    auto it = cache.find(target);
    if (it != cache.end()) return it->second;
    double low = 0.1, high = 10;
    Data data;
    for (int step = 0; step < 30; ++step) {
        const double k = std::sqrt(low * high);
        data.body = {Vec3(520000, 6700000, 1000), Vec3(75, 25, 12) * k};
        data.sections = lens_sections(data.body);
        const auto frame = contour::make_model_frame(data.sections, options_for(RbfSolver::dense).constraints);
        const auto set = contour::make_constraints(data.sections, *frame);
        data.constraints = set->constraints.size();
        if (data.constraints > target * 1.02)
            high = k;
        else if (data.constraints < target * 0.98)
            low = k;
        else
            break;
    }
    return cache.emplace(target, std::move(data)).first->second;
}

void report(benchmark::State& state, const RbfModel& model)
{
    state.counters["constraints"] = static_cast<double>(model.stats().constraints);
    state.counters["cells"] = static_cast<double>(model.stats().cells);
    state.counters["largest_cell"] = static_cast<double>(model.stats().largest_cell);
}

void solve(benchmark::State& state, RbfSolver solver)
{
    const Data& data = data_with(static_cast<size_t>(state.range(0)));
    for (auto _ : state) {
        auto model = RbfModel::build(data.sections, options_for(solver));
        if (!model.ok()) {
            state.SkipWithError(model.status().to_string().c_str());
            return;
        }
        report(state, *model);
        benchmark::DoNotOptimize(model);
    }
}

void BM_solve_dense(benchmark::State& state)
{
    solve(state, RbfSolver::dense);
}
void BM_solve_partition(benchmark::State& state)
{
    solve(state, RbfSolver::partition_of_unity);
}
BENCHMARK(BM_solve_dense)->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_solve_partition)->Arg(500)->Arg(2000)->Arg(8000)->Arg(50000)->Unit(benchmark::kMillisecond)->UseRealTime();

// values() on points near the surface (within 3 m), as a narrow-band mesher asks for them.
void evaluate(benchmark::State& state, RbfSolver solver)
{
    const Data& data = data_with(static_cast<size_t>(state.range(0)));
    auto model = RbfModel::build(data.sections, options_for(solver));
    if (!model.ok()) {
        state.SkipWithError(model.status().to_string().c_str());
        return;
    }
    const auto points = contour::testing::near_surface_points(data.body, 10000, 3.0);
    std::vector<double> values(points.size());
    for (auto _ : state) {
        model->values(points, values);
        benchmark::DoNotOptimize(values.data());
    }
    report(state, *model);
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * points.size()));
}

void BM_evaluate_dense(benchmark::State& state)
{
    evaluate(state, RbfSolver::dense);
}
void BM_evaluate_partition(benchmark::State& state)
{
    evaluate(state, RbfSolver::partition_of_unity);
}
BENCHMARK(BM_evaluate_dense)->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_evaluate_partition)
    ->Arg(500)
    ->Arg(2000)
    ->Arg(8000)
    ->Arg(50000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Adding the last cross-cut to a model of the others: compare with BM_solve_* of the same N.
void update(benchmark::State& state, RbfSolver solver)
{
    const Data& data = data_with(static_cast<size_t>(state.range(0)));
    // The cross-cuts follow the levels; the new section is one near the middle of the body.
    const size_t added = data.sections.size() - (data.sections.size() - 2) / 2;
    std::vector<OrientedPolyline> before = data.sections;
    const std::vector<OrientedPolyline> section = {before[added]};
    before.erase(before.begin() + static_cast<std::ptrdiff_t>(added));
    std::optional<RbfModel> model;
    for (auto _ : state) {
        state.PauseTiming();
        auto built = RbfModel::build(before, options_for(solver));
        if (!built.ok()) {
            state.SkipWithError(built.status().to_string().c_str());
            return;
        }
        model.emplace(std::move(built).value());
        state.ResumeTiming();
        const contour::Status status = model->add_polylines(section);
        if (!status.ok()) {
            state.SkipWithError(status.to_string().c_str());
            return;
        }
        state.PauseTiming();
        report(state, *model);
        state.counters["cells_solved"] = static_cast<double>(model->stats().last_update.cells_solved);
        state.counters["added"] = static_cast<double>(model->stats().last_update.constraints_added);
        model.reset();  // freeing a large model is not part of the update
        state.ResumeTiming();
    }
}

void BM_update_dense(benchmark::State& state)
{
    update(state, RbfSolver::dense);
}
void BM_update_partition(benchmark::State& state)
{
    update(state, RbfSolver::partition_of_unity);
}
BENCHMARK(BM_update_dense)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_update_partition)
    ->Arg(2000)
    ->Arg(8000)
    ->Arg(50000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);

}  // namespace

CONTOUR_BENCHMARK_MAIN()
