#include "contour/io/pins_csv.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace contour {
namespace {

Result<std::vector<io::PinRecord>> parse(std::string_view text)
{
    return io::parse_pins_csv(text, "PINS.csv");
}

std::string parse_message(std::string_view text)
{
    return parse(text).status().message();
}

// Polyline 1: open, 4 vertices (segments start at 0, 1, 2). Polyline 2: closed, 3 vertices (0, 1, 2).
std::vector<Polyline3> polylines()
{
    Polyline3 open;
    open.id = 1;
    open.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    Polyline3 closed;
    closed.id = 2;
    closed.closed = true;
    closed.points = {{0, 0, 5}, {1, 0, 5}, {0, 1, 5}};
    return {open, closed};
}

std::string validate_message(std::string_view text)
{
    const auto pins = parse(text);
    EXPECT_TRUE(pins.ok()) << pins.status().to_string();
    if (!pins.ok()) return "";
    const Status status = io::validate_pins(*pins, polylines(), "PINS.csv");
    EXPECT_TRUE(status.ok() || status.code() == Errc::parse);
    return status.message();
}

TEST(PinsCsv, ReadsRecordsWithTheirLines)
{
    const auto pins = parse("polyline_id,vertex,nx,ny,nz\r\n1, 2 ,0,0,1\r\n2,0,-0.5,0.5,0\r\n");
    ASSERT_TRUE(pins.ok()) << pins.status().to_string();
    ASSERT_EQ(pins->size(), 2u);
    EXPECT_EQ((*pins)[0].polyline_id, 1);
    EXPECT_EQ((*pins)[0].vertex, 2);
    EXPECT_EQ((*pins)[0].normal, Vec3(0, 0, 1));
    EXPECT_EQ((*pins)[0].line, 2);
    EXPECT_EQ((*pins)[1].line, 3);
    EXPECT_TRUE(io::validate_pins(*pins, polylines(), "PINS.csv").ok());
}

TEST(PinsCsv, HeaderOnlyPinsNothing)
{
    const auto pins = parse("polyline_id,vertex,nx,ny,nz\n");
    ASSERT_TRUE(pins.ok()) << pins.status().to_string();
    EXPECT_TRUE(pins->empty());
}

TEST(PinsCsv, FileErrorsNameFileAndLine)
{
    EXPECT_EQ(parse_message("polyline_id,vertex,x,y,z\n"), "PINS.csv:1: header must be 'polyline_id,vertex,nx,ny,nz'");
    EXPECT_EQ(parse_message("polyline_id,vertex,nx,ny,nz\n1,0,0,1\n"), "PINS.csv:2: expected 5 fields, got 4");
    EXPECT_EQ(parse_message("polyline_id,vertex,nx,ny,nz\n1,0.5,0,0,1\n"),
              "PINS.csv:2: vertex is not an integer: '0.5'");
    EXPECT_EQ(parse_message("polyline_id,vertex,nx,ny,nz\n1,-1,0,0,1\n"), "PINS.csv:2: vertex is negative: -1");
    EXPECT_EQ(parse_message("polyline_id,vertex,nx,ny,nz\n1,0,0,up,1\n"), "PINS.csv:2: ny is not a number: 'up'");
    EXPECT_EQ(parse_message("polyline_id,vertex,nx,ny,nz\n1,0,0,0,nan\n"), "PINS.csv:2: normal is not finite");
    EXPECT_EQ(parse_message("polyline_id,vertex,nx,ny,nz\n1,0,0,0,1\n2,1,1,0,0\n1,0,0,1,0\n"),
              "PINS.csv:4: polyline 1 vertex 0 is pinned twice (also on line 2)");
}

TEST(PinsCsv, ValidationAgainstThePolylines)
{
    const std::string header = "polyline_id,vertex,nx,ny,nz\n";
    EXPECT_EQ(validate_message(header + "1,0,0,0,1\n9,0,0,0,1\n"), "PINS.csv:3: unknown polyline 9");
    EXPECT_EQ(validate_message(header + "1,4,0,0,1\n"),
              "PINS.csv:2: vertex 4 is out of range: polyline 1 has 4 vertices");
    EXPECT_EQ(validate_message(header + "2,3,0,0,1\n"),
              "PINS.csv:2: vertex 3 is out of range: polyline 2 has 3 vertices");
    EXPECT_EQ(validate_message(header + "1,3,0,0,1\n"),
              "PINS.csv:2: vertex 3 is the last of open polyline 1: it starts no segment");
    EXPECT_EQ(validate_message(header + "2,2,0,0,1\n"), "") << "the closing segment of a closed polyline";
    EXPECT_EQ(validate_message(header + "1,0,0,0,0\n"), "PINS.csv:2: normal is zero");
    EXPECT_EQ(validate_message(header + "1,0,0,0,-0\n"), "PINS.csv:2: normal is zero");

    // Records built in memory (line 0) are checked as well.
    io::PinRecord pin;
    pin.polyline_id = 1;
    pin.normal = {std::numeric_limits<double>::infinity(), 0, 0};
    const Status status = io::validate_pins(std::vector{pin}, polylines(), "app pins");
    EXPECT_EQ(status.code(), Errc::parse);
    EXPECT_EQ(status.message(), "app pins: normal is not finite");
}

TEST(PinsCsv, RoundTripIsExact)
{
    io::PinRecord a;
    a.polyline_id = 7;
    a.vertex = 3;
    a.normal = {0.1, -0.7071067811865476, 1e-300};
    io::PinRecord b;
    b.polyline_id = -2;
    b.vertex = 0;
    b.normal = {0, 0, -1};
    const std::vector<io::PinRecord> written = {a, b};
    const auto path = (testing::scratch_dir("pins_csv_round_trip") / "PINS.csv").string();
    ASSERT_TRUE(io::write_pins_csv(path, written).ok());
    const auto read = io::read_pins_csv(path);
    ASSERT_TRUE(read.ok()) << read.status().to_string();
    ASSERT_EQ(read->size(), 2u);
    for (size_t i = 0; i < written.size(); ++i) {
        EXPECT_EQ((*read)[i].polyline_id, written[i].polyline_id);
        EXPECT_EQ((*read)[i].vertex, written[i].vertex);
        EXPECT_EQ((*read)[i].normal, written[i].normal);
        EXPECT_EQ((*read)[i].line, static_cast<int64_t>(i) + 2);
    }
    EXPECT_EQ(io::format_pins_csv(std::vector{a, a}).status().code(), Errc::invalid_argument);
    a.vertex = -1;
    EXPECT_EQ(io::format_pins_csv(std::vector{a}).status().code(), Errc::invalid_argument);
}

}  // namespace
}  // namespace contour
