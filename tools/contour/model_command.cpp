// contour model --polylines P.csv --out MESH.ply [--normals-out N.csv] [--pins PINS.csv] [--cell SIZE]
//
// A public contract (issue 4): keep the options, formats and exit codes as documented in kHelp.
#include "model_command.hpp"

#include "command_line.hpp"

#include "contour/io/normals_csv.hpp"
#include "contour/io/pins_csv.hpp"
#include "contour/io/polyline_csv.hpp"
#include "contour/mesh/mesh_file.hpp"
#include "contour/pipeline/model_pipeline.hpp"

#include <cstdio>
#include <unistd.h>

namespace contour::cli {
namespace {

const char kHelp[] =
    "usage: contour model --polylines P.csv --out MESH.ply [--normals-out N.csv] [--pins PINS.csv] [--cell SIZE]\n"
    "\n"
    "Builds the orebody model from geological contact polylines: estimates outward normals\n"
    "(cross-contour PCA, honouring pins), interpolates them with an RBF (phi = r^3 plus a linear\n"
    "polynomial), extracts the zero surface by marching cubes and remeshes it.\n"
    "\n"
    "  --polylines P.csv    header 'polyline_id,x,y,z' (mine grid: Easting, Northing, RL, metres).\n"
    "                       Consecutive rows with the same id form one polyline, in order; a polyline\n"
    "                       whose last vertex equals its first is closed.\n"
    "  --out MESH           the surface, triangles oriented outward. The extension chooses the format:\n"
    "                       .ply (binary), .obj, .stl (binary), .dxf (3DFACE), .dtm (Surpac, with its .str).\n"
    "                       Float formats store coordinates relative to a recorded origin (docs/MESH_FORMATS.md).\n"
    "  --normals-out N.csv  header 'polyline_id,vertex,x,y,z,nx,ny,nz': every input vertex with its\n"
    "                       final unit normal, pointing out of the body.\n"
    "  --pins PINS.csv      header 'polyline_id,vertex,nx,ny,nz' (vertex: 0-based within its polyline):\n"
    "                       an a-priori normal for the segment that starts at that vertex. Pinned\n"
    "                       normals never flip.\n"
    "  --cell SIZE          marching-cubes cell in metres (default: 1/150 of the data's diagonal).\n"
    "\n"
    "Progress goes to standard error, a summary to standard output.\n"
    "Exit status: 0 success; 1 bad input or a failed step (one line on standard error naming the\n"
    "file, the line and the problem; no output file is left behind); 2 a usage error.\n";

int fail(const std::string& message)
{
    std::fprintf(stderr, "contour model: %s\n", message.c_str());
    return 1;
}

}  // namespace

int run_model_command(const std::vector<std::string>& args)
{
    const ParsedOptions options =
        parse_options(args, {"--polylines", "--out", "--normals-out", "--pins", "--cell"}, {"--polylines", "--out"});
    if (options.help) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (!options.error.empty()) {
        std::fprintf(stderr, "contour model: %s\n\n%s", options.error.c_str(), kHelp);
        return 2;
    }
    ModelPipelineOptions pipeline;
    if (options.has("--cell") && !parse_positive(options.get("--cell"), pipeline.cell_size)) {
        std::fprintf(stderr, "contour model: --cell must be a positive number of metres, not '%s'\n",
                     options.get("--cell").c_str());
        return 2;
    }
    const std::string out = options.get("--out");
    if (const auto format = mesh_format_from_path(out); !format.ok()) return fail(out + ": " + format.status().message());

    const std::string polylines_path = options.get("--polylines");
    Result<std::vector<Polyline3>> polylines = io::read_polylines_csv(polylines_path);
    if (!polylines.ok()) return fail(polylines.status().message());

    std::vector<SegmentPin> pins;
    if (options.has("--pins")) {
        const std::string pins_path = options.get("--pins");
        Result<std::vector<io::PinRecord>> records = io::read_pins_csv(pins_path);
        if (!records.ok()) return fail(records.status().message());
        const Status valid = io::validate_pins(*records, *polylines, pins_path);
        if (!valid.ok()) return fail(valid.message());
        for (const io::PinRecord& r : *records)
            pins.push_back({r.polyline_id, static_cast<int32_t>(r.vertex), r.normal});
    }

    pipeline.progress = [](const char* stage, double fraction) {
        if (fraction >= 1.0 || fraction == 0.0) std::fprintf(stderr, "  %-8s %3.0f%%\n", stage, 100.0 * fraction);
        return true;
    };
    Result<ModelPipelineResult> result = run_model_pipeline(*polylines, pins, pipeline);
    if (!result.ok()) return fail(polylines_path + ": " + result.status().message());

    const bool with_normals = options.has("--normals-out");
    if (with_normals) {
        const Status written = io::write_normals_csv(options.get("--normals-out"), *polylines, result->normals.vertex_normals);
        if (!written.ok()) return fail(written.message());
    }
    const Status saved = save_mesh(out, result->mesh);
    if (!saved.ok()) {
        // Nothing half done: the normals belong to a model that was not saved.
        if (with_normals) ::unlink(options.get("--normals-out").c_str());
        return fail(out + ": " + saved.message());
    }
    const NormalStats& n = result->normals.stats;
    std::printf("model: %d polylines, %d nodes, %d pieces, %d pinned segments; %zu constraints; "
                "%zu triangles (cell %.3g m)\n",
                n.polylines, n.nodes, n.pieces, n.pinned_segments, result->model.constraints,
                result->mesh.triangles.size(), result->cell_size);
    std::printf("time: normals %.3f s, solve %.3f s, mesh %.3f s, remesh %.3f s, total %.3f s\n",
                result->seconds.normals, result->seconds.solve, result->seconds.mesh, result->seconds.remesh,
                result->seconds.total());
    std::printf("wrote %s%s%s\n", out.c_str(), with_normals ? " and " : "",
                with_normals ? options.get("--normals-out").c_str() : "");
    return 0;
}

}  // namespace contour::cli
