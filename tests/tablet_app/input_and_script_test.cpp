// Touch for ImGui 1.86 (pacing, SDL finger events, gestures), the script parser, the scripted taps
// and the 3D view's camera.
#include "orbit_view.hpp"
#include "pointer_pacer.hpp"
#include "script.hpp"
#include "script_runner.hpp"
#include "touch_input.hpp"

#include "../core/test_support.hpp"

#include <imgui.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

using namespace contour::tablet;
using Kind = PointerEvent::Kind;

TEST(PointerPacer, ATapWithinOneFrameBecomesHoverPressRelease)
{
    PointerPacer pacer;
    // A quick tap: finger down and up before the next frame.
    pacer.push({Kind::press, 100, 50});
    pacer.push({Kind::release, 100, 50});
    const PointerState hover = pacer.next_frame();
    EXPECT_EQ(hover.x, 100);
    EXPECT_FALSE(hover.down);
    EXPECT_TRUE(pacer.next_frame().down);
    EXPECT_FALSE(pacer.next_frame().down);
    EXPECT_TRUE(pacer.idle());
}

TEST(PointerPacer, MovesCollapseAndADragKeepsTheButtonDown)
{
    PointerPacer pacer;
    pacer.push({Kind::press, 10, 10});
    (void)pacer.next_frame();
    EXPECT_TRUE(pacer.next_frame().down);
    pacer.push({Kind::move, 20, 10});
    pacer.push({Kind::move, 30, 10});
    const PointerState moved = pacer.next_frame();
    EXPECT_EQ(moved.x, 30);
    EXPECT_TRUE(moved.down);
    pacer.push({Kind::release, 30, 10});
    EXPECT_FALSE(pacer.next_frame().down);
}

TEST(PointerPacer, TwoTapsAreTwoClicks)
{
    PointerPacer pacer;
    for (int i = 0; i < 2; ++i) {
        pacer.push({Kind::press, 5, 5});
        pacer.push({Kind::release, 5, 5});
    }
    int presses = 0;
    bool was_down = false;
    for (int frame = 0; frame < 8; ++frame) {
        const bool down = pacer.next_frame().down;
        presses += down && !was_down;
        was_down = down;
    }
    EXPECT_EQ(presses, 2);
}

TEST(Script, ParsesCommandsAndRefusesTyposWithTheLine)
{
    auto ok = parse_script("# demo\nscreen Crop  # go\n\ncrop 1 2 3 4 5 6 7 8\n", "s.txt");
    ASSERT_TRUE(ok.ok()) << ok.status().to_string();
    ASSERT_EQ(ok->size(), 2u);
    EXPECT_EQ((*ok)[0].words[0], "Crop");
    EXPECT_EQ((*ok)[1].numbers.size(), 8u);
    EXPECT_EQ((*ok)[1].line, 4);
    auto unknown = parse_script("screen Crop\nsnapp a.png\n", "s.txt");
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.status().message().find("s.txt:2: unknown command 'snapp'"), std::string::npos);
    auto count = parse_script("crop 1 2 3\n", "s.txt");
    ASSERT_FALSE(count.ok());
    EXPECT_NE(count.status().message().find("s.txt:1: expected crop"), std::string::npos);
}

namespace {

// The window's side of the scripted taps: where things are drawn, and the taps it was given.
class TapHooks : public ScriptHooks {
public:
    void frame() override {}
    contour::Status screenshot(const std::string&) override { return contour::Status::success(); }
    void orbit(double, double, double) override {}
    contour::Status tap(double x, double y) override
    {
        taps.push_back({x, y});
        return contour::Status::success();
    }
    contour::Result<std::array<double, 2>> button_position(const std::string& label) override
    {
        if (label != "Flip and pin") return contour::Status::error(contour::Errc::not_found, "no button " + label);
        return std::array<double, 2>{1100, 400};
    }
    contour::Result<std::array<double, 2>> segment_position(int64_t polyline, int32_t segment) override
    {
        return std::array<double, 2>{static_cast<double>(polyline % 1000), static_cast<double>(segment)};
    }
    std::vector<std::array<double, 2>> taps;
};

}  // namespace

TEST(Script, TapsLandWhereTheWindowDrawsTheButtonOrTheSegment)
{
    const auto dir = contour::testing::scratch_dir("tablet_taps");
    auto session = Session::open((dir / "P.db").string());
    ASSERT_TRUE(session.ok()) << session.status().to_string();
    auto commands = parse_script("tap 12 34\ntap_button Flip_and_pin\ntap_segment 20001 7\n", "taps.script");
    ASSERT_TRUE(commands.ok()) << commands.status().to_string();
    TapHooks hooks;
    for (const ScriptCommand& command : *commands) {
        const contour::Status status = run_script_command(**session, command, hooks);
        ASSERT_TRUE(status.ok()) << status.to_string();
    }
    EXPECT_EQ(hooks.taps, (std::vector<std::array<double, 2>>{{12, 34}, {1100, 400}, {1, 7}}));
    // A button that is not on the screen, a suggestion before any model, and taps without a window fail.
    auto missing = parse_script("tap_button Pin_it\ntap_suggested\n", "taps.script");
    ASSERT_TRUE(missing.ok());
    EXPECT_EQ(run_script_command(**session, (*missing)[0], hooks).code(), contour::Errc::not_found);
    EXPECT_EQ(run_script_command(**session, (*missing)[1], hooks).code(), contour::Errc::not_found);
    class NoWindow : public ScriptHooks {
        void frame() override {}
        contour::Status screenshot(const std::string&) override { return contour::Status::success(); }
        void orbit(double, double, double) override {}
    } headless;
    EXPECT_EQ(run_script_command(**session, (*commands)[0], headless).code(), contour::Errc::unsupported);
    EXPECT_FALSE(parse_script("tap 12\n", "taps.script").ok());
}

TEST(OrbitView, ProjectsTheCentreToTheMiddleAndOrbitsAboutTheVertical)
{
    OrbitView view;
    view.yaw_deg = 0;
    view.pitch_deg = 0;
    const ScreenPoint centre = view.project(0, 0, 0, 100, 50, 800, 600, 10);
    EXPECT_FLOAT_EQ(centre.x, 500);
    EXPECT_FLOAT_EQ(centre.y, 350);
    // Looking north, level: east is to the right, up is up, north is farther.
    EXPECT_GT(view.project(1, 0, 0, 0, 0, 800, 600, 10).x, 400);
    EXPECT_LT(view.project(0, 0, 1, 0, 0, 800, 600, 10).y, 300);
    EXPECT_GT(view.project(0, 1, 0, 0, 0, 800, 600, 10).depth, 0);
    // A quarter turn brings north to the right... or the left, but never the height.
    view.yaw_deg = 90;
    const ScreenPoint north = view.project(0, 1, 0, 0, 0, 800, 600, 10);
    EXPECT_NEAR(std::fabs(north.x - 400), 0.45 * 600 / 10, 1e-3);
    EXPECT_NEAR(north.y, 300, 1e-3);
    view.pinch(1000);
    EXPECT_EQ(view.zoom, 50);
    view.orbit(0, 1e6);
    EXPECT_EQ(view.pitch_deg, 89);
}

namespace {

SDL_Event finger(Uint32 type, SDL_FingerID id, float x, float y)
{
    SDL_Event event{};
    event.type = type;
    event.tfinger.fingerId = id;
    event.tfinger.x = x;
    event.tfinger.y = y;
    return event;
}

// ImGui's pointer over the next frames, as TouchInput sets it after the backend's frame.
std::vector<bool> pointer_frames(TouchInput& touch, int frames)
{
    std::vector<bool> down;
    for (int i = 0; i < frames; ++i) {
        touch.apply_to_imgui();
        down.push_back(ImGui::GetIO().MouseDown[0]);
    }
    return down;
}

class TouchInputTest : public ::testing::Test {
protected:
    void SetUp() override { ImGui::CreateContext(); }
    void TearDown() override { ImGui::DestroyContext(); }
};

}  // namespace

TEST_F(TouchInputTest, AQuickTapIsOneClickAtTheFingersPlace)
{
    TouchInput touch;
    EXPECT_TRUE(touch.handle(finger(SDL_FINGERDOWN, 1, 0.5f, 0.25f), 1280, 800));
    EXPECT_TRUE(touch.handle(finger(SDL_FINGERUP, 1, 0.5f, 0.25f), 1280, 800));
    // SDL's own mouse copy of the touch is dropped, not a second click.
    SDL_Event synthetic{};
    synthetic.type = SDL_MOUSEBUTTONDOWN;
    synthetic.button.which = SDL_TOUCH_MOUSEID;
    synthetic.button.button = SDL_BUTTON_LEFT;
    EXPECT_TRUE(touch.handle(synthetic, 1280, 800));
    EXPECT_EQ(pointer_frames(touch, 4), (std::vector<bool>{false, true, false, false}));
    EXPECT_FLOAT_EQ(ImGui::GetIO().MousePos.x, 640);
    EXPECT_FLOAT_EQ(ImGui::GetIO().MousePos.y, 200);
}

TEST_F(TouchInputTest, TwoFingersPinchAndPanInsteadOfClicking)
{
    TouchInput touch;
    touch.handle(finger(SDL_FINGERDOWN, 1, 0.4f, 0.5f), 1000, 1000);
    touch.handle(finger(SDL_FINGERDOWN, 2, 0.6f, 0.5f), 1000, 1000);
    EXPECT_TRUE(touch.two_fingers());
    (void)touch.take_gesture();
    // Spread to twice the distance and move the centre 100 px right.
    touch.handle(finger(SDL_FINGERMOTION, 1, 0.4f, 0.5f), 1000, 1000);
    touch.handle(finger(SDL_FINGERMOTION, 2, 0.8f, 0.5f), 1000, 1000);
    const Gesture gesture = touch.take_gesture();
    EXPECT_FLOAT_EQ(gesture.zoom, 2.0f);
    EXPECT_FLOAT_EQ(gesture.pan_x, 100.0f);
    EXPECT_FLOAT_EQ(gesture.pan_y, 0.0f);
    // The first finger's press was released when the second came down: nothing stays pressed.
    const std::vector<bool> frames = pointer_frames(touch, 5);
    EXPECT_FALSE(frames.back());
}
