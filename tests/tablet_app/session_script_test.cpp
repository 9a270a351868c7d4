// The demo session run headless through the script runner: every step is
// saved, the model is built from five georeferenced sketches, a cancelled
// update keeps the previous model, and reopening the project restores it.
#include "contour/atomic_file.hpp"
#include "demo_sketches.hpp"
#include "script_runner.hpp"
#include "worker_priority.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <span>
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
        // At the test's own priority: a niced update waits behind every test that ctest runs beside it
        // (and this session's own camera threads), which made this test minutes long under the sanitizers.
        (*session)->worker().set_settings({2, 0});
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
    // The timed update: the UI kept drawing while the worker ran.
    auto frames = contour::read_file((dir / "update_frames.json").string());
    ASSERT_TRUE(frames.ok()) << frames.status().to_string();
    int drawn = 0;
    ASSERT_EQ(std::sscanf(frames->c_str(), "{\"frames\": %d,", &drawn), 1) << *frames;
    EXPECT_GT(drawn, 1) << *frames;
    // As the worker's settings said (set below; the defaults are checked in WorkerPriority.*).
    int threads = 0, nice = 0;
    const size_t at = frames->find("\"update_threads\"");
    ASSERT_NE(at, std::string::npos) << *frames;
    ASSERT_EQ(std::sscanf(frames->c_str() + at, "\"update_threads\": %d, \"worker_nice\": %d", &threads, &nice), 2);
    EXPECT_EQ(threads, 2);
    EXPECT_EQ(nice, this_thread_nice());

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

    // The residuals come back with the sketch; the peg read 15 mm high (the third) fits worst.
    const auto worst = [](const std::vector<ct_georef_residual>& residuals) {
        size_t w = 0;
        for (size_t i = 0; i < residuals.size(); ++i)
            if (residuals[i].in_plane > residuals[w].in_plane) w = i;
        return w;
    };
    Session& session = **reopened;
    ASSERT_EQ(session.georef_residuals().size(), 4u);
    EXPECT_EQ(worst(session.georef_residuals()), 2u);
    EXPECT_GT(session.georef_residuals()[2].in_plane, 0.005);
    EXPECT_TRUE(session.georef_draft_applied());
    // Fixing peg 3 and mistyping peg 2 by 30 cm: the form is no longer what was placed, then the fit says so.
    session.points_draft()[2].rl -= 0.015;
    session.points_draft()[1].rl += 0.3;
    session.georef_edited(std::chrono::steady_clock::now());
    EXPECT_FALSE(session.georef_draft_applied());
    ASSERT_TRUE(session.apply_georef().ok()) << session.message;
    ASSERT_EQ(session.georef_residuals().size(), 4u);
    EXPECT_EQ(worst(session.georef_residuals()), 1u);
    EXPECT_TRUE(session.georef_draft_applied());
    EXPECT_TRUE(session.georef_draft_saved());
}

TEST(SessionScript, TheGeorefFormIsSavedOnceTypingPausesAndReopensAsTyped)
{
    const auto dir = contour::testing::scratch_dir("tablet_draft");
    ASSERT_TRUE(write_demo(dir.string()).ok());
    auto photo = contour::read_file((dir / "photos" / "face_1.png").string());
    ASSERT_TRUE(photo.ok());
    const std::string project = (dir / "P.db").string();
    using Clock = std::chrono::steady_clock;
    const Clock::time_point t0{};  // the debounce is given its clock: no waiting, no timing in the test
    {
        auto session = Session::open(project);
        ASSERT_TRUE(session.ok()) << session.status().to_string();
        Session& s = **session;
        const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(photo->data()), photo->size());
        auto sketch = s.store().add_sketch(bytes, ".png");
        ASSERT_TRUE(sketch.ok());
        ASSERT_TRUE(s.select_sketch(*sketch).ok());
        s.georef_draft().azimuth_deg = 12.5;
        s.points_draft().push_back({150, 120, 520008.65, 6700041.3, 1005.5});
        s.georef_edited(t0);
        EXPECT_FALSE(s.georef_draft_saved());
        ASSERT_TRUE(s.save_georef_draft_if_due(t0 + kGeorefSaveDelay / 2).ok());
        EXPECT_FALSE(s.georef_draft_saved());  // still typing
        EXPECT_FALSE(s.store().georef_draft(*sketch)->has_value());
        ASSERT_TRUE(s.save_georef_draft_if_due(t0 + kGeorefSaveDelay).ok());
        EXPECT_TRUE(s.georef_draft_saved());
        ASSERT_TRUE(s.store().georef_draft(*sketch)->has_value());
        // Typed after the last save and never shown as saved: lost with the process, as the UI said.
        s.georef_draft().azimuth_deg = 99;
        s.georef_edited(t0 + kGeorefSaveDelay * 2);
        EXPECT_FALSE(s.georef_draft_saved());
        EXPECT_FALSE(s.georef_draft_applied());  // never placed
    }
    auto reopened = Session::open(project);
    ASSERT_TRUE(reopened.ok()) << reopened.status().to_string();
    EXPECT_EQ((*reopened)->georef_draft().azimuth_deg, 12.5);
    ASSERT_EQ((*reopened)->points_draft().size(), 1u);
    EXPECT_EQ((*reopened)->points_draft()[0].northing, 6700041.3);
    EXPECT_FALSE((*reopened)->georef_result().has_value());
}
