// The app itself under Xvfb with Mesa: the demo session in its window at the
// two tablet sizes; each screen's screenshot is checked for what that screen
// must show, and the database for what the session saved. The doubtful demo:
// its highlights, and a segment tapped and flipped through SDL finger events.
#include "demo_sketches.hpp"
#include "worker_priority.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <stb_image.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <ostream>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Shot {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
    const uint8_t* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3]; }
};

Shot load(const fs::path& path)
{
    Shot shot;
    int channels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &shot.width, &shot.height, &channels, 3);
    if (pixels == nullptr) return shot;
    shot.rgb.assign(pixels, pixels + static_cast<size_t>(shot.width) * static_cast<size_t>(shot.height) * 3);
    stbi_image_free(pixels);
    return shot;
}

// Pixels in [x0, x1) x [y0, y1) that satisfy `match`.
size_t count(const Shot& s, int x0, int y0, int x1, int y1, const std::function<bool(const uint8_t*)>& match)
{
    size_t n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) n += match(s.at(x, y)) ? 1 : 0;
    return n;
}

bool near(const uint8_t* p, int r, int g, int b, int tolerance = 40)
{
    return std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance && std::abs(p[2] - b) <= tolerance;
}

bool have_xvfb() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

std::string query(const std::string& db_path, const std::string& sql)
{
    sqlite3* db = nullptr;
    std::string out;
    if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
        sqlite3_stmt* stmt = nullptr;
        if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK && sqlite3_step(stmt) == SQLITE_ROW)
            out = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
        sqlite3_finalize(stmt);
    }
    sqlite3_close(db);
    return out;
}

struct Size {
    int width, height;
    double scale;
};

void PrintTo(const Size& size, std::ostream* out) { *out << size.width << "x" << size.height << " at " << size.scale; }

class ScriptedApp : public ::testing::TestWithParam<Size> {};

}  // namespace

TEST_P(ScriptedApp, EveryScreenIsDrawnAndTheSessionIsSaved)
{
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
    const Size size = GetParam();
    const std::string tag = std::to_string(size.width) + "x" + std::to_string(size.height);
    const fs::path dir = contour::testing::scratch_dir("tablet_app_" + tag);
    ASSERT_TRUE(contour::tablet::write_demo(dir.string()).ok());
    const fs::path shots = dir / "shots";
    // Under the sanitizers the app's leak check is off: Mesa's driver is unloaded at exit, so its
    // one-off allocations have no module left to name or suppress. The same session code runs
    // leak-checked in SessionScript.*.
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string asan_options = std::string(asan != nullptr ? asan : "") + ":detect_leaks=0";
    const std::string command = "ASAN_OPTIONS='" + asan_options + "' LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s '-screen 0 " +
                                tag + "x24' " +
                                std::string(CONTOUR_TABLET_APP) + " --project " + (dir / "P.db").string() +
                                " --update-nice 0 --update-threads 2" +
                                " --script " + (dir / "session.script").string() + " --screenshot-dir " +
                                shots.string() + " --size " + tag + " --scale " + std::to_string(size.scale) + " 2> " +
                                (dir / "stderr.txt").string();
    // The update at the UI's priority: with Mesa's software rendering the UI is the GPU too, and a
    // niced update would wait for every frame drawn meanwhile (docs/TABLET_APP.md); the default
    // priority is checked in SessionScript.*.
    const int status = std::system(command.c_str());
    std::ifstream err(dir / "stderr.txt");
    ASSERT_EQ(status, 0) << std::string(std::istreambuf_iterator<char>(err), {});

    const char* const screens[] = {"Capture", "Crop", "Vectorize", "Georeference", "Model", "Normals", "Export"};
    const char* const tabs[] = {"Capture", "Crop", "Vectorize", "Georeference", "Normals", "Model", "Export"};
    const int tab_band = static_cast<int>(10 + 56 * size.scale);
    for (int i = 0; i < 7; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "%02d_%s.png", i + 1, screens[i]);
        const Shot shot = load(shots / name);
        ASSERT_EQ(shot.width, size.width) << name;
        ASSERT_EQ(shot.height, size.height) << name;
        // Not blank: many colours, and both dark and bright pixels.
        std::set<int> colours;
        for (size_t k = 0; k < shot.rgb.size(); k += 3 * 7)
            colours.insert(shot.rgb[k] << 16 | shot.rgb[k + 1] << 8 | shot.rgb[k + 2]);
        EXPECT_GT(colours.size(), 20u) << name;
        // The screen's own tab, and only that one, is lit in the tab bar.
        int lit_tab = -1;
        size_t lit_most = 0;
        for (int t = 0; t < 7; ++t) {
            const size_t lit = count(shot, t * size.width / 7, 0, (t + 1) * size.width / 7, tab_band,
                                     [](const uint8_t* p) { return near(p, 255, 140, 0, 20); });
            if (lit > lit_most) {
                lit_most = lit;
                lit_tab = t;
            }
        }
        ASSERT_GE(lit_tab, 0) << name;
        EXPECT_STREQ(tabs[lit_tab], screens[i]) << name;
        // The tab bar is at least 48 dp tall: its lit tab's colour reaches that far down.
        const int tab_x = lit_tab * size.width / 7 + size.width / 14;
        EXPECT_TRUE(near(shot.at(tab_x, static_cast<int>(10 + 48 * size.scale) - 2), 255, 140, 0, 20)) << name;
    }
    const int top = tab_band, bottom = size.height - static_cast<int>(45 * size.scale);
    const auto content = [&](const char* name, const std::function<bool(const uint8_t*)>& match) {
        const Shot shot = load(shots / name);
        return count(shot, 0, top, size.width, bottom, match);
    };
    const size_t area = static_cast<size_t>(size.width) * static_cast<size_t>(bottom - top);
    // Capture: the preview photo's paper.
    EXPECT_GT(content("01_Capture.png", [](const uint8_t* p) { return near(p, 236, 232, 220, 12); }), area / 10);
    // Crop: the corner handles over the dimmed photo.
    EXPECT_GT(content("02_Crop.png", [](const uint8_t* p) { return near(p, 255, 140, 0, 50); }), 200u);
    // Vectorize: the contact in yellow, the drift floor marked as an outline in cyan.
    EXPECT_GT(content("03_Vectorize.png", [](const uint8_t* p) { return near(p, 255, 220, 0, 30); }), 1000u);
    EXPECT_GT(content("03_Vectorize.png", [](const uint8_t* p) { return near(p, 0, 200, 255, 30); }), 300u);
    // Georeference: four red control-point markers, and the worst-fitting one ringed in magenta.
    EXPECT_GT(content("04_Georeference.png", [](const uint8_t* p) { return near(p, 255, 40, 40, 30); }), 200u);
    EXPECT_GT(content("04_Georeference.png", [](const uint8_t* p) { return near(p, 255, 0, 255, 30); }), 300u);
    // The 3D view of Model and Normals: left of the 340 dp tool panel, whose legend and lit
    // model version would match the colours looked for.
    const int view_right = size.width - static_cast<int>(350 * size.scale);
    const auto in_view = [&](const char* name, const std::function<bool(const uint8_t*)>& match) {
        return count(load(shots / name), 0, top, view_right, bottom, match);
    };
    // Model: a shaded orange body fills a good part of the view.
    EXPECT_GT(in_view("05_Model.png", [](const uint8_t* p) { return p[0] > 60 && p[0] > p[1] + 30 && p[1] > p[2] + 20; }),
              area / 20);
    // Normals: the intersection nodes in blue, the pinned segment in green.
    EXPECT_GT(in_view("06_Normals.png", [](const uint8_t* p) { return near(p, 90, 160, 255, 30); }), 100u);
    EXPECT_GT(in_view("06_Normals.png", [](const uint8_t* p) { return near(p, 0, 255, 90, 30); }), 30u);
    EXPECT_GT(content("07_Export.png", [](const uint8_t* p) { return p[0] > 60 && p[0] > p[1] + 30 && p[1] > p[2] + 20; }),
              area / 40);

    const std::string db = (dir / "P.db").string();
    EXPECT_EQ(query(db, "SELECT count(*) FROM sketches"), "5");
    EXPECT_EQ(query(db, "SELECT count(*) FROM polylines WHERE kind = 'drift_outline'"), "5");
    EXPECT_EQ(query(db, "SELECT count(*) FROM georefs WHERE rms < 0.01"), "5");
    EXPECT_EQ(query(db, "SELECT count(*) FROM pins"), "1");
    EXPECT_EQ(query(db, "SELECT count(*) FROM model_versions"), "2");
    EXPECT_EQ(query(db, "SELECT value FROM app_state WHERE key = 'screen'"), "Export");
    EXPECT_GT(fs::file_size(dir / "orebody.ply"), 1000u);
    // The window kept drawing frames while the timed update ran on its worker.
    std::ifstream frames(dir / "update_frames.json");
    const std::string json((std::istreambuf_iterator<char>(frames)), {});
    int drawn = 0;
    ASSERT_EQ(std::sscanf(json.c_str(), "{\"frames\": %d,", &drawn), 1) << json;
    EXPECT_GT(drawn, 1) << json;
    // As --update-threads and --update-nice said.
    int threads = 0, nice = 0;
    const size_t at = json.find("\"update_threads\"");
    ASSERT_NE(at, std::string::npos) << json;
    ASSERT_EQ(std::sscanf(json.c_str() + at, "\"update_threads\": %d, \"worker_nice\": %d", &threads, &nice), 2) << json;
    EXPECT_EQ(threads, 2);
    EXPECT_EQ(nice, contour::tablet::this_thread_nice());
}

INSTANTIATE_TEST_SUITE_P(TabletSizes, ScriptedApp, ::testing::Values(Size{1280, 800, 1.0}, Size{1920, 1200, 1.5}),
                         [](const ::testing::TestParamInfo<Size>& size) {
                             return std::to_string(size.param.width) + "x" + std::to_string(size.param.height);
                         });

TEST(ScriptedApp, AForeignDatabaseGetsAMessageNotACrash)
{
    const fs::path dir = contour::testing::scratch_dir("tablet_app_foreign");
    const std::string db_path = (dir / "other.db").string();
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(db_path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE t(x)", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
    std::ofstream(dir / "empty.script") << "# nothing\n";
    std::ofstream(dir / "garbage.db") << std::string(5000, 'x');
    for (const std::string& file : {db_path, (dir / "garbage.db").string()}) {
        // The project opens before any window: no display is needed to see the refusal.
        const std::string command = std::string(CONTOUR_TABLET_APP) + " --project " + file + " --script " +
                                    (dir / "empty.script").string() + " --screenshot-dir " + (dir / "s").string() +
                                    " 2> " + (dir / "stderr.txt").string();
        const int status = std::system(command.c_str());
        ASSERT_TRUE(WIFEXITED(status)) << file;
        EXPECT_EQ(WEXITSTATUS(status), 1) << file;
        std::ifstream err(dir / "stderr.txt");
        const std::string text((std::istreambuf_iterator<char>(err)), {});
        EXPECT_NE(text.find("is not a libcontour project"), std::string::npos) << text;
    }
}

namespace {

// N.csv (polyline_id,vertex,x,y,z,nx,ny,nz): each vertex's normal by (polyline, vertex).
std::map<std::pair<int64_t, int>, std::array<double, 3>> read_normals(const fs::path& path)
{
    std::map<std::pair<int64_t, int>, std::array<double, 3>> out;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
        long long id = 0;
        int vertex = 0;
        double x = 0, y = 0, z = 0, nx = 0, ny = 0, nz = 0;
        if (std::sscanf(line.c_str(), "%lld,%d,%lf,%lf,%lf,%lf,%lf,%lf", &id, &vertex, &x, &y, &z, &nx, &ny, &nz) == 8)
            out[{id, vertex}] = {nx, ny, nz};
    }
    return out;
}

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

TEST(ScriptedApp, DoubtfulNodesAndSuggestionsShowAndATappedSegmentFlips)
{
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
    const fs::path dir = contour::testing::scratch_dir("tablet_app_doubtful");
    ASSERT_TRUE(contour::tablet::write_demo(dir.string()).ok());
    const fs::path shots = dir / "shots";
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string asan_options = std::string(asan != nullptr ? asan : "") + ":detect_leaks=0";
    const std::string command = "ASAN_OPTIONS='" + asan_options +
                                "' LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s '-screen 0 1280x800x24' " +
                                std::string(CONTOUR_TABLET_APP) + " --project " + (dir / "D.db").string() +
                                " --update-nice 0 --update-threads 2 --script " + (dir / "doubtful.script").string() +
                                " --screenshot-dir " + shots.string() + " --size 1280x800 --scale 1 2> " +
                                (dir / "stderr.txt").string();
    const int status = std::system(command.c_str());
    std::ifstream err(dir / "stderr.txt");
    ASSERT_EQ(status, 0) << std::string(std::istreambuf_iterator<char>(err), {});

    // The 3D view, left of the tool panel (whose legend has the same colours), under the tabs.
    const Shot before = load(shots / "01_Normals.png");
    ASSERT_EQ(before.width, 1280);
    const auto in_view = [](const Shot& shot, const std::function<bool(const uint8_t*)>& match) {
        return count(shot, 0, 66, shot.width - 350, shot.height - 45, match);
    };
    // Two doubtful nodes where the kinked rib meets the middle face: red discs of 10 dp.
    EXPECT_GT(in_view(before, [](const uint8_t* p) { return near(p, 255, 40, 40, 30); }), 400u);
    // Two suggested pins, each ringed in magenta a touch target across.
    EXPECT_GT(in_view(before, [](const uint8_t* p) { return near(p, 255, 0, 255, 30); }), 600u);
    // Tapped and flipped: the segment is drawn in white, 14 dp wide, and its pin in green over it.
    const auto marked = [](const uint8_t* p) { return near(p, 255, 255, 255, 10) || near(p, 0, 255, 90, 30); };
    EXPECT_GT(in_view(load(shots / "02_Normals.png"), marked), in_view(before, marked) + 100);

    // The pin the taps made is in the project: on the best suggestion's segment.
    const std::string db = (dir / "D.db").string();
    ASSERT_EQ(query(db, "SELECT count(*) FROM pins"), "1");
    const int64_t polyline = std::stoll(query(db, "SELECT sketch_id * 10000 + line_id FROM pins"));
    const int segment = std::stoi(query(db, "SELECT segment FROM pins"));
    EXPECT_EQ(query(db, "SELECT count(*) FROM model_versions"), "3");
    // The flip turned the segment's normals over; flipping it back restored every normal.
    const auto first = read_normals(dir / "normals_before.csv");
    const auto flipped = read_normals(dir / "normals_flipped.csv");
    const auto restored = read_normals(dir / "normals_restored.csv");
    ASSERT_GT(first.size(), 100u);
    ASSERT_EQ(flipped.size(), first.size());
    ASSERT_EQ(restored.size(), first.size());
    for (const int vertex : {segment, segment + 1}) {
        ASSERT_EQ(first.count({polyline, vertex}), 1u) << polyline << " " << vertex;
        EXPECT_LT(dot(first.at({polyline, vertex}), flipped.at({polyline, vertex})), -0.9) << vertex;
    }
    for (const auto& [key, normal] : first) EXPECT_GT(dot(normal, restored.at(key)), 0.99) << key.first << " " << key.second;
    // The pin is the estimate as it was first shown.
    const std::array<double, 3> pin{std::stod(query(db, "SELECT nx FROM pins")), std::stod(query(db, "SELECT ny FROM pins")),
                                    std::stod(query(db, "SELECT nz FROM pins"))};
    EXPECT_GT(dot(pin, first.at({polyline, segment})), 0.9);
}
