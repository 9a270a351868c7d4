// contour_demo: the field pipeline end to end on generated sketch photos.
//
//   contour_demo photos --out DIR [--body NAME] [--drifts N] [--seed S]
//       photographs the drift-window sketches of a synthetic body: DIR/sketch_NNN.jpg + .json
//   contour_demo run --photos DIR --out DIR [--truth NAME] [--pins N]
//       vectorize, georeference, normals with pins, model, mesh files, picture, summary.
//       --truth names the body the photos were drawn from: it answers the pin
//       questions (which side is ore) and scores the model at the end; the
//       pipeline itself reads only the photos and their SKETCH.json.
#include "contour/demo/field_run.hpp"
#include "contour/freed_memory.hpp"
#include "contour/demo/sketch_photos.hpp"
#include "contour/demo/truth_error.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/synth/bodies.hpp"

#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

namespace {

using namespace contour;

int usage()
{
    std::fputs(
        "usage: contour_demo photos --out DIR [--body NAME] [--drifts N] [--seed S]\n"
        "       contour_demo run --photos DIR --out DIR [--truth NAME] [--pins N]\n",
        stderr);
    return 2;
}

std::unique_ptr<synth::Body> body_named(std::string_view name)
{
    for (auto& b : synth::standard_bodies())
        if (name == b->name()) return std::move(b);
    return nullptr;
}

bool parse_int(const char* text, int64_t& value)
{
    const char* end = text + std::strlen(text);
    const auto [ptr, ec] = std::from_chars(text, end, value);
    return ec == std::errc() && ptr == end && value >= 0;
}

int fail(const Status& status)
{
    std::fprintf(stderr, "contour_demo: %s\n", status.to_string().c_str());
    return 1;
}

int photos(int argc, char** argv)
{
    std::string out, body_name = "folded_vein";
    demo::SketchPhotoOptions options;
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string_view name = argv[i];
        int64_t value = 0;
        if (name == "--out")
            out = argv[i + 1];
        else if (name == "--body")
            body_name = argv[i + 1];
        else if (name == "--drifts" && parse_int(argv[i + 1], value))
            options.max_drifts = static_cast<int32_t>(value);
        else if (name == "--seed" && parse_int(argv[i + 1], value))
            options.seed = static_cast<uint64_t>(value);
        else
            return usage();
    }
    if (out.empty() || argc % 2 != 0) return usage();
    const std::unique_ptr<synth::Body> body = body_named(body_name);
    if (!body) return std::fprintf(stderr, "contour_demo: unknown body '%s'\n", body_name.c_str()), 2;
    const auto start = std::chrono::steady_clock::now();
    const Result<demo::SketchPhotoSet> set = demo::write_sketch_photos(*body, out, options);
    if (!set.ok()) return fail(set.status());
    std::printf("photographed %d sketches (%d contact arcs) of %zu drifts through the %s in %.1f s: %s\n",
                set->sketches, set->contact_arcs, set->stations.size(), body_name.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), out.c_str());
    return 0;
}

void print_summary(const demo::FieldRunResult& r, const MeshReport& mesh)
{
    const demo::StageTimes& t = r.seconds;
    std::printf(
        "sketches          %d photos: %d traced lines; set aside: %d drift outline, %d stubs, %d isolated; "
        "%d text regions\n",
        r.sketches, r.traced_lines, r.outline_lines, r.stub_lines, r.isolated_lines, r.text_regions);
    std::printf("contacts          %zu polylines, %lld vertices (P.csv)\n", r.contacts.size(),
                static_cast<long long>(r.contact_vertices));
    std::printf("normals           %d intersection nodes, %d pieces, %d graph components\n", r.normal_stats.nodes,
                r.normal_stats.pieces, r.normal_stats.components);
    std::printf("pins              %zu suggested pins answered, %d of them reversed the estimate (PINS.csv)\n",
                r.pins.size(), r.pins_flipped);
    std::printf("mesh              %lld vertices, %lld triangles, %s, %.0f m^3, cell %.2f m\n",
                static_cast<long long>(mesh.vertices), static_cast<long long>(mesh.triangles),
                mesh.watertight() ? "watertight" : "NOT watertight", mesh.signed_volume, r.cell_size);
    std::printf(
        "time (s)          vectorize %.2f  georef %.3f  pins %.3f  normals %.3f  solve %.2f  mesh %.2f  "
        "remesh %.2f  write %.2f  render %.2f\n",
        t.vectorize, t.georef, t.pins, t.normals, t.solve, t.mesh, t.remesh, t.write, t.render);
}

int run(int argc, char** argv)
{
    demo::FieldRunOptions options;
    std::string truth_name;
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string_view name = argv[i];
        int64_t value = 0;
        if (name == "--photos")
            options.photos_dir = argv[i + 1];
        else if (name == "--out")
            options.out_dir = argv[i + 1];
        else if (name == "--truth")
            truth_name = argv[i + 1];
        else if (name == "--pins" && parse_int(argv[i + 1], value))
            options.max_pins = static_cast<int32_t>(value);
        else
            return usage();
    }
    if (options.photos_dir.empty() || options.out_dir.empty() || argc % 2 != 0) return usage();
    std::unique_ptr<synth::Body> truth;
    if (!truth_name.empty()) {
        truth = body_named(truth_name);
        if (!truth) return std::fprintf(stderr, "contour_demo: unknown body '%s'\n", truth_name.c_str()), 2;
        // The geologist in the drift sees which side of the contact is ore.
        options.geologist = [&body = *truth](const Vec3& point, const Vec3& normal) {
            return body.value(point + 0.5 * normal) > body.value(point - 0.5 * normal);
        };
    }
    const Result<demo::FieldRunResult> result = demo::run_field_pipeline(options);
    if (!result.ok()) return fail(result.status());
    const Result<MeshReport> mesh = check_mesh(result->mesh);
    if (!mesh.ok()) return fail(mesh.status());
    print_summary(*result, *mesh);
    if (truth) {
        const Result<demo::TruthError> error =
            demo::error_against_truth(result->mesh, *truth, result->cell_size, result->contacts);
        if (!error.ok()) return fail(error.status());
        std::printf(
            "vs true surface   model to truth RMS %.2f m, max %.2f m; truth to model RMS %.2f m, max %.2f m\n"
            "                  (over the %.0f %% of the true surface within 10 m of a contact); body diagonal "
            "%.0f m\n",
            error->model_rms, error->model_max, error->truth_rms, error->truth_max, 100.0 * error->covered_share,
            error->body_diagonal);
    }
    std::printf("files            ");
    for (const std::string& f : result->files) std::printf(" %s", f.c_str());
    std::printf("\n");
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    contour::keep_freed_memory();  // reuse what each stage frees (contour/freed_memory.hpp)
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each summary line as soon as it is known
    if (argc < 2) return usage();
    const std::string_view command = argv[1];
    if (command == "photos") return photos(argc, argv);
    if (command == "run") return run(argc, argv);
    return usage();
}
