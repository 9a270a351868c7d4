// Touch pacing for ImGui 1.86, the script parser and the 3D view's camera.
#include "orbit_view.hpp"
#include "pointer_pacer.hpp"
#include "script.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
