// The paper's Table 1 on the synthetic cases (synthetic_cases.hpp), as JSON for report.py:
// N_pt (intersection nodes), N_pl (polyline pieces), N_se (pinned segments), T_ne (normals
// without pins), T_de (the re-estimation after the pins: the paper's "normal dynamic
// estimation"), model + mesh, T_to (the whole pipeline with the pins), the Hausdorff distance
// min/max/RMS between the model on the pinned normals and the model on the paper's standard-PCA
// normals, both models against the true surface, and peak memory. Then a scaling series.
//
//   table1 [--cases NAME,NAME...] [--no-scaling]   all cases (each in a child process), then scaling
//   table1 --case NAME                              one case, as one JSON object
//
// Pins: the geologist takes the top three suggestions in turn and confirms each or pins its
// opposite, as the true normal says; where nothing is suggested, the middle of the longest
// arc not pinned yet. Peak memory is the child's resident high-water mark
// (getrusage) right after the pinned pipeline ran, before anything measured it.
#include "synthetic_cases.hpp"
#include "contour/freed_memory.hpp"

#include "contour/mesh/mesh_distance.hpp"
#include "contour/normals/network_bounds.hpp"
#include "contour/pipeline/model_pipeline.hpp"
#include "contour/synth/bodies.hpp"
#include "contour/synth/mine_sections.hpp"
#include "contour/synth/noise.hpp"

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

extern char** environ;

namespace contour::bench {
namespace {

constexpr int max_pins = 3;
constexpr int normal_repetitions = 5;
constexpr int pipeline_repetitions = 3;

double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

double max_rss_mib()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

// The least distance from a vertex of `from` to the surface of `to`: the Min of the paper's
// Hausdorff triple. Triangles are binned in cubes of side h; a vertex searches its cube and
// the 26 around it, which holds every triangle within h of it, so a minimum found <= h is
// exact; otherwise h doubles.
double min_vertex_distance(const Mesh& from, const Mesh& to, double h)
{
    const auto cell_of = [&](const Vec3& p) {
        return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / h)), static_cast<int>(std::floor(p.y() / h)),
                               static_cast<int>(std::floor(p.z() / h)));
    };
    const auto key = [](int x, int y, int z) {
        return (static_cast<int64_t>(x) & 0x1FFFFF) | ((static_cast<int64_t>(y) & 0x1FFFFF) << 21) |
               ((static_cast<int64_t>(z) & 0x1FFFFF) << 42);
    };
    while (true) {
        std::unordered_map<int64_t, std::vector<uint32_t>> cells;
        for (uint32_t t = 0; t < to.triangles.size(); ++t) {
            Eigen::AlignedBox3d box;
            for (uint32_t v : to.triangles[t]) box.extend(to.vertices[v]);
            const Eigen::Vector3i lo = cell_of(box.min()), hi = cell_of(box.max());
            for (int x = lo.x(); x <= hi.x(); ++x)
                for (int y = lo.y(); y <= hi.y(); ++y)
                    for (int z = lo.z(); z <= hi.z(); ++z) cells[key(x, y, z)].push_back(t);
        }
        double best = std::numeric_limits<double>::infinity();
        for (const Vec3& v : from.vertices) {
            const Vec3 p = v + (from.origin - to.origin);
            const Eigen::Vector3i c = cell_of(p);
            for (int dx = -1; dx <= 1; ++dx)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dz = -1; dz <= 1; ++dz) {
                        const auto found = cells.find(key(c.x() + dx, c.y() + dy, c.z() + dz));
                        if (found == cells.end()) continue;
                        for (uint32_t t : found->second) {
                            const auto& tri = to.triangles[t];
                            best = std::min(best, point_triangle_distance(p, to.vertices[tri[0]], to.vertices[tri[1]],
                                                                          to.vertices[tri[2]]));
                        }
                    }
        }
        if (best <= h) return best;
        h *= 2.0;
    }
}

struct PinnedNormals {
    std::vector<SegmentPin> pins;
    std::vector<std::vector<Vec3>> unpinned_normals;  // the improved method before any pin
    double unpinned_seconds = 0;  // T_ne
    double pinning_seconds = 0;   // T_de
};

// The segment's current normal, confirmed or turned as the true normals of its ends say.
SegmentPin answered(const SyntheticCase& c, size_t line, int32_t segment, const Vec3& current)
{
    const auto& truth = c.sampled[line].true_normals;
    const size_t s = static_cast<size_t>(segment);
    const Vec3 t = truth[s] + truth[(s + 1) % truth.size()];
    return {c.lines[line].id, segment, current.dot(t) >= 0.0 ? current : Vec3(-current)};
}

// The best suggestion not pinned yet; where the estimator suggests nothing (it doubts nothing), the middle
// segment of the longest polyline not pinned yet, as a geologist marks the ore side of a few arcs.
Result<SegmentPin> next_pin(const SyntheticCase& c, const NormalResult& r, const std::vector<SegmentPin>& pins)
{
    for (const PinSuggestion& pick : r.suggestions) {
        const bool pinned = std::any_of(pins.begin(), pins.end(), [&](const SegmentPin& p) {
            return p.polyline_id == pick.polyline_id && p.segment == pick.segment;
        });
        if (pinned) continue;
        for (size_t l = 0; l < c.lines.size(); ++l)
            if (c.lines[l].id == pick.polyline_id) return answered(c, l, pick.segment, pick.current_normal);
        return Status::error(Errc::internal, "a suggestion names an unknown polyline");
    }
    size_t longest = c.lines.size();
    for (size_t l = 0; l < c.lines.size(); ++l) {
        const bool pinned = std::any_of(pins.begin(), pins.end(),
                                        [&](const SegmentPin& p) { return p.polyline_id == c.lines[l].id; });
        if (!pinned && c.lines[l].segment_count() > 0 &&
            (longest == c.lines.size() || c.lines[l].length() > c.lines[longest].length()))
            longest = l;
    }
    if (longest == c.lines.size()) return Status::error(Errc::degenerate, "no polyline left to pin");
    const int32_t segment = static_cast<int32_t>(c.lines[longest].segment_count() / 2);
    return answered(c, longest, segment, r.segment_normals[longest][static_cast<size_t>(segment)]);
}

// Pins chosen by next_pin, each answered from the truth; each pin re-estimates incrementally.
Result<PinnedNormals> pin_suggestions(const SyntheticCase& c)
{
    PinnedNormals out;
    std::vector<double> unpinned, pinning;
    for (int rep = 0; rep < normal_repetitions; ++rep) {
        auto start = std::chrono::steady_clock::now();
        CT_ASSIGN_OR_RETURN(NormalEstimator estimator, NormalEstimator::create(c.lines));
        const NormalResult& before = estimator.result();
        unpinned.push_back(seconds_since(start));
        if (rep == 0) out.unpinned_normals = before.vertex_normals;
        start = std::chrono::steady_clock::now();
        for (int p = 0; p < max_pins; ++p) {
            if (rep == 0) {
                CT_ASSIGN_OR_RETURN(const SegmentPin pin, next_pin(c, estimator.result(), out.pins));
                out.pins.push_back(pin);
            }
            CT_RETURN_IF_ERROR(estimator.pin(out.pins[static_cast<size_t>(p)]));
            (void)estimator.result();
        }
        // The first repetition also chose the pins: only the later ones time pinning alone.
        if (rep > 0) pinning.push_back(seconds_since(start));
    }
    out.unpinned_seconds = median(unpinned);
    out.pinning_seconds = median(pinning);
    return out;
}

struct PipelineRun {
    ModelPipelineResult result;
    double total_seconds = 0;
    double model_mesh_seconds = 0;
};

Result<PipelineRun> run_pipeline(const SyntheticCase& c, const std::vector<SegmentPin>& pins,
                                 const ModelPipelineOptions& options, int repetitions)
{
    PipelineRun run;
    std::vector<double> totals, model_mesh;
    for (int rep = 0; rep < repetitions; ++rep) {
        CT_ASSIGN_OR_RETURN(run.result, run_model_pipeline(c.lines, pins, options));
        const StageSeconds& s = run.result.seconds;
        totals.push_back(s.total());
        model_mesh.push_back(s.solve + s.mesh + s.remesh);
    }
    run.total_seconds = median(totals);
    run.model_mesh_seconds = median(model_mesh);
    return run;
}

std::string accuracy_json(const SyntheticCase& c, const ModelPipelineResult& r, const TruthError& e)
{
    return "{\"within_15_deg\": " + json_number(share_within(c, r.normals.vertex_normals, 15.0)) +
           ", \"outward\": " + json_number(share_within(c, r.normals.vertex_normals, 90.0)) +
           ", \"rms_pct\": " + json_number(e.rms_percent) + ", \"hausdorff_pct\": " + json_number(e.hausdorff_percent) +
           "}";
}

Result<std::string> run_case(const std::string& name)
{
    CT_ASSIGN_OR_RETURN(const SyntheticCase c, make_synthetic_case(name));
    const double rss_before = max_rss_mib();
    CT_ASSIGN_OR_RETURN(const PinnedNormals pinned, pin_suggestions(c));
    CT_ASSIGN_OR_RETURN(const PipelineRun ours, run_pipeline(c, pinned.pins, {}, pipeline_repetitions));
    const double rss_peak = max_rss_mib();

    ModelPipelineOptions standard;
    standard.normals.method = NormalMethod::standard_pca;
    CT_ASSIGN_OR_RETURN(const PipelineRun pca, run_pipeline(c, {}, standard, 1));

    const double diagonal = polyline_diagonal(c.lines);
    DistanceOptions sampling;
    sampling.spacing = distance_sampling_fraction * diagonal;
    CT_ASSIGN_OR_RETURN(const SurfaceDistance apart, hausdorff_distance(ours.result.mesh, pca.result.mesh, sampling));
    const double closest = std::min(min_vertex_distance(ours.result.mesh, pca.result.mesh, diagonal / 100.0),
                                    min_vertex_distance(pca.result.mesh, ours.result.mesh, diagonal / 100.0));

    CT_ASSIGN_OR_RETURN(const TruthReference truth, TruthReference::create(c));
    CT_ASSIGN_OR_RETURN(const TruthError ours_error, truth.error_of(ours.result.mesh));
    CT_ASSIGN_OR_RETURN(const TruthError pca_error, truth.error_of(pca.result.mesh));

    const NormalStats& stats = ours.result.normals.stats;
    const auto pct = [&](double metres) { return json_number(100.0 * metres / diagonal); };
    std::string json = "{\"name\": \"" + c.name + "\", \"body\": \"" + c.body->name() + "\", \"layout\": \"" + c.layout +
                       "\"";
    json += ", \"N_pt\": " + std::to_string(stats.nodes) + ", \"N_pl\": " + std::to_string(stats.pieces) +
            ", \"polylines\": " + std::to_string(stats.polylines) + ", \"N_se\": " + std::to_string(pinned.pins.size());
    json += ", \"vertices\": " + std::to_string([&] {
                size_t n = 0;
                for (const auto& line : c.lines) n += line.points.size();
                return n;
            }());
    json += ", \"constraints\": " + std::to_string(ours.result.model.constraints) +
            ", \"triangles\": " + std::to_string(ours.result.mesh.triangles.size()) +
            ", \"diagonal_m\": " + json_number(diagonal);
    json += ", \"T_ne_ms\": " + json_number(1e3 * pinned.unpinned_seconds) +
            ", \"T_de_ms\": " + json_number(1e3 * pinned.pinning_seconds) +
            ", \"T_model_mesh_s\": " + json_number(ours.model_mesh_seconds) +
            ", \"T_to_s\": " + json_number(ours.total_seconds) +
            ", \"T_to_standard_pca_s\": " + json_number(pca.total_seconds);
    json += ", \"hausdorff_vs_standard_pca\": {\"min_pct\": " + pct(closest) + ", \"max_pct\": " + pct(apart.max) +
            ", \"rms_pct\": " + pct(apart.rms) + "}";
    json += ", \"truth\": {\"unpinned_normals\": {\"within_15_deg\": " +
            json_number(share_within(c, pinned.unpinned_normals, 15.0)) +
            ", \"outward\": " + json_number(share_within(c, pinned.unpinned_normals, 90.0)) + "}";
    json += ", \"pinned\": " + accuracy_json(c, ours.result, ours_error) +
            ", \"standard_pca\": " + accuracy_json(c, pca.result, pca_error) + "}";
    json += ", \"rss_before_MiB\": " + json_number(rss_before) + ", \"peak_rss_MiB\": " + json_number(rss_peak) + "}";
    return json;
}

// Runs `table1 --case NAME` as a child, so that its peak memory is the case's alone.
Result<std::string> run_case_in_child(const std::string& name)
{
    int out[2];
    if (pipe(out) != 0) return Status::error(Errc::io, "pipe: " + std::string(std::strerror(errno)));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    std::string self = "/proc/self/exe", flag = "--case", case_name = name;
    char* argv[] = {self.data(), flag.data(), case_name.data(), nullptr};
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    if (spawned != 0) {
        close(out[0]);
        return Status::error(Errc::internal, "posix_spawn: " + std::string(std::strerror(spawned)));
    }
    std::string text;
    char buffer[4096];
    ssize_t n = 0;
    while ((n = read(out[0], buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<size_t>(n));
    close(out[0]);
    int status = 0;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return Status::error(Errc::internal, "the case " + name + " failed in its child process");
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
}

// Growth: the ellipsoidal lens sectioned ever more densely (levels every `spacing` metres,
// cross-cuts every 1.25 spacing): normals time against nodes, model + mesh against constraints.
Result<std::string> scaling_point(double spacing)
{
    CT_ASSIGN_OR_RETURN(const std::unique_ptr<synth::Body> body, synth::make_ellipsoidal_lens());
    synth::MineSectionOptions sections;
    sections.level_spacing = spacing;
    sections.cross_cut_spacing = 1.25 * spacing;
    sections.longitudinal = false;
    sections.raise = false;
    CT_ASSIGN_OR_RETURN(std::vector<synth::SampledPolyline> sampled, synth::mine_sections_of(*body, sections));
    CT_RETURN_IF_ERROR(synth::add_digitisation_noise(sampled, 0.05, 7));
    std::vector<Polyline3> lines;
    for (const auto& s : sampled) lines.push_back(s.line);

    std::vector<double> normal_seconds;
    NormalStats stats;
    for (int rep = 0; rep < pipeline_repetitions; ++rep) {
        const auto start = std::chrono::steady_clock::now();
        CT_ASSIGN_OR_RETURN(const NormalResult normals, estimate_normals(lines, {}));
        normal_seconds.push_back(seconds_since(start));
        stats = normals.stats;
    }
    CT_ASSIGN_OR_RETURN(const ModelPipelineResult r, run_model_pipeline(lines, {}));
    return "{\"level_spacing_m\": " + json_number(spacing) + ", \"nodes\": " + std::to_string(stats.nodes) +
           ", \"pieces\": " + std::to_string(stats.pieces) + ", \"normals_s\": " + json_number(median(normal_seconds)) +
           ", \"constraints\": " + std::to_string(r.model.constraints) +
           ", \"model_mesh_s\": " + json_number(r.seconds.solve + r.seconds.mesh + r.seconds.remesh) +
           ", \"triangles\": " + std::to_string(r.mesh.triangles.size()) + "}";
}

int fail(const Status& status)
{
    std::fprintf(stderr, "table1: %s\n", status.to_string().c_str());
    return 1;
}

int run(int argc, char** argv)
{
    std::vector<std::string> names = synthetic_case_names();
    bool scaling = true;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--case" && i + 1 < argc) {
            Result<std::string> json = run_case(argv[i + 1]);
            if (!json.ok()) return fail(json.status());
            std::printf("%s\n", json->c_str());
            return 0;
        }
        if (arg == "--cases" && i + 1 < argc) {
            names = split_case_list(argv[++i]);
        } else if (arg == "--no-scaling") {
            scaling = false;
        } else {
            std::fprintf(stderr, "usage: table1 [--cases NAME,NAME...] [--no-scaling] | table1 --case NAME\n");
            return 2;
        }
    }
    const Result<std::string> cases = cases_json(names, "table1", run_case_in_child);
    if (!cases.ok()) return fail(cases.status());
    std::string json = "{\"cases\": " + *cases + ",\n \"scaling\": [";
    if (scaling) {
        const double spacings[] = {24.0, 12.0, 6.0, 3.0, 1.5};
        for (size_t i = 0; i < std::size(spacings); ++i) {
            std::fprintf(stderr, "table1: scaling, levels every %g m\n", spacings[i]);
            Result<std::string> point = scaling_point(spacings[i]);
            if (!point.ok()) return fail(point.status());
            json += (i == 0 ? "\n  " : ",\n  ") + *point;
        }
    }
    json += "]}\n";
    std::fputs(json.c_str(), stdout);
    return 0;
}

}  // namespace
}  // namespace contour::bench

int main(int argc, char** argv) { contour::keep_freed_memory(); return contour::bench::run(argc, argv); }
