// The frame-time record of the scripted mode: one entry a frame, intervals
// between frames, nearest-rank percentiles that are measured values. The
// values themselves are never checked: they are wall and CPU times.
#include "frame_times.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace contour::tablet;

namespace {

// The numbers of "key": {"median": m, "p95": p, "max": x, "each": [...]} in the JSON text.
struct Summary {
    double median = -1, p95 = -1, max = -1;
    std::vector<double> each;
};

Summary summary(const std::string& json, const std::string& key)
{
    Summary s;
    const size_t at = json.find("\"" + key + "\": {");
    if (at == std::string::npos) return s;
    const std::string rest = json.substr(at);
    if (std::sscanf(rest.c_str() + key.size() + 4, "{\"median\": %lf, \"p95\": %lf, \"max\": %lf", &s.median, &s.p95,
                    &s.max) != 3)
        return s;
    const size_t open = rest.find('['), close = rest.find(']');
    std::istringstream values(rest.substr(open + 1, close - open - 1));
    for (std::string value; std::getline(values, value, ',');) s.each.push_back(std::strtod(value.c_str(), nullptr));
    return s;
}

bool measured(const Summary& s, double value)
{
    for (const double v : s.each)
        if (v == value) return true;
    return false;
}

}  // namespace

TEST(FrameTimes, EachFrameIsRecordedAndThePercentilesAreMeasuredValues)
{
    FrameTimes times;
    volatile double sink = 0;
    for (int frame = 0; frame < 5; ++frame) {
        times.begin_frame();
        for (int i = 0; i < 200000 * (frame + 1); ++i) sink = sink + 1.0;  // frames of different lengths
        times.end_frame();
    }
    EXPECT_EQ(times.frames(), 5u);
    const std::string json = times.json();
    int frames = 0;
    ASSERT_EQ(std::sscanf(json.c_str(), "{\"frames\": %d,", &frames), 1) << json;
    EXPECT_EQ(frames, 5);
    const Summary frame_ms = summary(json, "frame_ms"), cpu_ms = summary(json, "ui_cpu_ms"),
                  interval_ms = summary(json, "interval_ms");
    EXPECT_EQ(frame_ms.each.size(), 5u) << json;
    EXPECT_EQ(cpu_ms.each.size(), 5u) << json;
    EXPECT_EQ(interval_ms.each.size(), 4u) << json;  // between frames
    for (const Summary* s : {&frame_ms, &cpu_ms, &interval_ms}) {
        EXPECT_TRUE(measured(*s, s->median)) << json;
        EXPECT_TRUE(measured(*s, s->p95)) << json;
        EXPECT_TRUE(measured(*s, s->max)) << json;
        EXPECT_LE(s->median, s->p95);
        EXPECT_LE(s->p95, s->max);
    }
}

TEST(FrameTimes, TheRecordSaysHowLongTheUpdateRanAndHowItWasScheduled)
{
    FrameTimes times;
    const FrameTimes::Clock::time_point start{};
    times.set_update(start, start + std::chrono::milliseconds(1500), 3, 7);
    const std::string json = times.json();
    EXPECT_NE(json.find("\"update_seconds\": 1.500, \"update_threads\": 3, \"worker_nice\": 7,"), std::string::npos)
        << json;
}

TEST(FrameTimes, NoFramesIsAnEmptyRecordNotAFailure)
{
    const std::string json = FrameTimes().json();
    EXPECT_NE(json.find("\"frames\": 0,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"each\": []"), std::string::npos) << json;
}
