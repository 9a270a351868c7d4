#include "contour/io/normals_csv.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace contour {
namespace {

std::string parse_message(std::string_view text)
{
    return io::parse_normals_csv(text, "N.csv").status().message();
}

TEST(NormalsCsv, OneRowPerVertexAndExactRoundTrip)
{
    Polyline3 open;
    open.id = 3;
    open.points = {{520000.123456789, 6700000.987654321, 1000.5}, {520001, 6700001, 1001}};
    Polyline3 closed;
    closed.id = 8;
    closed.closed = true;
    closed.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const std::vector<Polyline3> polylines = {open, closed};
    const std::vector<std::vector<Vec3>> normals = {
        {{0, 0, 1}, {0.6, 0.8, 0}},
        {{-1, 0, 0}, {0, -1, 0}, {0.5773502691896258, 0.5773502691896258, 0.5773502691896258}}};

    const auto path = (testing::scratch_dir("normals_csv_round_trip") / "N.csv").string();
    ASSERT_TRUE(io::write_normals_csv(path, polylines, normals).ok());
    const auto rows = io::read_normals_csv(path);
    ASSERT_TRUE(rows.ok()) << rows.status().to_string();
    ASSERT_EQ(rows->size(), 5u) << "a closed polyline's first vertex is not written twice";
    size_t row = 0;
    for (size_t i = 0; i < polylines.size(); ++i) {
        for (size_t j = 0; j < polylines[i].points.size(); ++j, ++row) {
            EXPECT_EQ((*rows)[row].polyline_id, polylines[i].id);
            EXPECT_EQ((*rows)[row].vertex, static_cast<int64_t>(j));
            EXPECT_EQ((*rows)[row].position, polylines[i].points[j]);
            EXPECT_EQ((*rows)[row].normal, normals[i][j]);
        }
    }
}

TEST(NormalsCsv, WriterRefusesMismatchedOrNonFiniteInput)
{
    Polyline3 line;
    line.id = 1;
    line.points = {{0, 0, 0}, {1, 0, 0}};
    const std::vector<Polyline3> polylines = {line};
    const std::vector<std::vector<Vec3>> none;
    const std::vector<std::vector<Vec3>> one_short = {{{0, 0, 1}}};
    const std::vector<std::vector<Vec3>> not_finite = {{{0, 0, 1}, {0, std::numeric_limits<double>::quiet_NaN(), 1}}};
    EXPECT_EQ(io::format_normals_csv(polylines, none).status().code(), Errc::invalid_argument);
    EXPECT_EQ(io::format_normals_csv(polylines, one_short).status().code(), Errc::invalid_argument);
    EXPECT_EQ(io::format_normals_csv(polylines, not_finite).status().code(), Errc::invalid_argument);
}

TEST(NormalsCsv, ReaderChecksLayout)
{
    const std::string header = "polyline_id,vertex,x,y,z,nx,ny,nz\n";
    EXPECT_EQ(parse_message("polyline_id,vertex,x,y,z\n"),
              "N.csv:1: header must be 'polyline_id,vertex,x,y,z,nx,ny,nz'");
    EXPECT_EQ(parse_message(header + "1,0,0,0,0,0,0\n"), "N.csv:2: expected 8 fields, got 7");
    EXPECT_EQ(parse_message(header + "1,1,0,0,0,0,0,1\n"), "N.csv:2: expected vertex 0 of polyline 1, got 1");
    EXPECT_EQ(parse_message(header + "1,0,0,0,0,0,0,1\n1,2,0,0,0,0,0,1\n"),
              "N.csv:3: expected vertex 1 of polyline 1, got 2");
    EXPECT_EQ(parse_message(header + "1,0,0,0,0,0,0,1\n2,0,0,0,0,0,0,1\n1,1,0,0,0,0,0,1\n"),
              "N.csv:4: polyline 1 appears again after other polylines");
    EXPECT_EQ(parse_message(header + "1,0,0,inf,0,0,0,1\n"), "N.csv:2: coordinate is not finite");
    EXPECT_EQ(parse_message(header + "1,0,0,0,0,0,nan,1\n"), "N.csv:2: normal is not finite");
    EXPECT_EQ(parse_message(header + "1,0,0,0,0,0,0,z\n"), "N.csv:2: nz is not a number: 'z'");
    EXPECT_TRUE(io::parse_normals_csv(header, "N.csv").ok()) << "no vertices is a valid, empty file";
}

}  // namespace
}  // namespace contour
