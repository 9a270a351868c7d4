// End-to-end speed of the implicit model (issue 4): normals + RBF solve + near-surface marching
// cubes at a cell of 1/150 of the diagonal + remeshing, on the synthetic folded vein.
//   - the paper's size (63-123 pieces): the vein's levels and cross-cuts, target <= 0.5 s;
//   - ten times more data: the vein's drift windows (ribs, backs, faces), as the demo maps it,
//     and the vein's sections sqrt(10) times denser, target <= 5 s;
//   - an update after one more section against a full rebuild, target <= 20 % of the rebuild
//     (of the RBF model: the pipeline itself has no update path, see BM_model_add_section;
//     BM_model_update_new_normals is what the C ABI's ct_model_update solves), and after one
//     more drift round's sketch on the ten-times data (BM_model_add_sketch_ten_times).
// Peak memory: the pipeline's resident high-water mark, and its growth over what the process
// already held before the case (getrusage), so the cases run largest first.
#include "contour/normals/network_bounds.hpp"
#include "contour/pipeline/model_pipeline.hpp"
#include "contour/synth/bodies.hpp"
#include "contour/synth/drift_windows.hpp"
#include "contour/synth/mine_sections.hpp"
#include "contour/synth/noise.hpp"

#include "bench_main.hpp"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <vector>

namespace {

using contour::Polyline3;

std::unique_ptr<contour::synth::Body> folded_vein()
{
    auto body = contour::synth::make_folded_vein();
    return body.ok() ? std::move(body).value() : nullptr;
}

std::vector<Polyline3> lines_of(const contour::Result<std::vector<contour::synth::SampledPolyline>>& sampled)
{
    std::vector<Polyline3> lines;
    if (!sampled.ok()) return lines;
    std::vector<contour::synth::SampledPolyline> noisy = *sampled;
    if (!contour::synth::add_digitisation_noise(noisy, 0.05, 7).ok()) return lines;
    for (const auto& s : noisy) lines.push_back(s.line);
    return lines;
}

// Levels every 18/denser m and cross-cuts every 22/denser m through the vein, 5 cm digitising
// noise.
std::vector<Polyline3> vein_sections(double denser)
{
    const auto body = folded_vein();
    if (!body) return {};
    contour::synth::MineSectionOptions sections;
    sections.level_spacing = 18.0 / denser;
    sections.cross_cut_spacing = 22.0 / denser;
    sections.longitudinal = false;
    sections.raise = false;
    contour::synth::SliceOptions slice;
    slice.spacing = 1.0;
    return lines_of(contour::synth::mine_sections_of(*body, sections, slice));
}

// 49 intersection nodes and 98 pieces, the middle of the paper's Table 1 (38-76 and 63-123).
std::vector<Polyline3> paper_size_sections() { return vein_sections(1.0); }

// The demo's data: every mapped round's ribs, back and face.
std::vector<Polyline3> drift_window_arcs()
{
    const auto body = folded_vein();
    if (!body) return {};
    const auto windows = contour::synth::drift_windows(*body);
    if (!windows.ok()) return {};
    contour::synth::SliceOptions slice;
    slice.spacing = 0.5;
    return lines_of(contour::synth::slice_drift_windows(*body, *windows, slice));
}

double max_rss_bytes()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

void report(benchmark::State& state, const contour::ModelPipelineResult& r, double rss_before)
{
    state.counters["polylines"] = static_cast<double>(r.normals.stats.polylines);
    state.counters["pieces"] = static_cast<double>(r.normals.stats.pieces);
    state.counters["constraints"] = static_cast<double>(r.model.constraints);
    state.counters["triangles"] = static_cast<double>(r.mesh.triangles.size());
    state.counters["evaluations"] = static_cast<double>(r.isosurface.field_evaluations);
    state.counters["normals_s"] = r.seconds.normals;
    state.counters["solve_s"] = r.seconds.solve;
    state.counters["mesh_s"] = r.seconds.mesh;
    state.counters["remesh_s"] = r.seconds.remesh;
    state.counters["peak_rss_growth_MiB"] = (max_rss_bytes() - rss_before) / (1024.0 * 1024.0);
    state.counters["peak_rss_MiB"] = r.peak_resident_bytes / (1024.0 * 1024.0);
}

void run_pipeline(benchmark::State& state, const std::vector<Polyline3>& lines, const char* target)
{
    if (lines.empty()) {
        state.SkipWithError("could not build the input");
        return;
    }
    const double rss_before = max_rss_bytes();
    contour::ModelPipelineResult last;
    for (auto _ : state) {
        auto result = contour::run_model_pipeline(lines, {});
        if (!result.ok()) {
            state.SkipWithError(result.status().message().c_str());
            return;
        }
        last = std::move(result).value();
    }
    report(state, last, rss_before);
    state.SetLabel(target);
}

void BM_pipeline_ten_times(benchmark::State& state) { run_pipeline(state, drift_window_arcs(), "<= 5 s"); }
BENCHMARK(BM_pipeline_ten_times)->Unit(benchmark::kMillisecond)->UseRealTime();

// Ten times the pieces the other way: the paper-size vein cut sqrt(10) times denser (levels 5.7 m
// and cross-cuts 7 m apart), about 1,000 pieces and three times the constraints.
void BM_pipeline_ten_times_sections(benchmark::State& state)
{
    run_pipeline(state, vein_sections(std::sqrt(10.0)), "<= 5 s");
}
BENCHMARK(BM_pipeline_ten_times_sections)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_pipeline_paper_size(benchmark::State& state) { run_pipeline(state, paper_size_sections(), "<= 0.5 s"); }
BENCHMARK(BM_pipeline_paper_size)->Unit(benchmark::kMillisecond)->UseRealTime();

// The update and rebuild cases' options: every hardware thread, or CONTOUR_BENCH_THREADS of them
// (callgrind, run on one, counts the instructions of an update and of a rebuild).
void use_bench_threads(contour::ModelOptions& options)
{
    if (const char* threads = std::getenv("CONTOUR_BENCH_THREADS"))
        options.solve.threads = static_cast<unsigned>(std::strtoul(threads, nullptr, 10));
}

// threads: 0 for the bench's setting (above), else that many.
contour::ModelOptions model_options(unsigned threads = 0)
{
    contour::ModelOptions options;
    use_bench_threads(options);
    if (threads != 0) options.solve.threads = threads;
    return options;
}

// A model of `polylines` built from scratch, each iteration.
void time_rebuild(benchmark::State& state, const std::vector<contour::OrientedPolyline>& polylines,
                  const contour::ModelOptions& options)
{
    if (polylines.empty()) {
        state.SkipWithError("could not build the input");
        return;
    }
    size_t constraints = 0;
    for (auto _ : state) {
        auto built = contour::RbfModel::build(polylines, options);
        if (!built.ok()) {
            state.SkipWithError(built.status().message().c_str());
            return;
        }
        constraints = built->stats().constraints;
    }
    state.counters["constraints"] = static_cast<double>(constraints);
    state.SetLabel("(context)");
}

// A model of `before` built untimed, then `update` (the timed part) applied to it, each
// iteration. Returns the last model, or nothing after an error (the benchmark is skipped).
template <class Update>
std::optional<contour::RbfModel> time_update(benchmark::State& state,
                                             const std::vector<contour::OrientedPolyline>& before,
                                             const contour::ModelOptions& options, Update&& update)
{
    if (before.empty()) {
        state.SkipWithError("could not build the input");
        return std::nullopt;
    }
    std::optional<contour::RbfModel> model;
    for (auto _ : state) {
        state.PauseTiming();
        auto built = contour::RbfModel::build(before, options);
        if (!built.ok()) {
            state.SkipWithError(built.status().message().c_str());
            return std::nullopt;
        }
        model.emplace(std::move(built).value());
        state.ResumeTiming();
        const contour::Status status = update(*model);
        if (!status.ok()) {
            state.SkipWithError(status.message().c_str());
            return std::nullopt;
        }
    }
    return model;
}

// The pipeline has no update path: after a new section it re-estimates the normals (a few ms)
// and re-meshes in full. What updates in place is the RBF model, so the update is measured
// there: adding one cross-cut near the middle of the paper-size vein against building the
// model of every section (the same normals in both). The update borders the kept Cholesky
// factors of the cells the section reaches (cells_bordered; factor_MiB kept for the next one).
struct UpdateCase {
    std::vector<contour::OrientedPolyline> before;
    std::vector<contour::OrientedPolyline> section;
    std::vector<contour::OrientedPolyline> all;  // before, then section: the polylines of the updated model
    // The model of `before`'s frame, which the update keeps: the rebuild it must equal is in it.
    std::optional<contour::ModelFrame> frame;
};

// c.all from c.before and c.section, and the frame of the model of c.before, for the rebuild
// that an update of it must equal.
void complete_case(UpdateCase& c)
{
    c.all = c.before;
    c.all.insert(c.all.end(), c.section.begin(), c.section.end());
    auto before = contour::RbfModel::build(c.before, model_options());
    if (before.ok()) c.frame = before->frame();
}

// The largest difference between `model` and the model of `polylines` built afresh in its frame,
// at every 5th constraint and 1 m off it, relative to the largest |value| there (issue 4 asks
// for 1e-6); -1 if the rebuild fails.
double rebuild_difference(const contour::RbfModel& model, const std::vector<contour::OrientedPolyline>& polylines,
                          contour::ModelOptions options)
{
    options.frame = model.frame();
    auto rebuilt = contour::RbfModel::build(polylines, options);
    if (!rebuilt.ok()) return -1;
    double worst = 0, largest = 0;
    const std::span<const contour::Constraint> constraints = model.constraints();
    for (size_t i = 0; i < constraints.size(); i += 5)
        for (const contour::Vec3& off : {contour::Vec3(0, 0, 0), contour::Vec3(0.6, -0.5, 0.6)}) {
            const contour::Vec3 p = model.frame().to_world(constraints[i].position) + off;
            const double rebuilt_value = rebuilt->value(p);
            worst = std::max(worst, std::abs(model.value(p) - rebuilt_value));
            largest = std::max(largest, std::abs(rebuilt_value));
        }
    return worst / largest;
}

const UpdateCase& update_case()
{
    static const UpdateCase c = [] {
        UpdateCase u;
        const std::vector<Polyline3> lines = paper_size_sections();
        auto normals = contour::estimate_normals(lines, {});
        if (!normals.ok()) return u;
        u.all = contour::oriented_polylines(lines, *normals);
        // Levels come first, then the cross-cuts along strike.
        const size_t added = u.all.size() - (u.all.size() - 1) / 3;
        u.before = u.all;
        u.section = {u.before[added]};
        u.before.erase(u.before.begin() + static_cast<std::ptrdiff_t>(added));
        complete_case(u);
        return u;
    }();
    return c;
}

// Times adding c.section to the model of c.before on `threads` threads (0: the bench's setting),
// and reports what the update did.
void time_added_polylines(benchmark::State& state, const UpdateCase& c, const char* target, unsigned threads = 0)
{
    const std::optional<contour::RbfModel> model = time_update(
        state, c.before, model_options(threads), [&](contour::RbfModel& m) { return m.add_polylines(c.section); });
    if (!model) return;
    const contour::UpdateStats& u = model->stats().last_update;
    state.counters["polylines_added"] = static_cast<double>(c.section.size());
    state.counters["constraints"] = static_cast<double>(model->stats().constraints);
    state.counters["added"] = static_cast<double>(u.constraints_added);
    state.counters["cells_solved"] = static_cast<double>(u.cells_solved);
    state.counters["cells_reused"] = static_cast<double>(u.cells_reused);
    state.counters["cells_bordered"] = static_cast<double>(u.cells_bordered);
    state.counters["factor_MiB"] = static_cast<double>(model->stats().factor_bytes) / (1024.0 * 1024.0);
    state.counters["incremental"] = u.incremental ? 1 : 0;
    state.counters["rebuild_difference"] = rebuild_difference(*model, c.all, model_options());
    state.SetLabel(target);
}

// The rebuild an update of c.before by c.section must equal: all the polylines, in its frame.
void time_rebuild_of(benchmark::State& state, const UpdateCase& c, unsigned threads = 0)
{
    contour::ModelOptions options = model_options(threads);
    options.frame = c.frame;
    time_rebuild(state, c.all, options);
}

void BM_model_add_section(benchmark::State& state)
{
    time_added_polylines(state, update_case(), "<= 20 % of BM_model_rebuild");
}
BENCHMARK(BM_model_add_section)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_model_rebuild(benchmark::State& state) { time_rebuild_of(state, update_case()); }
BENCHMARK(BM_model_rebuild)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same pair on one thread: the share of the work, without the parts that run on one thread
// while the other waits.
void BM_model_add_section_one_thread(benchmark::State& state)
{
    time_added_polylines(state, update_case(), "<= 20 % of BM_model_rebuild_one_thread", 1);
}
BENCHMARK(BM_model_add_section_one_thread)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_model_rebuild_one_thread(benchmark::State& state) { time_rebuild_of(state, update_case(), 1); }
BENCHMARK(BM_model_rebuild_one_thread)->Unit(benchmark::kMillisecond)->UseRealTime();

// The field case at ten times the paper's data: the demo's drift windows, the model built from
// every mapped round but one, then that round's sketch (its ribs, back and face: the arcs of four
// consecutive windows) added, against building the model of everything. The round is the one
// mapped at the middle of the data, so that it lands among the others, not at an edge.
const UpdateCase& sketch_update_case()
{
    static const UpdateCase c = [] {
        UpdateCase u;
        const std::vector<Polyline3> lines = drift_window_arcs();
        if (lines.empty()) return u;
        auto normals = contour::estimate_normals(lines, {});
        if (!normals.ok()) return u;
        const std::vector<contour::OrientedPolyline> oriented = contour::oriented_polylines(lines, *normals);
        // Windows come four to a round (left rib, right rib, back, face): sketch_id / 4 is the round.
        const int64_t round = oriented[oriented.size() / 2].line.provenance.sketch_id / 4;
        for (const auto& p : oriented) (p.line.provenance.sketch_id / 4 == round ? u.section : u.before).push_back(p);
        complete_case(u);
        return u;
    }();
    return c;
}

void BM_model_add_sketch_ten_times(benchmark::State& state)
{
    time_added_polylines(state, sketch_update_case(), "<= 20 % of BM_model_rebuild_ten_times");
}
BENCHMARK(BM_model_add_sketch_ten_times)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_model_rebuild_ten_times(benchmark::State& state) { time_rebuild_of(state, sketch_update_case()); }
BENCHMARK(BM_model_rebuild_ten_times)->Unit(benchmark::kMillisecond)->UseRealTime();

// What ct_model_update does after that cross-cut: every normal estimated again (the section's
// crossings turn the levels' normals near it, so their off-surface constraints move too), then
// the kept model updated by the difference of its constraints, in the rounded frame the C ABI
// uses (ConstraintOptions::stable_frame). New polylines go last, as the C ABI adds them.
struct RenormalledCase {
    std::vector<contour::OrientedPolyline> before;
    std::vector<contour::OrientedPolyline> after;
};

// The normals' tolerances from the rounded diagonal, as the pipeline and ct_model_update resolve them.
contour::NormalOptions stable_normal_options(const std::vector<Polyline3>& lines)
{
    return contour::pipeline_normal_options(lines, {});
}

const RenormalledCase& renormalled_case()
{
    static const RenormalledCase c = [] {
        RenormalledCase r;
        std::vector<Polyline3> lines = paper_size_sections();
        if (lines.empty()) return r;
        const size_t added = lines.size() - (lines.size() - 1) / 3;
        const Polyline3 section = lines[added];
        lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(added));
        auto before = contour::estimate_normals(lines, {}, stable_normal_options(lines));
        lines.push_back(section);
        auto after = contour::estimate_normals(lines, {}, stable_normal_options(lines));
        if (!before.ok() || !after.ok()) return r;
        r.after = contour::oriented_polylines(lines, *after);
        lines.pop_back();
        r.before = contour::oriented_polylines(lines, *before);
        return r;
    }();
    return c;
}

contour::ModelOptions stable_frame_options()
{
    contour::ModelOptions options = contour::ModelPipelineOptions{}.model;
    use_bench_threads(options);
    return options;
}

void BM_model_update_new_normals(benchmark::State& state)
{
    const RenormalledCase& c = renormalled_case();
    const std::optional<contour::RbfModel> model = time_update(
        state, c.before, stable_frame_options(), [&](contour::RbfModel& m) { return m.replace_polylines(c.after); });
    if (!model) return;
    const contour::UpdateStats& u = model->stats().last_update;
    state.counters["constraints"] = static_cast<double>(model->stats().constraints);
    state.counters["added"] = static_cast<double>(u.constraints_added);
    state.counters["removed"] = static_cast<double>(u.constraints_removed);
    state.counters["cells"] = static_cast<double>(model->stats().cells);
    state.counters["cells_solved"] = static_cast<double>(u.cells_solved);
    state.counters["cells_bordered"] = static_cast<double>(u.cells_bordered);
    state.counters["cells_moved"] = static_cast<double>(u.cells_moved);
    state.counters["moved_iterations"] = static_cast<double>(u.moved_iterations);
    state.counters["incremental"] = u.incremental ? 1 : 0;
    // Untimed: the update against a rebuild in its frame.
    state.counters["rebuild_difference"] = rebuild_difference(*model, c.after, stable_frame_options());
    state.SetLabel("<= 20 % of BM_model_rebuild_new_normals");
}
BENCHMARK(BM_model_update_new_normals)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_model_rebuild_new_normals(benchmark::State& state)
{
    time_rebuild(state, renormalled_case().after, stable_frame_options());
}
BENCHMARK(BM_model_rebuild_new_normals)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

CONTOUR_BENCHMARK_MAIN()
