// The model half of the C ABI, called as a C program would (through
// contour.h only, linked against the shared library).
#include "contour.h"
#include "contour/atomic_file.hpp"

#include "../core/test_support.hpp"
#include "../normals/ellipsoid_sections.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using contour::testing::Ellipsoid;

const Ellipsoid kLens{contour::Vec3(520000.0, 6700000.0, 1000.0), contour::Vec3(40.0, 20.0, 12.0)};

std::vector<contour::Polyline3> lens_sections()
{
    return contour::testing::ellipsoid_sections(kLens, {-20.0, 0.0, 20.0}, {-8.0, 8.0}, {-5.0, 0.0, 5.0}, 64);
}

struct ModelDeleter {
    void operator()(ct_model* m) const { ct_model_free(m); }
};
using ModelPtr = std::unique_ptr<ct_model, ModelDeleter>;

// A coarse cell keeps the tests quick (also under the sanitizers); the
// defaults are what ct_model_create(NULL, ...) gives.
ModelPtr make_model()
{
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    options.cell_fraction = 1.0 / 50.0;
    ct_model* raw = nullptr;
    EXPECT_EQ(ct_model_create(&options, &raw), CT_OK) << ct_last_error();
    return ModelPtr(raw);
}

void add_all(ct_model* model, const std::vector<contour::Polyline3>& lines)
{
    for (const contour::Polyline3& line : lines) {
        std::vector<double> xyz;
        for (const contour::Vec3& p : line.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
        ASSERT_EQ(ct_model_add_polyline(model, line.id, xyz.data(), line.points.size(), 0, line.closed ? 1 : 0), CT_OK)
            << ct_last_error();
    }
}

struct Progress {
    int calls = 0;
    int cancel_after = -1;  // cancel on this call; -1 never
    double last_fraction = -1.0;
};

int on_progress(void* user, const char* stage, double fraction)
{
    auto* p = static_cast<Progress*>(user);
    EXPECT_NE(stage, nullptr);
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    p->last_fraction = fraction;
    return p->cancel_after == p->calls++ ? 0 : 1;
}

TEST(ModelApi, BuildsAnOutwardModelAtMineGridCoordinates)
{
    const auto lines = lens_sections();
    ct_model* raw = nullptr;
    ASSERT_EQ(ct_model_create(nullptr, &raw), CT_OK);  // the defaults
    ModelPtr model(raw);
    add_all(model.get(), lines);
    size_t count = 0;
    ASSERT_EQ(ct_model_polyline_count(model.get(), &count), CT_OK);
    EXPECT_EQ(count, lines.size());

    Progress progress;
    ASSERT_EQ(ct_model_update(model.get(), on_progress, &progress), CT_OK) << ct_last_error();
    EXPECT_GT(progress.calls, 0);

    ct_model_stats stats = CT_MODEL_STATS_INIT;
    ASSERT_EQ(ct_model_stats_get(model.get(), &stats), CT_OK) << ct_last_error();
    EXPECT_EQ(stats.polylines, static_cast<int32_t>(lines.size()));
    EXPECT_GT(stats.nodes, 20);
    EXPECT_GT(stats.constraints, 0);
    EXPECT_GT(stats.cell_size, 0.0);

    // Every vertex normal points out of the lens.
    std::vector<std::vector<contour::Vec3>> normals;
    for (const contour::Polyline3& line : lines) {
        size_t n = 0;
        ASSERT_EQ(ct_model_vertex_normals(model.get(), line.id, nullptr, 0, &n), CT_OK);
        ASSERT_EQ(n, line.points.size());
        std::vector<double> buffer(3 * n);
        ASSERT_EQ(ct_model_vertex_normals(model.get(), line.id, buffer.data(), n, &n), CT_OK);
        normals.emplace_back();
        for (size_t i = 0; i < n; ++i) normals.back().emplace_back(buffer[3 * i], buffer[3 * i + 1], buffer[3 * i + 2]);
    }
    EXPECT_GE(contour::testing::fraction_within(kLens, lines, normals, 15.0), 0.99);

    // The mesh keeps the mine grid: vertices lie near the lens, at full precision.
    ct_mesh* mesh = nullptr;
    ASSERT_EQ(ct_model_mesh(model.get(), &mesh), CT_OK) << ct_last_error();
    size_t vertices = 0;
    size_t triangles = 0;
    ASSERT_EQ(ct_mesh_counts(mesh, &vertices, &triangles), CT_OK);
    ASSERT_GT(triangles, 100u);
    std::vector<double> xyz(3 * vertices);
    std::vector<uint32_t> indices(3 * triangles);
    ASSERT_EQ(ct_mesh_vertices(mesh, xyz.data(), vertices), CT_OK);
    ASSERT_EQ(ct_mesh_triangles(mesh, indices.data(), triangles), CT_OK);
    for (size_t i = 0; i < vertices; ++i) {
        const contour::Vec3 p(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
        const contour::Vec3 q = (p - kLens.centre).cwiseQuotient(kLens.semi_axes);
        ASSERT_NEAR(q.norm(), 1.0, 0.2) << "vertex " << i;
    }
    for (uint32_t index : indices) ASSERT_LT(index, vertices);

    // Saved and loaded back, it is the same mesh.
    const std::string path = (contour::testing::scratch_dir("capi_model") / "lens.ply").string();
    ASSERT_EQ(ct_mesh_save(mesh, path.c_str()), CT_OK) << ct_last_error();
    ct_mesh* loaded = nullptr;
    ASSERT_EQ(ct_mesh_load(path.c_str(), &loaded), CT_OK) << ct_last_error();
    size_t loaded_vertices = 0;
    size_t loaded_triangles = 0;
    ASSERT_EQ(ct_mesh_counts(loaded, &loaded_vertices, &loaded_triangles), CT_OK);
    EXPECT_EQ(loaded_vertices, vertices);
    EXPECT_EQ(loaded_triangles, triangles);
    std::vector<double> loaded_xyz(3 * vertices);
    ASSERT_EQ(ct_mesh_vertices(loaded, loaded_xyz.data(), vertices), CT_OK);
    for (size_t i = 0; i < xyz.size(); ++i) ASSERT_NEAR(loaded_xyz[i], xyz[i], 0.01);
    ct_mesh_free(loaded);
    ct_mesh_free(mesh);
}

TEST(ModelApi, AFlippedPinTurnsTheModelInsideOutAndUnpinRestoresIt)
{
    const auto lines = lens_sections();
    ModelPtr model = make_model();
    add_all(model.get(), lines);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    double before[3] = {0, 0, 0};
    size_t n = 0;
    ASSERT_EQ(ct_model_vertex_normals(model.get(), lines[0].id, before, 1, &n), CT_EINVAL);  // too small
    EXPECT_EQ(n, lines[0].points.size());
    std::vector<double> first(3 * n);
    ASSERT_EQ(ct_model_vertex_normals(model.get(), lines[0].id, first.data(), n, &n), CT_OK);

    // Pin segment 0 of the first polyline inward: the user outranks the estimate.
    const contour::Vec3 out = kLens.outward_normal(lines[0].points[0]);
    ASSERT_EQ(ct_model_pin(model.get(), lines[0].id, 0, -out.x(), -out.y(), -out.z()), CT_OK) << ct_last_error();
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    ct_model_stats stats = CT_MODEL_STATS_INIT;
    ASSERT_EQ(ct_model_stats_get(model.get(), &stats), CT_OK);
    EXPECT_EQ(stats.pinned_segments, 1);
    std::vector<double> pinned(3 * n);
    ASSERT_EQ(ct_model_vertex_normals(model.get(), lines[0].id, pinned.data(), n, &n), CT_OK);
    EXPECT_LT(pinned[0] * out.x() + pinned[1] * out.y() + pinned[2] * out.z(), 0.0);

    ASSERT_EQ(ct_model_unpin(model.get(), lines[0].id, 0), CT_OK) << ct_last_error();
    EXPECT_EQ(ct_model_unpin(model.get(), lines[0].id, 0), CT_ENOTFOUND);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK);
    std::vector<double> again(3 * n);
    ASSERT_EQ(ct_model_vertex_normals(model.get(), lines[0].id, again.data(), n, &n), CT_OK);
    for (size_t i = 0; i < again.size(); ++i) EXPECT_NEAR(again[i], first[i], 1e-12);
}

TEST(ModelApi, CancellingKeepsThePreviousResult)
{
    const auto lines = lens_sections();
    ModelPtr model = make_model();
    add_all(model.get(), lines);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK);
    ct_model_stats first = CT_MODEL_STATS_INIT;
    ASSERT_EQ(ct_model_stats_get(model.get(), &first), CT_OK);

    ASSERT_EQ(ct_model_remove_polyline(model.get(), lines.back().id), CT_OK);
    Progress progress;
    progress.cancel_after = 1;
    EXPECT_EQ(ct_model_update(model.get(), on_progress, &progress), CT_ECANCELLED);
    EXPECT_EQ(ct_last_error_code(), CT_ECANCELLED);
    ct_model_stats after = CT_MODEL_STATS_INIT;
    ASSERT_EQ(ct_model_stats_get(model.get(), &after), CT_OK);
    EXPECT_EQ(after.polylines, first.polylines);  // still the model of all the polylines
    size_t n = 0;
    EXPECT_EQ(ct_model_vertex_normals(model.get(), lines.back().id, nullptr, 0, &n), CT_OK);
}

TEST(ModelApi, NodesAndSuggestionsAreReported)
{
    const auto lines = lens_sections();
    ModelPtr model = make_model();
    add_all(model.get(), lines);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK);
    size_t nodes = 0;
    ASSERT_EQ(ct_model_nodes(model.get(), nullptr, 0, &nodes), CT_OK);
    ASSERT_GT(nodes, 0u);
    std::vector<ct_node> list(nodes);
    ASSERT_EQ(ct_model_nodes(model.get(), list.data(), list.size(), &nodes), CT_OK);
    for (const ct_node& node : list) {
        EXPECT_GE(node.reliability, 0.0);
        EXPECT_LE(node.reliability, 1.0);
        EXPECT_NEAR(std::hypot(node.nx, node.ny, node.nz), 1.0, 1e-9);
        EXPECT_GE(node.degree, 2);
        EXPECT_NEAR(node.y, 6700000.0, 30.0);
    }
    size_t suggestions = 0;
    ASSERT_EQ(ct_model_suggested_pins(model.get(), nullptr, 0, &suggestions), CT_OK);
    std::vector<ct_pin_suggestion> pins(suggestions + 1);
    ASSERT_EQ(ct_model_suggested_pins(model.get(), pins.data(), pins.size(), &suggestions), CT_OK);
    for (size_t i = 0; i < suggestions; ++i) EXPECT_EQ(ct_model_pin(model.get(), pins[i].polyline_id, pins[i].segment,
                                                                     pins[i].nx, pins[i].ny, pins[i].nz),
                                                        CT_OK);
}

TEST(ModelApi, CsvFilesInAndOut)
{
    const std::string dir = contour::testing::scratch_dir("capi_csv").string();
    const std::string polylines = dir + "/P.csv";
    const std::string pins = dir + "/PINS.csv";
    const std::string normals = dir + "/N.csv";
    std::string text = "polyline_id,x,y,z\n";
    const auto lines = lens_sections();
    for (const contour::Polyline3& line : lines) {
        for (const contour::Vec3& p : line.points)
            text += std::to_string(line.id) + "," + std::to_string(p.x()) + "," + std::to_string(p.y()) + "," +
                    std::to_string(p.z()) + "\n";
        const contour::Vec3& p = line.points.front();  // closed: the first vertex again
        text += std::to_string(line.id) + "," + std::to_string(p.x()) + "," + std::to_string(p.y()) + "," +
                std::to_string(p.z()) + "\n";
    }
    ASSERT_TRUE(contour::write_file_atomically(polylines, text).ok());
    const contour::Vec3 out = kLens.outward_normal(lines[1].points[2]);
    ASSERT_TRUE(contour::write_file_atomically(pins, "polyline_id,vertex,nx,ny,nz\n" + std::to_string(lines[1].id) + ",2," +
                                                         std::to_string(out.x()) + "," + std::to_string(out.y()) + "," +
                                                         std::to_string(out.z()) + "\n")
                    .ok());
    ModelPtr model = make_model();
    ASSERT_EQ(ct_model_add_polylines_csv(model.get(), polylines.c_str()), CT_OK) << ct_last_error();
    EXPECT_EQ(ct_model_add_polylines_csv(model.get(), polylines.c_str()), CT_EINVAL);  // the same ids again
    ASSERT_EQ(ct_model_add_pins_csv(model.get(), pins.c_str()), CT_OK) << ct_last_error();
    EXPECT_EQ(ct_model_write_normals_csv(model.get(), normals.c_str()), CT_EINVAL);  // not updated yet
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    ASSERT_EQ(ct_model_write_normals_csv(model.get(), normals.c_str()), CT_OK) << ct_last_error();
    auto written = contour::read_file(normals);
    ASSERT_TRUE(written.ok());
    EXPECT_EQ(written->rfind("polyline_id,vertex,x,y,z,nx,ny,nz\n", 0), 0u);

    EXPECT_EQ(ct_model_add_polylines_csv(model.get(), (dir + "/missing.csv").c_str()), CT_EIO);
    EXPECT_NE(std::string(ct_last_error()).find("missing.csv"), std::string::npos);
}

TEST(ModelApi, BadArgumentsAreRefusedWithAMessage)
{
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    ct_model* raw = nullptr;
    EXPECT_EQ(ct_model_create(&options, nullptr), CT_EINVAL);
    options.struct_size = 4;
    EXPECT_EQ(ct_model_create(&options, &raw), CT_EINVAL);
    EXPECT_EQ(raw, nullptr);
    EXPECT_NE(std::string(ct_last_error()).find("struct_size"), std::string::npos);
    ASSERT_EQ(ct_model_options_init(&options), CT_OK);
    options.cell_size = std::nan("");
    EXPECT_EQ(ct_model_create(&options, &raw), CT_EINVAL);
    options.cell_size = 0.0;
    options.normal_method = 7;
    EXPECT_EQ(ct_model_create(&options, &raw), CT_EINVAL);
    EXPECT_EQ(ct_model_options_init(nullptr), CT_EINVAL);

    ModelPtr model = make_model();
    const double xyz[] = {0, 0, 0, 1, 0, 0, 1, 1, 0};
    const double nan_xyz[] = {0, 0, 0, std::nan(""), 0, 0};
    EXPECT_EQ(ct_model_add_polyline(nullptr, 1, xyz, 3, 0, 0), CT_EINVAL);
    EXPECT_EQ(ct_model_add_polyline(model.get(), 1, nullptr, 3, 0, 0), CT_EINVAL);
    EXPECT_EQ(ct_model_add_polyline(model.get(), 1, xyz, 1, 0, 0), CT_EINVAL);
    EXPECT_EQ(ct_model_add_polyline(model.get(), 1, xyz, 3, 2, 0), CT_EINVAL);
    EXPECT_EQ(ct_model_add_polyline(model.get(), 1, nan_xyz, 2, 0, 0), CT_EINVAL);
    EXPECT_NE(std::string(ct_last_error()).find("vertex 1"), std::string::npos);
    // count x stride would overflow: refused before reading or allocating.
    EXPECT_EQ(ct_model_add_polyline(model.get(), 1, xyz, std::numeric_limits<size_t>::max() / 2, 3, 0), CT_ENOMEM);
    ASSERT_EQ(ct_model_add_polyline(model.get(), 1, xyz, 3, 0, 0), CT_OK);
    EXPECT_EQ(ct_model_add_polyline(model.get(), 1, xyz, 3, 0, 0), CT_EINVAL);  // the id is taken

    EXPECT_EQ(ct_model_pin(model.get(), 2, 0, 0, 0, 1), CT_ENOTFOUND);
    EXPECT_EQ(ct_model_pin(model.get(), 1, 2, 0, 0, 1), CT_EINVAL);  // an open 3-vertex polyline has segments 0 and 1
    EXPECT_EQ(ct_model_pin(model.get(), 1, -1, 0, 0, 1), CT_EINVAL);
    EXPECT_EQ(ct_model_pin(model.get(), 1, 0, 0, 0, 0), CT_EINVAL);
    EXPECT_EQ(ct_model_pin(model.get(), 1, 0, std::nan(""), 0, 1), CT_EINVAL);
    EXPECT_EQ(ct_model_remove_polyline(model.get(), 99), CT_ENOTFOUND);

    ct_model_stats stats = CT_MODEL_STATS_INIT;
    EXPECT_EQ(ct_model_stats_get(model.get(), &stats), CT_EINVAL);  // never updated
    EXPECT_EQ(ct_model_stats_get(nullptr, &stats), CT_EINVAL);
    ct_mesh* mesh = nullptr;
    EXPECT_EQ(ct_model_mesh(model.get(), &mesh), CT_EINVAL);
    EXPECT_EQ(mesh, nullptr);
    EXPECT_EQ(ct_model_update(nullptr, nullptr, nullptr), CT_EINVAL);
    EXPECT_EQ(ct_mesh_load(nullptr, &mesh), CT_EINVAL);
    EXPECT_EQ(ct_mesh_counts(nullptr, nullptr, nullptr), CT_EINVAL);
    ct_mesh_free(nullptr);
    ct_model_free(nullptr);
    EXPECT_NE(ct_last_error(), nullptr);
}

// The mesh of `lines` built with `threads` threads: its vertices, then its triangle indices.
std::pair<std::vector<double>, std::vector<uint32_t>> mesh_with_threads(const std::vector<contour::Polyline3>& lines,
                                                                       int32_t threads)
{
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    options.cell_fraction = 1.0 / 50.0;
    options.threads = threads;
    ct_model* raw = nullptr;
    EXPECT_EQ(ct_model_create(&options, &raw), CT_OK) << ct_last_error();
    ModelPtr model(raw);
    add_all(model.get(), lines);
    EXPECT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    ct_mesh* mesh = nullptr;
    EXPECT_EQ(ct_model_mesh(model.get(), &mesh), CT_OK);
    size_t vertices = 0, triangles = 0;
    EXPECT_EQ(ct_mesh_counts(mesh, &vertices, &triangles), CT_OK);
    std::vector<double> xyz(3 * vertices);
    std::vector<uint32_t> indices(3 * triangles);
    EXPECT_EQ(ct_mesh_vertices(mesh, xyz.data(), xyz.size()), CT_OK);
    EXPECT_EQ(ct_mesh_triangles(mesh, indices.data(), indices.size()), CT_OK);
    ct_mesh_free(mesh);
    return {xyz, indices};
}

TEST(ModelApi, TheThreadCountChangesNothingInTheMesh)
{
    const auto lines = lens_sections();
    const auto one = mesh_with_threads(lines, 1);
    ASSERT_FALSE(one.second.empty());
    EXPECT_EQ(mesh_with_threads(lines, 3), one);
    EXPECT_EQ(mesh_with_threads(lines, 0), one);

    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    options.threads = -1;
    ct_model* raw = nullptr;
    EXPECT_EQ(ct_model_create(&options, &raw), CT_EINVAL);
    EXPECT_NE(std::string(ct_last_error()).find("threads"), std::string::npos);
}

TEST(ModelApi, AnOlderCallersSmallerStructIsAccepted)
{
    // A caller built against the first header knows nothing of `threads`: its struct ends before it.
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    options.struct_size = static_cast<uint32_t>(offsetof(ct_model_options, threads));
    options.threads = -7;  // beyond the caller's struct: never read
    ct_model* raw = nullptr;
    ASSERT_EQ(ct_model_create(&options, &raw), CT_OK) << ct_last_error();
    ct_model_free(raw);
}

TEST(ModelApi, ANewerCallersLargerStructIsAccepted)
{
    // A caller built against a later header passes a larger struct: the
    // fields this library knows are read, the rest ignored.
    struct Later {
        ct_model_options options;
        double field_from_the_future;
    } later{};
    ASSERT_EQ(ct_model_options_init(&later.options), CT_OK);
    later.options.struct_size = sizeof(Later);
    later.field_from_the_future = 42.0;
    ct_model* raw = nullptr;
    ASSERT_EQ(ct_model_create(&later.options, &raw), CT_OK) << ct_last_error();
    ct_model_free(raw);
}

}  // namespace
