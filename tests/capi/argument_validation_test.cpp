// Every entry point of contour.h, given bad arguments (NULL pointers, sizes,
// count x stride overflows, NaN and infinities), refuses with a published code
// and a message, and changes nothing. The list of entry points is read from
// the header, so a function added without a check here fails the test.
#include "contour.h"
#include "contour/atomic_file.hpp"

#include "../core/test_support.hpp"
#include "../normals/ellipsoid_sections.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr size_t kHuge = std::numeric_limits<size_t>::max() / 2;

// The ct_* functions contour.h declares.
std::set<std::string> declared_functions()
{
    auto header = contour::read_file(std::string(CONTOUR_SOURCE_DIR) + "/capi/include/contour.h");
    EXPECT_TRUE(header.ok()) << header.status().to_string();
    std::set<std::string> out;
    if (!header.ok()) return out;
    const std::regex declaration(R"(CT_API[^;(]*\b(ct_[a-z0-9_]+)\s*\()");
    for (auto it = std::sregex_iterator(header->begin(), header->end(), declaration); it != std::sregex_iterator();
         ++it)
        out.insert((*it)[1].str());
    return out;
}

class Checks {
public:
    // `status` of a call to `function` must be `expected`, with that code and a message as the last error.
    void refused(const std::string& function, int status, int expected, const std::string& what)
    {
        checked_.insert(function);
        EXPECT_EQ(status, expected) << function << ": " << what;
        EXPECT_EQ(ct_last_error_code(), status) << function << ": " << what;
        ASSERT_NE(ct_last_error(), nullptr);
        EXPECT_STRNE(ct_last_error(), "") << function << ": " << what;
    }
    // A function with nothing a caller can get wrong (or NULL-safe): called, it answers.
    void answers(const std::string& function) { checked_.insert(function); }
    const std::set<std::string>& checked() const { return checked_; }

private:
    std::set<std::string> checked_;
};

#define REFUSED(expected, function, ...) checks.refused(#function, function(__VA_ARGS__), expected, #__VA_ARGS__)

std::vector<double> packed(const contour::Polyline3& line)
{
    std::vector<double> xyz;
    for (const contour::Vec3& p : line.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    return xyz;
}

size_t polyline_count(const ct_model* model)
{
    size_t n = 0;
    EXPECT_EQ(ct_model_polyline_count(model, &n), CT_OK);
    return n;
}

struct ModelDeleter {
    void operator()(ct_model* m) const { ct_model_free(m); }
};
struct MeshDeleter {
    void operator()(ct_mesh* m) const { ct_mesh_free(m); }
};
struct SketchDeleter {
    void operator()(ct_sketch* s) const { ct_sketch_free(s); }
};

// A face 12.5 m from the station, drawn at 1 cm per pixel.
const char* const kFace = R"({"sketch_id": 13, "station": "L1000-XC03", "kind": "face",
  "drift": {"station_point": [520012.4, 6700031.8, 1000.0], "azimuth_deg": 30, "face_distance": 12.5},
  "scale": {"metres_per_pixel": 0.01, "reference": {"pixel": [500, 600], "sketch": [0, 0]}}})";

TEST(ArgumentValidation, EveryEntryPointRefusesBadArgumentsAndChangesNothing)
{
    Checks checks;

    // Library and error state: nothing to get wrong, never NULL.
    checks.answers("ct_version");
    EXPECT_NE(ct_version(), nullptr);
    checks.answers("ct_abi_version");
    EXPECT_EQ(ct_abi_version(), CT_ABI_VERSION);
    checks.answers("ct_last_error");
    checks.answers("ct_last_error_code");
    checks.answers("ct_status_name");
    for (int code : {1, 0, -5, -12, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()})
        EXPECT_NE(ct_status_name(code), nullptr) << code;

    // Options and creation.
    REFUSED(CT_EINVAL, ct_model_options_init, nullptr);
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    options.cell_fraction = 1.0 / 20.0;
    ct_model* raw_model = nullptr;
    REFUSED(CT_EINVAL, ct_model_create, &options, nullptr);
    for (double bad : {kNaN, kInf, -1.0}) {
        ct_model_options odd = options;
        odd.cell_size = bad;
        REFUSED(CT_EINVAL, ct_model_create, &odd, &raw_model);
        odd = options;
        odd.crossing_tolerance = bad;
        REFUSED(CT_EINVAL, ct_model_create, &odd, &raw_model);
        odd = options;
        odd.cell_fraction = bad;
        REFUSED(CT_EINVAL, ct_model_create, &odd, &raw_model);
        EXPECT_EQ(raw_model, nullptr);
    }
    ct_model_options no_size = options;
    no_size.struct_size = 0;
    REFUSED(CT_EINVAL, ct_model_create, &no_size, &raw_model);
    ASSERT_EQ(ct_model_create(&options, &raw_model), CT_OK) << ct_last_error();
    std::unique_ptr<ct_model, ModelDeleter> owner(raw_model);
    ct_model* model = owner.get();
    checks.answers("ct_model_free");
    ct_model_free(nullptr);

    // Polylines: the model holds the lens sections, and no refused call adds to them.
    const contour::testing::Ellipsoid lens{contour::Vec3(520000.0, 6700000.0, 1000.0), contour::Vec3(40.0, 20.0, 12.0)};
    const auto sections =
        contour::testing::ellipsoid_sections(lens, {-20.0, 0.0, 20.0}, {-8.0, 8.0}, {-5.0, 0.0, 5.0}, 32);
    for (const contour::Polyline3& line : sections)
        ASSERT_EQ(ct_model_add_polyline(model, line.id, packed(line).data(), line.points.size(), 0, 1), CT_OK)
            << ct_last_error();
    const size_t lines = polyline_count(model);
    const std::vector<double> good = packed(sections[0]);
    std::vector<double> bad = good;
    REFUSED(CT_EINVAL, ct_model_add_polyline, nullptr, 900, good.data(), 3, 0, 0);
    REFUSED(CT_EINVAL, ct_model_add_polyline, model, 900, nullptr, 3, 0, 0);
    REFUSED(CT_EINVAL, ct_model_add_polyline, model, 900, good.data(), 1, 0, 0);
    REFUSED(CT_EINVAL, ct_model_add_polyline, model, 900, good.data(), 3, 2, 0);
    REFUSED(CT_ENOMEM, ct_model_add_polyline, model, 900, good.data(), kHuge, 3, 0);
    REFUSED(CT_ENOMEM, ct_model_add_polyline, model, 900, good.data(), 4, kHuge, 0);
    for (double value : {kNaN, kInf, -kInf}) {
        bad[4] = value;
        REFUSED(CT_EINVAL, ct_model_add_polyline, model, 900, bad.data(), 3, 0, 0);
    }
    REFUSED(CT_EINVAL, ct_model_add_polyline, model, sections[0].id, good.data(), 3, 0, 0);  // the id is taken
    EXPECT_EQ(polyline_count(model), lines);
    REFUSED(CT_EINVAL, ct_model_remove_polyline, nullptr, sections[0].id);
    REFUSED(CT_ENOTFOUND, ct_model_remove_polyline, model, 900);
    size_t count = 0;
    REFUSED(CT_EINVAL, ct_model_polyline_count, nullptr, &count);
    REFUSED(CT_EINVAL, ct_model_polyline_count, model, nullptr);
    std::vector<double> xyz(good.size());
    const size_t vertices = sections[0].points.size();
    REFUSED(CT_EINVAL, ct_model_polyline, nullptr, 0, nullptr, nullptr, xyz.data(), vertices, &count);
    REFUSED(CT_EINVAL, ct_model_polyline, model, lines, nullptr, nullptr, xyz.data(), vertices, &count);
    REFUSED(CT_EINVAL, ct_model_polyline, model, 0, nullptr, nullptr, xyz.data(), vertices, nullptr);
    REFUSED(CT_EINVAL, ct_model_polyline, model, 0, nullptr, nullptr, nullptr, vertices, &count);
    REFUSED(CT_EINVAL, ct_model_polyline, model, 0, nullptr, nullptr, xyz.data(), vertices - 1, &count);
    EXPECT_EQ(count, vertices);  // the count needed, also when refused
    const std::string missing = (contour::testing::scratch_dir("capi_arguments") / "missing.csv").string();
    REFUSED(CT_EINVAL, ct_model_add_polylines_csv, nullptr, missing.c_str());
    REFUSED(CT_EINVAL, ct_model_add_polylines_csv, model, nullptr);
    REFUSED(CT_EIO, ct_model_add_polylines_csv, model, missing.c_str());

    // Pins.
    const int64_t id = sections[0].id;
    REFUSED(CT_EINVAL, ct_model_pin, nullptr, id, 0, 0.0, 0.0, 1.0);
    for (double value : {kNaN, kInf}) REFUSED(CT_EINVAL, ct_model_pin, model, id, 0, 0.0, value, 1.0);
    REFUSED(CT_EINVAL, ct_model_pin, model, id, 0, 0.0, 0.0, 0.0);
    REFUSED(CT_EINVAL, ct_model_pin, model, id, -1, 0.0, 0.0, 1.0);
    REFUSED(CT_EINVAL, ct_model_pin, model, id, std::numeric_limits<int32_t>::max(), 0.0, 0.0, 1.0);
    REFUSED(CT_ENOTFOUND, ct_model_pin, model, 900, 0, 0.0, 0.0, 1.0);
    REFUSED(CT_EINVAL, ct_model_unpin, nullptr, id, 0);
    REFUSED(CT_ENOTFOUND, ct_model_unpin, model, id, 0);
    REFUSED(CT_EINVAL, ct_model_add_pins_csv, nullptr, missing.c_str());
    REFUSED(CT_EINVAL, ct_model_add_pins_csv, model, nullptr);
    REFUSED(CT_EIO, ct_model_add_pins_csv, model, missing.c_str());

    // Queries before any update are refused; then one update.
    ct_model_stats stats = CT_MODEL_STATS_INIT;
    REFUSED(CT_EINVAL, ct_model_stats_get, model, &stats);
    ct_mesh* raw_mesh = nullptr;
    REFUSED(CT_EINVAL, ct_model_mesh, model, &raw_mesh);
    double value = 0.0;
    REFUSED(CT_EINVAL, ct_model_values, model, good.data(), 1, 0, &value);
    REFUSED(CT_EINVAL, ct_model_update, nullptr, nullptr, nullptr);
    ASSERT_EQ(ct_model_update(model, nullptr, nullptr), CT_OK) << ct_last_error();

    REFUSED(CT_EINVAL, ct_model_stats_get, nullptr, &stats);
    REFUSED(CT_EINVAL, ct_model_stats_get, model, nullptr);
    ct_model_stats unsized = CT_MODEL_STATS_INIT;
    unsized.struct_size = 0;
    REFUSED(CT_EINVAL, ct_model_stats_get, model, &unsized);
    std::vector<double> normals(3 * vertices);
    REFUSED(CT_EINVAL, ct_model_vertex_normals, nullptr, id, normals.data(), vertices, &count);
    REFUSED(CT_EINVAL, ct_model_vertex_normals, model, id, normals.data(), vertices, nullptr);
    REFUSED(CT_EINVAL, ct_model_vertex_normals, model, id, nullptr, vertices, &count);
    REFUSED(CT_EINVAL, ct_model_vertex_normals, model, id, normals.data(), vertices - 1, &count);
    REFUSED(CT_ENOTFOUND, ct_model_vertex_normals, model, 900, normals.data(), vertices, &count);
    REFUSED(CT_EINVAL, ct_model_write_normals_csv, nullptr, missing.c_str());
    REFUSED(CT_EINVAL, ct_model_write_normals_csv, model, nullptr);
    REFUSED(CT_EIO, ct_model_write_normals_csv, model, "/nonexistent-dir/N.csv");
    size_t nodes = 0;
    ASSERT_EQ(ct_model_nodes(model, nullptr, 0, &nodes), CT_OK);
    ASSERT_GT(nodes, 0u);
    std::vector<ct_node> node_buffer(nodes);
    REFUSED(CT_EINVAL, ct_model_nodes, nullptr, node_buffer.data(), nodes, &count);
    REFUSED(CT_EINVAL, ct_model_nodes, model, node_buffer.data(), nodes, nullptr);
    REFUSED(CT_EINVAL, ct_model_nodes, model, nullptr, nodes, &count);
    REFUSED(CT_EINVAL, ct_model_nodes, model, node_buffer.data(), nodes - 1, &count);
    EXPECT_EQ(count, nodes);
    ct_pin_suggestion suggestion{};
    REFUSED(CT_EINVAL, ct_model_suggested_pins, nullptr, &suggestion, 1, &count);
    REFUSED(CT_EINVAL, ct_model_suggested_pins, model, &suggestion, 1, nullptr);
    REFUSED(CT_EINVAL, ct_model_suggested_pins, model, nullptr, 1, &count);
    REFUSED(CT_EINVAL, ct_model_mesh, nullptr, &raw_mesh);
    REFUSED(CT_EINVAL, ct_model_mesh, model, nullptr);
    std::vector<double> values(4);
    REFUSED(CT_EINVAL, ct_model_values, nullptr, good.data(), 1, 0, values.data());
    REFUSED(CT_EINVAL, ct_model_values, model, nullptr, 1, 0, values.data());
    REFUSED(CT_EINVAL, ct_model_values, model, good.data(), 1, 0, nullptr);
    REFUSED(CT_EINVAL, ct_model_values, model, good.data(), 1, 2, values.data());
    REFUSED(CT_EINVAL, ct_model_values, model, good.data(), 4, kHuge, values.data());
    for (double v : {kNaN, kInf}) {
        bad = good;
        bad[5] = v;
        REFUSED(CT_EINVAL, ct_model_values, model, bad.data(), 3, 0, values.data());
    }

    // Meshes.
    ASSERT_EQ(ct_model_mesh(model, &raw_mesh), CT_OK) << ct_last_error();
    std::unique_ptr<ct_mesh, MeshDeleter> mesh(raw_mesh);
    checks.answers("ct_mesh_free");
    ct_mesh_free(nullptr);
    size_t mesh_vertices = 0;
    size_t mesh_triangles = 0;
    REFUSED(CT_EINVAL, ct_mesh_counts, nullptr, &mesh_vertices, &mesh_triangles);
    REFUSED(CT_EINVAL, ct_mesh_counts, mesh.get(), nullptr, &mesh_triangles);
    REFUSED(CT_EINVAL, ct_mesh_counts, mesh.get(), &mesh_vertices, nullptr);
    ASSERT_EQ(ct_mesh_counts(mesh.get(), &mesh_vertices, &mesh_triangles), CT_OK);
    ASSERT_GT(mesh_triangles, 0u);
    std::vector<double> mesh_xyz(3 * mesh_vertices);
    std::vector<uint32_t> indices(3 * mesh_triangles);
    REFUSED(CT_EINVAL, ct_mesh_vertices, nullptr, mesh_xyz.data(), mesh_vertices);
    REFUSED(CT_EINVAL, ct_mesh_vertices, mesh.get(), nullptr, mesh_vertices);
    REFUSED(CT_EINVAL, ct_mesh_vertices, mesh.get(), mesh_xyz.data(), mesh_vertices - 1);
    REFUSED(CT_EINVAL, ct_mesh_triangles, nullptr, indices.data(), mesh_triangles);
    REFUSED(CT_EINVAL, ct_mesh_triangles, mesh.get(), nullptr, mesh_triangles);
    REFUSED(CT_EINVAL, ct_mesh_triangles, mesh.get(), indices.data(), mesh_triangles - 1);
    const std::string ply = (contour::testing::scratch_dir("capi_arguments_mesh") / "lens.ply").string();
    REFUSED(CT_EINVAL, ct_mesh_save, nullptr, ply.c_str());
    REFUSED(CT_EINVAL, ct_mesh_save, mesh.get(), nullptr);
    REFUSED(CT_EINVAL, ct_mesh_save, mesh.get(), (ply + ".xyz").c_str());
    ct_mesh* loaded = nullptr;
    REFUSED(CT_EINVAL, ct_mesh_load, nullptr, &loaded);
    REFUSED(CT_EINVAL, ct_mesh_load, ply.c_str(), nullptr);
    REFUSED(CT_EIO, ct_mesh_load, ply.c_str(), &loaded);  // never written
    EXPECT_EQ(loaded, nullptr);

    // Vectorizing: a 64 x 48 gray page.
    std::vector<uint8_t> page(64 * 48, 255);
    ct_sketch* raw_sketch = nullptr;
    REFUSED(CT_EINVAL, ct_vectorize_options_init, nullptr);
    REFUSED(CT_EINVAL, ct_vectorize, nullptr, 64, 48, 64, CT_PIXELS_GRAY8, nullptr, &raw_sketch);
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 64, 48, 64, CT_PIXELS_GRAY8, nullptr, nullptr);
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 0, 48, 64, CT_PIXELS_GRAY8, nullptr, &raw_sketch);
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 64, -48, 64, CT_PIXELS_GRAY8, nullptr, &raw_sketch);
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 64, 48, 63, CT_PIXELS_GRAY8, nullptr, &raw_sketch);
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 64, 48, 64, CT_PIXELS_BGR8, nullptr, &raw_sketch);  // rows too short
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 64, 48, 64, 99, nullptr, &raw_sketch);
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 64, 48, kHuge, CT_PIXELS_GRAY8, nullptr, &raw_sketch);
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 64, 48, std::numeric_limits<size_t>::max(), CT_PIXELS_GRAY8, nullptr,
            &raw_sketch);
    ct_vectorize_options vectorize_options = CT_VECTORIZE_OPTIONS_INIT;
    vectorize_options.struct_size = 0;
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 64, 48, 64, CT_PIXELS_GRAY8, &vectorize_options, &raw_sketch);
    ASSERT_EQ(ct_vectorize_options_init(&vectorize_options), CT_OK);
    vectorize_options.crop = CT_CROP_CORNERS;
    const double corners[8] = {0, 0, 63, 0, 63, 47, 0, 47};
    std::copy(corners, corners + 8, vectorize_options.corners);
    vectorize_options.corners[5] = kNaN;
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 64, 48, 64, CT_PIXELS_GRAY8, &vectorize_options, &raw_sketch);
    vectorize_options.crop = 7;
    REFUSED(CT_EINVAL, ct_vectorize, page.data(), 64, 48, 64, CT_PIXELS_GRAY8, &vectorize_options, &raw_sketch);
    EXPECT_EQ(raw_sketch, nullptr);
    REFUSED(CT_EINVAL, ct_vectorize_file, nullptr, nullptr, &raw_sketch);
    REFUSED(CT_EINVAL, ct_vectorize_file, ply.c_str(), nullptr, nullptr);
    REFUSED(CT_EIO, ct_vectorize_file, (ply + ".png").c_str(), nullptr, &raw_sketch);

    // Hand-made sketches and their georeferencing.
    REFUSED(CT_EINVAL, ct_sketch_create, nullptr);
    ASSERT_EQ(ct_sketch_create(&raw_sketch), CT_OK);
    std::unique_ptr<ct_sketch, SketchDeleter> sketch(raw_sketch);
    checks.answers("ct_sketch_free");
    ct_sketch_free(nullptr);
    const double xy[] = {300, 500, 500, 400, 700, 350};
    double odd_xy[] = {300, 500, 500, 400, 700, 350};
    REFUSED(CT_EINVAL, ct_sketch_add_line, nullptr, 1, xy, 3, 0);
    REFUSED(CT_EINVAL, ct_sketch_add_line, sketch.get(), 1, nullptr, 3, 0);
    REFUSED(CT_EINVAL, ct_sketch_add_line, sketch.get(), 1, xy, 1, 0);
    REFUSED(CT_EINVAL, ct_sketch_add_line, sketch.get(), 1, xy, 3, 1);
    REFUSED(CT_ENOMEM, ct_sketch_add_line, sketch.get(), 1, xy, kHuge, 2);
    REFUSED(CT_ENOMEM, ct_sketch_add_line, sketch.get(), 1, xy, 3, kHuge);
    for (double v : {kNaN, kInf}) {
        odd_xy[3] = v;
        REFUSED(CT_EINVAL, ct_sketch_add_line, sketch.get(), 1, odd_xy, 3, 0);
    }
    REFUSED(CT_EINVAL, ct_sketch_line_count, nullptr, &count);
    REFUSED(CT_EINVAL, ct_sketch_line_count, sketch.get(), nullptr);
    ASSERT_EQ(ct_sketch_line_count(sketch.get(), &count), CT_OK);
    EXPECT_EQ(count, 0u);  // nothing refused was added
    ASSERT_EQ(ct_sketch_add_line(sketch.get(), 1, xy, 3, 0), CT_OK) << ct_last_error();
    REFUSED(CT_EINVAL, ct_sketch_add_line, sketch.get(), 1, xy, 3, 0);  // the id is taken
    int64_t line_id = 0;
    double line_xy[6];
    REFUSED(CT_EINVAL, ct_sketch_line, nullptr, 0, &line_id, line_xy, 3, &count);
    REFUSED(CT_EINVAL, ct_sketch_line, sketch.get(), 1, &line_id, line_xy, 3, &count);
    REFUSED(CT_EINVAL, ct_sketch_line, sketch.get(), 0, &line_id, line_xy, 3, nullptr);
    REFUSED(CT_EINVAL, ct_sketch_line, sketch.get(), 0, &line_id, nullptr, 3, &count);
    REFUSED(CT_EINVAL, ct_sketch_line, sketch.get(), 0, &line_id, line_xy, 2, &count);
    EXPECT_EQ(count, 3u);
    double box[8];
    REFUSED(CT_EINVAL, ct_sketch_text_regions, nullptr, box, 1, &count);
    REFUSED(CT_EINVAL, ct_sketch_text_regions, sketch.get(), box, 1, nullptr);
    REFUSED(CT_EINVAL, ct_sketch_text_regions, sketch.get(), nullptr, 1, &count);

    ct_georef_report report = CT_GEOREF_REPORT_INIT;
    REFUSED(CT_EINVAL, ct_model_add_sketch, nullptr, sketch.get(), kFace, &report);
    REFUSED(CT_EINVAL, ct_model_add_sketch, model, nullptr, kFace, &report);
    REFUSED(CT_EINVAL, ct_model_add_sketch, model, sketch.get(), nullptr, &report);
    REFUSED(CT_EPARSE, ct_model_add_sketch, model, sketch.get(), "{\"sketch_id\": NaN}", &report);
    ct_georef_report unsized_report = CT_GEOREF_REPORT_INIT;
    for (uint32_t size : {0u, 4u, static_cast<uint32_t>(sizeof(ct_georef_report) - 1)}) {
        unsized_report.struct_size = size;  // too small for the report: refused before the sketch is added
        REFUSED(CT_EINVAL, ct_model_add_sketch, model, sketch.get(), kFace, &unsized_report);
    }
    EXPECT_EQ(polyline_count(model), lines);
    ct_georef_residual residual{};
    REFUSED(CT_EINVAL, ct_georef_residuals, nullptr, &residual, 1, &count);
    REFUSED(CT_EINVAL, ct_georef_residuals, kFace, &residual, 1, nullptr);
    REFUSED(CT_EPARSE, ct_georef_residuals, "[1e999]", &residual, 1, &count);

    // Every function of the header was checked above.
    const std::set<std::string> declared = declared_functions();
    EXPECT_GE(declared.size(), 41u);
    for (const std::string& function : declared)
        EXPECT_TRUE(checks.checked().count(function) == 1) << function << " has no argument checks here";
    for (const std::string& function : checks.checked())
        EXPECT_TRUE(declared.count(function) == 1) << function << " is not declared in contour.h";
}

TEST(ArgumentValidation, InitFunctionsGiveTheInitMacrosDefaults)
{
    // Filled with garbage first: _init() sets every field, as the macro does.
    ct_model_options macro = CT_MODEL_OPTIONS_INIT;
    ct_model_options filled;
    std::memset(&filled, 0x5a, sizeof filled);
    ASSERT_EQ(ct_model_options_init(&filled), CT_OK);
    EXPECT_EQ(filled.struct_size, sizeof(ct_model_options));
    EXPECT_EQ(filled.struct_size, macro.struct_size);
    EXPECT_EQ(filled.normal_method, macro.normal_method);
    EXPECT_EQ(filled.surface, macro.surface);
    EXPECT_EQ(filled.crossing_tolerance, macro.crossing_tolerance);
    EXPECT_EQ(filled.cell_size, macro.cell_size);
    EXPECT_EQ(filled.cell_fraction, macro.cell_fraction);
    EXPECT_EQ(filled.simplify_error_fraction, macro.simplify_error_fraction);
    EXPECT_EQ(filled.threads, macro.threads);

    ct_vectorize_options vectorize_macro = CT_VECTORIZE_OPTIONS_INIT;
    ct_vectorize_options vectorize_filled;
    std::memset(&vectorize_filled, 0x5a, sizeof vectorize_filled);
    ASSERT_EQ(ct_vectorize_options_init(&vectorize_filled), CT_OK);
    EXPECT_EQ(vectorize_filled.struct_size, sizeof(ct_vectorize_options));
    EXPECT_EQ(vectorize_filled.crop, vectorize_macro.crop);
    EXPECT_EQ(vectorize_filled.crop_x, vectorize_macro.crop_x);
    EXPECT_EQ(vectorize_filled.crop_y, vectorize_macro.crop_y);
    EXPECT_EQ(vectorize_filled.crop_width, vectorize_macro.crop_width);
    EXPECT_EQ(vectorize_filled.crop_height, vectorize_macro.crop_height);
    for (int k = 0; k < 8; ++k) EXPECT_EQ(vectorize_filled.corners[k], vectorize_macro.corners[k]) << k;

    // The output structs' macros carry their size too.
    const ct_model_stats stats = CT_MODEL_STATS_INIT;
    EXPECT_EQ(stats.struct_size, sizeof(ct_model_stats));
    const ct_georef_report report = CT_GEOREF_REPORT_INIT;
    EXPECT_EQ(report.struct_size, sizeof(ct_georef_report));
}

}  // namespace
