// model_probe: writes what one build's RBF model is made of and what it
// answers, so that two builds (x86-64 and arm64: tools/arm64_compare.py,
// docs/ARM.md) can be compared number for number.
//
//   model_probe P.csv OUT_DIR [--solver automatic|dense|partition_of_unity]
//
// OUT_DIR/constraints.csv  every constraint: key, local position, value
// OUT_DIR/field.csv        f at the probe points: a 16^3 grid over the model's bounds, then every
//                          constraint's position in mine-grid coordinates
// OUT_DIR/model.txt        the model's statistics
// The normals and the model are made as `contour model` makes them (run_model_pipeline's defaults).
// Numbers are written with 17 significant digits: read back, they are the same doubles.
#include "contour/atomic_file.hpp"
#include "contour/io/polyline_csv.hpp"
#include "contour/model/rbf_model.hpp"
#include "contour/normals/normal_estimator.hpp"
#include "contour/pipeline/model_pipeline.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace contour;

constexpr int kGridPoints = 16;  // per axis

void append(std::string& text, const char* format, auto... values)
{
    char line[256];
    const int length = std::snprintf(line, sizeof line, format, values...);
    text.append(line, static_cast<size_t>(length));
}

int fail(const std::string& message)
{
    std::fprintf(stderr, "model_probe: %s\n", message.c_str());
    return 1;
}

bool parse_solver(const char* name, RbfSolver& solver)
{
    if (std::strcmp(name, "automatic") == 0) solver = RbfSolver::automatic;
    else if (std::strcmp(name, "dense") == 0) solver = RbfSolver::dense;
    else if (std::strcmp(name, "partition_of_unity") == 0) solver = RbfSolver::partition_of_unity;
    else return false;
    return true;
}

const char* solver_name(RbfSolver solver)
{
    return solver == RbfSolver::dense ? "dense" : solver == RbfSolver::partition_of_unity ? "partition_of_unity"
                                                                                          : "automatic";
}

std::vector<Vec3> probe_points(const RbfModel& model)
{
    std::vector<Vec3> points;
    const Eigen::AlignedBox3d box = model.bounds();
    const Vec3 step = (box.max() - box.min()) / (kGridPoints - 1);
    for (int i = 0; i < kGridPoints; ++i)
        for (int j = 0; j < kGridPoints; ++j)
            for (int k = 0; k < kGridPoints; ++k) points.push_back(box.min() + step.cwiseProduct(Vec3(i, j, k)));
    for (const Constraint& c : model.constraints()) points.push_back(model.frame().to_world(c.position));
    return points;
}

}  // namespace

int main(int argc, char** argv)
{
    ModelPipelineOptions defaults;
    ModelOptions options = defaults.model;
    if (argc != 3 && !(argc == 5 && std::strcmp(argv[3], "--solver") == 0 && parse_solver(argv[4], options.solve.solver))) {
        std::fputs("usage: model_probe P.csv OUT_DIR [--solver automatic|dense|partition_of_unity]\n", stderr);
        return 2;
    }
    const std::string out = argv[2];
    Result<std::vector<Polyline3>> polylines = io::read_polylines_csv(argv[1]);
    if (!polylines.ok()) return fail(polylines.status().message());
    Result<NormalResult> normals = estimate_normals(*polylines, {}, defaults.normals);
    if (!normals.ok()) return fail(normals.status().message());
    Result<RbfModel> model = RbfModel::build(oriented_polylines(*polylines, *normals), options);
    if (!model.ok()) return fail(model.status().message());

    std::string constraints = "polyline_id,sample,kind,x,y,z,value\n";
    for (const Constraint& c : model->constraints())
        append(constraints, "%" PRId64 ",%u,%d,%.17g,%.17g,%.17g,%.17g\n", c.key.polyline_id, c.key.sample,
               static_cast<int>(c.key.kind), c.position.x(), c.position.y(), c.position.z(), c.value);

    const std::vector<Vec3> points = probe_points(*model);
    std::vector<double> values(points.size());
    model->values(points, values);
    std::string field = "x,y,z,f\n";
    for (size_t i = 0; i < points.size(); ++i)
        append(field, "%.17g,%.17g,%.17g,%.17g\n", points[i].x(), points[i].y(), points[i].z(), values[i]);

    const ModelStats& stats = model->stats();
    const ModelFrame& frame = model->frame();
    std::string summary;
    append(summary, "solver %s\nconstraints %zu\non_surface %zu\ncells %zu\nlargest_cell %zu\nrcond %.3g\n",
           solver_name(stats.solver), stats.constraints, stats.on_surface, stats.cells, stats.largest_cell, stats.rcond);
    append(summary, "offset %.17g\nspacing %.17g\nscale %.17g\ngrid_points %d\n", frame.offset, frame.spacing,
           frame.scale, kGridPoints * kGridPoints * kGridPoints);

    const std::pair<const char*, const std::string*> files[] = {
        {"constraints.csv", &constraints}, {"field.csv", &field}, {"model.txt", &summary}};
    for (const auto& [name, text] : files) {
        if (const Status written = write_file_atomically(out + "/" + name, *text); !written.ok())
            return fail(written.message());
    }
    return 0;
}
