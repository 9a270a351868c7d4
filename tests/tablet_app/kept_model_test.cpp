// The app keeps one ct_model for the project's life: an update after a new
// sketch re-solves only part of the implicit function, its result is the one a
// fresh build gives, and the store records how each version was solved.
#include "contour/atomic_file.hpp"
#include "contour/mesh/mesh_distance.hpp"
#include "demo_sketches.hpp"
#include "script_runner.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using namespace contour::tablet;

namespace {

class HeadlessHooks : public ScriptHooks {
public:
    void frame() override {}
    contour::Status screenshot(const std::string&) override { return contour::Status::success(); }
    void orbit(double, double, double) override {}
};

// The demo session up to its last apply_georef, with an update before the fifth sketch
// (the right rib) and one after it: the second update is the one a new sketch brings.
std::string session_with_update_before_last_sketch(const std::string& demo)
{
    std::istringstream lines(demo);
    std::string out, line;
    int cameras = 0;
    while (std::getline(lines, line)) {
        if (line.rfind("screen Model", 0) == 0) break;
        if (line.rfind("camera ", 0) == 0 && ++cameras == 5) out += "update\n";
        out += line + "\n";
    }
    return out + "update\n";
}

struct Probe {
    std::vector<double> xyz;
    std::vector<double> values;
};

// The field at the mesh's centre and at six points half its radius out along the axes.
Probe probe(const Session& session)
{
    Probe p;
    const Scene& scene = session.scene();
    const double r = 0.5 * scene.radius;
    const double offsets[7][3] = {{0, 0, 0}, {r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
    for (const auto& o : offsets)
        for (int k = 0; k < 3; ++k) p.xyz.push_back(scene.origin[static_cast<size_t>(k)] + o[k]);
    p.values.assign(7, std::nan(""));
    const ct_model* model = session.worker().model();
    if (model == nullptr || ct_model_values(model, p.xyz.data(), 7, 0, p.values.data()) != CT_OK) p.values.clear();
    return p;
}

contour::Mesh mesh_of(const Scene& scene)
{
    contour::Mesh mesh;
    mesh.origin = Eigen::Vector3d(scene.origin[0], scene.origin[1], scene.origin[2]);
    for (size_t i = 0; i + 2 < scene.vertices.size(); i += 3)
        mesh.vertices.emplace_back(scene.vertices[i], scene.vertices[i + 1], scene.vertices[i + 2]);
    for (size_t i = 0; i + 2 < scene.triangles.size(); i += 3)
        mesh.triangles.push_back({scene.triangles[i], scene.triangles[i + 1], scene.triangles[i + 2]});
    return mesh;
}

}  // namespace

TEST(KeptModel, AnUpdateAfterANewSketchIsIncrementalAndEqualsAFreshBuild)
{
    const auto dir = contour::testing::scratch_dir("tablet_kept_model");
    ASSERT_TRUE(write_demo(dir.string()).ok());
    auto demo = contour::read_file((dir / "session.script").string());
    ASSERT_TRUE(demo.ok());
    auto commands = parse_script(session_with_update_before_last_sketch(*demo), "kept.script");
    ASSERT_TRUE(commands.ok()) << commands.status().to_string();
    const std::string project = (dir / "P.db").string();
    HeadlessHooks hooks;
    Probe kept;
    contour::Mesh kept_mesh;
    {
        auto session = Session::open(project);
        ASSERT_TRUE(session.ok()) << session.status().to_string();
        (*session)->worker().set_settings({2, 0});
        for (const ScriptCommand& command : *commands) {
            const contour::Status status = run_script_command(**session, command, hooks);
            ASSERT_TRUE(status.ok()) << status.to_string();
        }
        EXPECT_NE((*session)->message.find("re-solved"), std::string::npos) << (*session)->message;
        kept = probe(**session);
        kept_mesh = mesh_of((*session)->scene());
    }
    auto store = ProjectStore::open(project);
    ASSERT_TRUE(store.ok());
    auto versions = store->model_versions();
    ASSERT_TRUE(versions.ok());
    ASSERT_EQ(versions->size(), 2u);
    const ModelVersion& first = (*versions)[0];
    const ModelVersion& second = (*versions)[1];
    EXPECT_FALSE(first.incremental);
    EXPECT_EQ(first.polylines, 4);
    EXPECT_GT(first.cells, 0);
    EXPECT_EQ(first.cells_solved, first.cells);
    // The right rib's line re-solved part of the partition, not all of it.
    EXPECT_TRUE(second.incremental);
    EXPECT_EQ(second.polylines, 5);
    EXPECT_GT(second.cells_solved, 0);
    EXPECT_LT(second.cells_solved, second.cells);
    EXPECT_EQ(solved_text(second.incremental, second.cells_solved, second.cells),
              "re-solved " + std::to_string(second.cells_solved) + " of " + std::to_string(second.cells) + " cells");

    // The same project built afresh: a reopened app starts a new model.
    auto fresh = Session::open(project);
    ASSERT_TRUE(fresh.ok()) << fresh.status().to_string();
    (*fresh)->worker().set_settings({2, 0});
    ASSERT_TRUE(run_script_command(**fresh, ScriptCommand{"update", {}, {}, 1}, hooks).ok()) << (*fresh)->message;
    EXPECT_FALSE((*fresh)->worker().stats().incremental);
    // The same surface: the C ABI promises the field to 1e-6, so both full marching-cubes meshes
    // agree to about that, and each simplified one stays within the remeshing error of its own
    // (mesh.Simplify.*): at most twice that error apart. (The triangle counts may differ: whether a
    // simplification run is kept hinges on its measured error, which the last digits can tip.)
    ct_model_stats stats = CT_MODEL_STATS_INIT;
    ASSERT_EQ(ct_model_stats_get((*fresh)->worker().model(), &stats), CT_OK);
    const ct_model_options defaults = CT_MODEL_OPTIONS_INIT;
    const double remesh_error = defaults.simplify_error_fraction * stats.cell_size;
    const contour::Mesh fresh_mesh = mesh_of((*fresh)->scene());
    ASSERT_FALSE(kept_mesh.empty());
    ASSERT_FALSE(fresh_mesh.empty());
    auto apart = contour::hausdorff_distance(kept_mesh, fresh_mesh);
    ASSERT_TRUE(apart.ok()) << apart.status().to_string();
    std::printf("kept %zu and fresh %zu triangles, %.4f m apart at most (remeshing error %.4f m)\n",
                kept_mesh.triangles.size(), fresh_mesh.triangles.size(), apart->max, remesh_error);
    EXPECT_LE(apart->max, 2 * remesh_error) << kept_mesh.triangles.size() << " and " << fresh_mesh.triangles.size()
                                            << " triangles, remeshing error " << remesh_error << " m";
    // The probes at the kept model's points, read from the fresh one.
    ASSERT_EQ(kept.values.size(), 7u);
    std::vector<double> values(7);
    ASSERT_EQ(ct_model_values((*fresh)->worker().model(), kept.xyz.data(), 7, 0, values.data()), CT_OK);
    for (size_t i = 0; i < 7; ++i) EXPECT_NEAR(values[i], kept.values[i], 1e-6) << "probe " << i;
    // The centre is inside the body, the probes are not all on one side.
    EXPECT_LT(kept.values[0], 0);
}

TEST(KeptModel, ASketchThatCannotBePlacedLeavesNoHalfUpdatedModel)
{
    ModelWorker worker;
    worker.set_settings({1, 0});
    ModelInput input;
    input.sketches.push_back({7, "not a SKETCH.json", {1}, {{0, 0, 10, 0}}});
    ASSERT_TRUE(worker.start(input));
    worker.wait();
    EXPECT_EQ(worker.state(), ModelWorker::State::failed);
    EXPECT_NE(worker.error().find("georeferencing sketch 7"), std::string::npos) << worker.error();
    EXPECT_EQ(worker.finish(), nullptr);
    EXPECT_EQ(worker.state(), ModelWorker::State::idle);
    EXPECT_EQ(worker.model(), nullptr);  // dropped: the next update builds a new one
}
