#include "contour/demo/field_run.hpp"

#include "contour/atomic_file.hpp"
#include "contour/demo/isolated_contacts.hpp"
#include "contour/demo/mesh_render.hpp"
#include "contour/demo/outline_filter.hpp"
#include "contour/demo/sketch_photos.hpp"
#include "contour/georef/sketch_json.hpp"
#include "contour/image_io.hpp"
#include "contour/io/normals_csv.hpp"
#include "contour/io/pins_csv.hpp"
#include "contour/io/polyline_csv.hpp"
#include "contour/mesh/mesh_file.hpp"
#include "contour/normals/normal_estimator.hpp"
#include "contour/vectorize/vectorize.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>

namespace contour::demo {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

Result<std::vector<std::string>> sketch_descriptions(const std::string& dir)
{
    std::error_code ec;
    std::vector<std::string> paths;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::filesystem::path& p = it->path();
        if (p.extension() == ".json" && p.filename().string().rfind("sketch_", 0) == 0) paths.push_back(p.string());
    }
    if (ec) return Status::error(Errc::io, "listing " + dir + ": " + ec.message());
    std::sort(paths.begin(), paths.end());
    return paths;
}

// One photo to mine-grid contacts.
Status read_sketch(const std::string& json_path, FieldRunResult& run)
{
    CT_ASSIGN_OR_RETURN(const georef::SketchDescription sketch, georef::read_sketch_json(json_path));
    const std::string photo = std::filesystem::path(json_path).replace_extension(".jpg").string();
    auto start = Clock::now();
    Result<Image> image = load_image(photo);
    if (!image.ok()) return image.status().with_context(photo);
    const std::string corners_path = std::filesystem::path(json_path).replace_extension(".corners.csv").string();
    CT_ASSIGN_OR_RETURN(const std::string corners_text, read_file(corners_path, 4096));
    CT_ASSIGN_OR_RETURN(const auto corners, parse_page_corners(corners_text, corners_path));
    // Cropped to the page: the table around it is dark and its edge would trace as a line.
    Result<VectorizeResult> traced = vectorize_image(image->view(), CropRegion::corners_of(corners));
    if (!traced.ok()) return traced.status().with_context("vectorizing " + photo);
    run.seconds.vectorize += since(start);
    run.traced_lines += static_cast<int32_t>(traced->polylines.size());
    run.text_regions += static_cast<int32_t>(traced->text_regions.size());

    start = Clock::now();
    Result<georef::GeorefResult> placed = georef::georeference(sketch, traced->polylines);
    if (!placed.ok()) return placed.status().with_context(json_path);
    FilteredLines kept = keep_contacts(placed->polylines, sketch, *placed);
    run.seconds.georef += since(start);
    run.outline_lines += kept.outline;
    run.stub_lines += kept.stubs;
    for (Polyline3& line : kept.contacts) run.contacts.push_back(std::move(line));
    ++run.sketches;
    return Status::success();
}

// Asks the geologist about the best suggestions in turn; each answer is a pin.
Status answer_suggestions(const FieldRunOptions& options, FieldRunResult& run)
{
    if (!options.geologist || options.max_pins <= 0) return Status::success();
    const auto start = Clock::now();
    CT_ASSIGN_OR_RETURN(NormalEstimator estimator, NormalEstimator::create(run.contacts, pipeline_normal_options(run.contacts, options.model)));
    std::map<int64_t, size_t> index_of;
    for (size_t k = 0; k < run.contacts.size(); ++k) index_of[run.contacts[k].id] = k;
    for (int32_t asked = 0; asked < options.max_pins; ++asked) {
        const std::vector<PinSuggestion>& suggestions = estimator.result().suggestions;
        const auto fresh = std::find_if(suggestions.begin(), suggestions.end(), [&](const PinSuggestion& s) {
            return std::none_of(run.pins.begin(), run.pins.end(), [&](const SegmentPin& p) {
                return p.polyline_id == s.polyline_id && p.segment == s.segment;
            });
        });
        if (fresh == suggestions.end()) break;
        const Polyline3& line = run.contacts[index_of.at(fresh->polyline_id)];
        const auto seg = static_cast<size_t>(fresh->segment);
        const Vec3 middle = 0.5 * (line.points[seg] + line.points[(seg + 1) % line.points.size()]);
        const bool agrees = options.geologist(middle, fresh->current_normal);
        const SegmentPin pin{fresh->polyline_id, fresh->segment,
                             agrees ? fresh->current_normal : -fresh->current_normal};
        CT_RETURN_IF_ERROR(estimator.pin(pin));
        run.pins.push_back(pin);
        if (!agrees) ++run.pins_flipped;
    }
    run.seconds.pins = since(start);
    return Status::success();
}

}  // namespace

Result<FieldRunResult> run_field_pipeline(const FieldRunOptions& options)
{
    CT_ASSIGN_OR_RETURN(const std::vector<std::string> sketches, sketch_descriptions(options.photos_dir));
    FieldRunResult run;
    for (const std::string& path : sketches) CT_RETURN_IF_ERROR(read_sketch(path, run));
    run.isolated_lines = remove_isolated_short_contacts(run.contacts);
    run.contact_vertices = 0;
    for (const Polyline3& line : run.contacts) run.contact_vertices += static_cast<int64_t>(line.points.size());
    if (run.contacts.empty())
        return Status::error(Errc::degenerate, "no contact lines in " + std::to_string(sketches.size()) + " sketches");
    CT_RETURN_IF_ERROR(answer_suggestions(options, run));

    CT_ASSIGN_OR_RETURN(ModelPipelineResult model, run_model_pipeline(run.contacts, run.pins, options.model));
    run.normal_stats = model.normals.stats;
    run.seconds.normals = model.seconds.normals;
    run.seconds.solve = model.seconds.solve;
    run.seconds.mesh = model.seconds.mesh;
    run.seconds.remesh = model.seconds.remesh;
    run.cell_size = model.cell_size;

    auto start = Clock::now();
    std::error_code ec;
    std::filesystem::create_directories(options.out_dir, ec);
    if (ec) return Status::error(Errc::io, "creating " + options.out_dir + ": " + ec.message());
    const auto out = [&](const char* name) { return (std::filesystem::path(options.out_dir) / name).string(); };
    CT_RETURN_IF_ERROR(io::write_polylines_csv(out("P.csv"), run.contacts));
    std::vector<io::PinRecord> pin_records;
    for (const SegmentPin& p : run.pins) pin_records.push_back({p.polyline_id, p.segment, p.normal, 0});
    CT_RETURN_IF_ERROR(io::write_pins_csv(out("PINS.csv"), pin_records));
    CT_RETURN_IF_ERROR(io::write_normals_csv(out("N.csv"), run.contacts, model.normals.vertex_normals));
    CT_RETURN_IF_ERROR(save_mesh(out("orebody.ply"), model.mesh));
    CT_RETURN_IF_ERROR(save_mesh(out("orebody.obj"), model.mesh));
    run.seconds.write = since(start);

    start = Clock::now();
    CT_ASSIGN_OR_RETURN(const Image picture, render_mesh(model.mesh));
    CT_RETURN_IF_ERROR(save_image(out("orebody.png"), picture.view()));
    run.seconds.render = since(start);
    for (const char* name : {"P.csv", "PINS.csv", "N.csv", "orebody.ply", "orebody.obj", "orebody.png"})
        run.files.push_back(out(name));
    run.mesh = std::move(model.mesh);
    return run;
}

}  // namespace contour::demo
