// kill -9 at random moments: a child process edits the project in a loop and
// reports each edit once the store has returned from it; after every kill the
// project opens and holds everything the child reported, the Georeference form
// as last saved while typing included.
#include "project_store.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

using namespace contour::tablet;

namespace {

std::vector<uint8_t> photo_bytes(int64_t i)
{
    std::vector<uint8_t> bytes(20000 + static_cast<size_t>(i % 7) * 1000);
    for (size_t k = 0; k < bytes.size(); ++k) bytes[k] = static_cast<uint8_t>((k * 31 + static_cast<size_t>(i)) & 0xff);
    return bytes;
}

// The form typed at step `typed`: its azimuth and one control point more each step.
GeorefDraft typed_form(int64_t typed)
{
    GeorefDraft draft;
    draft.georef.azimuth_deg = static_cast<double>(typed);
    for (int64_t k = 0; k <= typed % 2; ++k)
        draft.points.push_back({static_cast<double>(k), 2.0, static_cast<double>(typed), 6.7e6, 1000.0});
    return draft;
}

void report(int fd, const std::string& line)
{
    const std::string text = line + "\n";
    if (write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) _exit(4);
}

// The child: edits forever, reporting each edit after it returned successfully.
[[noreturn]] void edit_forever(const std::string& path, int fd, int64_t first)
{
    auto store = ProjectStore::open(path);
    if (!store.ok()) _exit(3);
    for (int64_t i = first;; ++i) {
        std::string name = "S";
        name += std::to_string(i);
        if (!store->add_station({0, name, static_cast<double>(i), 6.7e6 + 0.01 * static_cast<double>(i), 1000}).ok())
            _exit(5);
        report(fd, "S " + std::to_string(i));
        auto sketch = store->add_sketch(photo_bytes(i), ".png");
        if (!sketch.ok()) _exit(6);
        report(fd, "K " + std::to_string(*sketch) + " " + std::to_string(i));
        const double x = static_cast<double>(i);
        if (!store->replace_lines(*sketch, {{1, LineKind::contact, {x, 0, x + 1, 2, x + 2, 4}}}).ok()) _exit(7);
        if (!store->set_pin({*sketch, 1, 1, 0, 0, 1}).ok()) _exit(8);
        report(fd, "L " + std::to_string(*sketch) + " " + std::to_string(i));
        // The Georeference form, saved twice as typing pauses: the second replaces the first.
        for (int64_t typed = 2 * i; typed <= 2 * i + 1; ++typed) {
            if (!store->save_georef_draft(*sketch, typed_form(typed)).ok()) _exit(9);
            report(fd, "G " + std::to_string(*sketch) + " " + std::to_string(typed));
        }
    }
}

}  // namespace

TEST(StoreCrash, KillNineLosesNothingReportedSaved)
{
    const std::string path = (contour::testing::scratch_dir("tablet_crash") / "P.db").string();
    std::mt19937 random(20261213);
    std::vector<std::string> reported;
    for (int round = 0; round < 8; ++round) {
        int fds[2];
        ASSERT_EQ(pipe(fds), 0);
        const pid_t child = fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            close(fds[0]);
            edit_forever(path, fds[1], int64_t{round} * 100000);
        }
        close(fds[1]);
        // Let it report between 1 and 40 lines, then kill it a random few hundred microseconds later.
        const size_t target = std::uniform_int_distribution<size_t>(1, 40)(random);
        FILE* in = fdopen(fds[0], "r");
        ASSERT_NE(in, nullptr);
        char buffer[128];
        size_t seen = 0;
        while (seen < target && std::fgets(buffer, sizeof buffer, in) != nullptr) {
            std::string line(buffer);
            if (!line.empty() && line.back() == '\n') line.pop_back();
            reported.push_back(line);
            ++seen;
        }
        ASSERT_EQ(seen, target) << "the child stopped early";
        usleep(std::uniform_int_distribution<unsigned>(0, 2000)(random));
        kill(child, SIGKILL);
        int status = 0;
        ASSERT_EQ(waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << WEXITSTATUS(status);
        // Lines the child wrote before dying were also reported saved.
        while (std::fgets(buffer, sizeof buffer, in) != nullptr) {
            std::string line(buffer);
            if (!line.empty() && line.back() == '\n') reported.push_back(line.substr(0, line.size() - 1));
        }
        std::fclose(in);

        auto store = ProjectStore::open(path);
        ASSERT_TRUE(store.ok()) << "round " << round << ": " << store.status().to_string();
        auto stations = store->stations();
        auto sketches = store->sketches();
        ASSERT_TRUE(stations.ok() && sketches.ok());
        for (const std::string& line : reported) {
            std::istringstream fields(line);
            std::string tag;
            int64_t a = 0, b = 0;
            fields >> tag >> a >> b;
            if (tag == "S") {
                bool found = false;
                std::string name = "S";
                name += std::to_string(a);
                for (const Station& s : *stations) found = found || (s.name == name && s.easting == static_cast<double>(a));
                EXPECT_TRUE(found) << "round " << round << ": lost station " << a;
            } else if (tag == "K") {
                bool found = false;
                for (const StoredSketch& s : *sketches) {
                    if (s.id != a) continue;
                    found = true;
                    std::ifstream file(s.image_path, std::ios::binary);
                    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)), {});
                    EXPECT_EQ(bytes, photo_bytes(b)) << "round " << round << ": photo of sketch " << a;
                }
                EXPECT_TRUE(found) << "round " << round << ": lost sketch " << a;
            } else if (tag == "G") {
                // The reported form, or the one typed after it if that was committed before the kill.
                auto draft = store->georef_draft(a);
                ASSERT_TRUE(draft.ok() && draft->has_value()) << "round " << round << ": lost the form of sketch " << a;
                const int64_t saved = static_cast<int64_t>((*draft)->georef.azimuth_deg);
                EXPECT_TRUE(saved == b || (b % 2 == 0 && saved == b + 1)) << "round " << round << ": sketch " << a << " form " << saved
                                                          << ", reported " << b;
                EXPECT_EQ(**draft, typed_form(saved)) << "round " << round << ": sketch " << a;
            } else {
                ASSERT_EQ(tag, "L");
                auto lines = store->lines(a);
                ASSERT_TRUE(lines.ok());
                ASSERT_EQ(lines->size(), 1u) << "round " << round << ": lost the lines of sketch " << a;
                EXPECT_EQ((*lines)[0].xy[0], static_cast<double>(b));
            }
        }
        if (HasFailure()) return;
    }
    EXPECT_GT(reported.size(), 8u);
}
