// Fuzz-style robustness: thousands of random mutations of valid files. Every
// parser must return either a value that keeps the format's invariants or a
// one-line parse error naming the file; ASan/UBSan builds catch the rest.
#include "contour/io/lines_csv.hpp"
#include "contour/io/normals_csv.hpp"
#include "contour/io/pins_csv.hpp"
#include "contour/io/polyline_csv.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <unordered_set>

namespace contour {
namespace {

constexpr int kMutations = 4000;

// Bytes that matter to the grammar, plus a few that never should (NUL included).
constexpr char kAlphabetBytes[] = "0123456789,,,\n\n\r -+.eEnaifNI\t\"x\xEF\xBB\xBF\xFF";
constexpr std::string_view kAlphabet(kAlphabetBytes, sizeof(kAlphabetBytes));

std::string mutate(std::string text, std::mt19937_64& random)
{
    const auto pick = [&](size_t bound) { return std::uniform_int_distribution<size_t>(0, bound)(random); };
    const size_t edits = 1 + pick(3);
    for (size_t edit = 0; edit < edits; ++edit) {
        const size_t at = text.empty() ? 0 : pick(text.size() - 1);
        const char byte = kAlphabet[pick(kAlphabet.size() - 1)];
        switch (pick(5)) {
            case 0:
                if (!text.empty()) text[at] = byte;
                break;
            case 1:
                text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), byte);
                break;
            case 2:
                text.erase(at, 1 + pick(8));
                break;
            case 3: {  // repeat a line elsewhere: breaks contiguity and vertex order
                const size_t start = text.rfind('\n', at);
                const size_t begin = start == std::string::npos ? 0 : start + 1;
                const std::string line = text.substr(begin, text.find('\n', begin) - begin);
                text.insert(pick(text.size()), line + "\n");
                break;
            }
            case 4:
                text.resize(at);
                break;
            default:
                text.insert(at, std::string(1 + pick(3), byte));
                break;
        }
    }
    return text;
}

std::string polylines_text(int dims)
{
    std::string text = dims == 3 ? "polyline_id,x,y,z\n" : "polyline_id,x,y\n";
    const auto row = [&](int id, double x, double y) {
        text +=
            std::to_string(id) + "," + std::to_string(x) + "," + std::to_string(y) + (dims == 3 ? ",1000.25\n" : "\n");
    };
    for (int i = 0; i < 6; ++i) row(1, 520000.0 + i, 6700000.0 + i * 0.5);
    for (int i = 0; i < 4; ++i) row(2, i == 3 ? 0.0 : i, i == 3 ? 0.0 : i * i);  // closed: ends where it starts
    row(3, 1, 2);
    row(3, 3, 4);
    return text;
}

struct Outcome {
    int accepted = 0;
    int refused = 0;
};

// Runs `parse` on mutations of `valid`; `check` tests the invariants of an accepted file.
Outcome run(const std::string& valid, const std::string& name,
            const std::function<Status(std::string_view, std::string_view)>& parse)
{
    std::mt19937_64 random(0xC0FFEE ^ std::hash<std::string>()(name));
    Outcome outcome;
    for (int i = 0; i < kMutations; ++i) {
        const std::string text = mutate(valid, random);
        const Status status = parse(text, name);
        if (status.ok()) {
            ++outcome.accepted;
            continue;
        }
        ++outcome.refused;
        EXPECT_EQ(status.code(), Errc::parse) << status.message();
        EXPECT_TRUE(status.message().starts_with(name + ":")) << status.message();
        EXPECT_EQ(status.message().find_first_of("\r\n"), std::string::npos) << status.message();
        if (::testing::Test::HasFailure()) {
            ADD_FAILURE() << "input:\n" << text;
            break;
        }
    }
    ::testing::Test::RecordProperty("accepted", outcome.accepted);
    ::testing::Test::RecordProperty("refused", outcome.refused);
    EXPECT_GT(outcome.accepted, 0) << "mutations never keep a file valid: the test is too blunt";
    EXPECT_GT(outcome.refused, kMutations / 2);
    return outcome;
}

template <class Polyline>
Status check_polylines(const Result<std::vector<Polyline>>& result)
{
    if (!result.ok()) return result.status();
    EXPECT_FALSE(result->empty());
    std::unordered_set<int64_t> ids;
    for (const Polyline& polyline : *result) {
        EXPECT_TRUE(ids.insert(polyline.id).second);
        EXPECT_GE(polyline.points.size(), polyline.closed ? 3u : 2u);
        if (!polyline.closed) {
            EXPECT_NE(polyline.points.front(), polyline.points.back());
        }
        for (const auto& point : polyline.points) EXPECT_TRUE(point.allFinite());
    }
    return Status::success();
}

TEST(CsvRobustness, PolylinesNeverCrashAndAnswerValueOrOneLineError)
{
    run(polylines_text(3), "P.csv", [](std::string_view text, std::string_view name) {
        return check_polylines(io::parse_polylines_csv(text, name));
    });
}

TEST(CsvRobustness, LinesNeverCrashAndAnswerValueOrOneLineError)
{
    run(polylines_text(2), "LINES.csv",
        [](std::string_view text, std::string_view name) { return check_polylines(io::parse_lines_csv(text, name)); });
}

TEST(CsvRobustness, PinsNeverCrashAndAnswerValueOrOneLineError)
{
    const std::string valid = "polyline_id,vertex,nx,ny,nz\n1,0,0,0,1\n1,4,0.5,0.5,0\n2,1,-1,0,0\n3,0,0,1e-3,2\n";
    const auto polylines = io::parse_polylines_csv(polylines_text(3), "P.csv");
    ASSERT_TRUE(polylines.ok());
    run(valid, "PINS.csv", [&](std::string_view text, std::string_view name) {
        const auto pins = io::parse_pins_csv(text, name);
        if (!pins.ok()) return pins.status();
        for (const io::PinRecord& pin : *pins) {
            EXPECT_GE(pin.vertex, 0);
            EXPECT_TRUE(pin.normal.allFinite());
        }
        return io::validate_pins(*pins, *polylines, name);
    });
}

TEST(CsvRobustness, NormalsNeverCrashAndAnswerValueOrOneLineError)
{
    const std::string valid =
        "polyline_id,vertex,x,y,z,nx,ny,nz\n1,0,520000.5,6700000.25,1000,0,0,1\n1,1,520001,6700001,1000,0,0.6,0.8\n"
        "1,2,520002,6700001,1000,1,0,0\n2,0,0,0,0,0,-1,0\n2,1,1,0,0,0,-1,0\n";
    run(valid, "N.csv", [](std::string_view text, std::string_view name) {
        const auto rows = io::parse_normals_csv(text, name);
        if (!rows.ok()) return rows.status();
        for (size_t i = 0; i < rows->size(); ++i) {
            const io::VertexNormal& row = (*rows)[i];
            const bool starts = i == 0 || (*rows)[i - 1].polyline_id != row.polyline_id;
            EXPECT_EQ(row.vertex, starts ? 0 : (*rows)[i - 1].vertex + 1);
            EXPECT_TRUE(row.position.allFinite() && row.normal.allFinite());
        }
        return Status::success();
    });
}

}  // namespace
}  // namespace contour
