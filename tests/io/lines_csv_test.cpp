#include "contour/io/lines_csv.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

namespace contour {
namespace {

Result<std::vector<Polyline2>> parse(std::string_view text)
{
    return io::parse_lines_csv(text, "LINES.csv");
}

TEST(LinesCsv, ReadsPixelPolylinesWithTheClosingRule)
{
    const auto result = parse("polyline_id,x,y\r\n0,10.5,20\r\n0,30,40\r\n1,0,0\r\n1,5,0\r\n1,5,5\r\n1,0,0\r\n");
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    ASSERT_EQ(result->size(), 2u);
    EXPECT_FALSE((*result)[0].closed);
    EXPECT_EQ((*result)[0].points[0], Vec2(10.5, 20));
    EXPECT_TRUE((*result)[1].closed);
    EXPECT_EQ((*result)[1].points.size(), 3u);
}

TEST(LinesCsv, ErrorsNameFileAndLine)
{
    const auto message = [](std::string_view text) { return parse(text).status().message(); };
    EXPECT_EQ(message("polyline_id,x,y,z\n0,1,2,3\n"), "LINES.csv:1: header must be 'polyline_id,x,y'");
    EXPECT_EQ(message("polyline_id,x,y\n0,1,2,3\n"), "LINES.csv:2: expected 3 fields, got 4");
    EXPECT_EQ(message("polyline_id,x,y\n0,1,2\n0,1,inf\n"), "LINES.csv:3: coordinate is not finite");
    EXPECT_EQ(message("polyline_id,x,y\n0,1,2\n0,3,4\n1,0,0\n1,1,1\n0,5,5\n"),
              "LINES.csv:6: polyline 0 appears again after other polylines");
    EXPECT_EQ(message("polyline_id,x,y\n0,1,2\n"), "LINES.csv:2: polyline 0 has only one vertex");
    EXPECT_EQ(message("polyline_id,x,y\n"), "LINES.csv: no polylines");
    EXPECT_EQ(parse("polyline_id,x,y\n0,1,y\n").status().code(), Errc::parse);
}

TEST(LinesCsv, RoundTripIsExact)
{
    Polyline2 open;
    open.id = 4;
    open.points = {{0.1, 0.7}, {4031.999999999999, 3023.25}, {-12.5, 1e-7}};
    Polyline2 closed;
    closed.id = 5;
    closed.closed = true;
    closed.points = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
    const std::vector<Polyline2> written = {open, closed};
    const auto path = (testing::scratch_dir("lines_csv_round_trip") / "LINES.csv").string();
    ASSERT_TRUE(io::write_lines_csv(path, written).ok());
    const auto read = io::read_lines_csv(path);
    ASSERT_TRUE(read.ok()) << read.status().to_string();
    ASSERT_EQ(read->size(), 2u);
    for (size_t i = 0; i < written.size(); ++i) {
        EXPECT_EQ((*read)[i].id, written[i].id);
        EXPECT_EQ((*read)[i].closed, written[i].closed);
        EXPECT_EQ((*read)[i].points, written[i].points);
    }
    const std::vector<Polyline2> none;
    EXPECT_EQ(io::format_lines_csv(none).status().code(), Errc::invalid_argument);
}

}  // namespace
}  // namespace contour
