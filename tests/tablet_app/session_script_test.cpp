// The demo session run headless through the script runner: every step is
// saved, the model is built from five georeferenced sketches, a cancelled
// update keeps the previous model, and reopening the project restores it.
#include "contour/atomic_file.hpp"
#include "demo_sketches.hpp"
#include "script_runner.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

using namespace contour::tablet;

namespace {

class HeadlessHooks : public ScriptHooks {
public:
    void frame() override
    {
        ++frames;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    contour::Status screenshot(const std::string& screen) override
    {
        screens.push_back(screen);
        return contour::Status::success();
    }
    void orbit(double, double, double) override {}
    int frames = 0;
    std::vector<std::string> screens;
};

}  // namespace

TEST(SessionScript, TheDemoSessionBuildsAModelAndReopensWhereItWas)
{
    const auto dir = contour::testing::scratch_dir("tablet_session");
    ASSERT_TRUE(write_demo(dir.string()).ok());
    auto text = contour::read_file((dir / "session.script").string());
    ASSERT_TRUE(text.ok());
    auto commands = parse_script(*text, "session.script");
    ASSERT_TRUE(commands.ok()) << commands.status().to_string();
    const std::string project = (dir / "P.db").string();
    HeadlessHooks hooks;
    {
        auto session = Session::open(project);
        ASSERT_TRUE(session.ok()) << session.status().to_string();
        for (const ScriptCommand& command : *commands) {
            const contour::Status status = run_script_command(**session, command, hooks);
            ASSERT_TRUE(status.ok()) << status.to_string();
        }
        EXPECT_GT((*session)->scene().triangles.size(), 100u);
        EXPECT_GT((*session)->georef_result()->redundancy, 0);  // four control points, more than a similarity needs
        EXPECT_LT((*session)->georef_result()->rms, 0.01);
    }
    EXPECT_EQ(hooks.screens, (std::vector<std::string>{"Capture", "Crop", "Vectorize", "Georeference", "Model",
                                                       "Normals", "Export"}));
    EXPECT_TRUE(std::filesystem::file_size(dir / "orebody.ply") > 1000u);

    auto store = ProjectStore::open(project);
    ASSERT_TRUE(store.ok());
    EXPECT_EQ(store->sketches()->size(), 5u);
    int outlines = 0;
    for (int64_t sketch = 1; sketch <= 5; ++sketch) {
        auto lines = store->lines(sketch);
        ASSERT_TRUE(lines.ok());
        EXPECT_GE(lines->size(), 2u) << "sketch " << sketch;
        for (const StoredLine& line : *lines) outlines += line.kind == LineKind::drift_outline;
        EXPECT_TRUE(store->georef_result(sketch)->has_value());
    }
    EXPECT_EQ(outlines, 5);
    EXPECT_EQ(store->pins()->size(), 1u);
    // The cancelled update saved nothing; the two finished ones did.
    auto versions = store->model_versions();
    ASSERT_EQ(versions->size(), 2u);
    EXPECT_EQ(*store->state("screen"), "Export");

    auto reopened = Session::open(project);
    ASSERT_TRUE(reopened.ok()) << reopened.status().to_string();
    EXPECT_EQ((*reopened)->screen(), "Export");
    EXPECT_EQ((*reopened)->sketch_id(), 5);
    EXPECT_EQ((*reopened)->scene().version, (*versions)[1].id);
    EXPECT_GT((*reopened)->scene().triangles.size(), 100u);
    ASSERT_TRUE((*reopened)->restore_version((*versions)[0].id).ok());
    EXPECT_EQ(*store->state("model_version"), std::to_string((*versions)[0].id));
}
