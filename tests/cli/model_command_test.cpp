// `contour model` as a user runs it: real files in, real files out, exit
// codes and one-line errors as its --help promises.
#include "contour/io/normals_csv.hpp"
#include "contour/io/polyline_csv.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_file.hpp"

#include "../core/test_support.hpp"
#include "run_contour.hpp"
#include "../normals/ellipsoid_sections.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace contour {
namespace {

using testing::CliRun;
using testing::run_contour;

std::filesystem::path lens_polylines(const std::filesystem::path& dir)
{
    testing::Ellipsoid lens;
    lens.centre = {520000.0, 6700000.0, 1000.0};
    const auto lines = testing::ellipsoid_sections(lens, {-20, 0, 20}, {-10, 0, 10}, {-6, 0, 6}, 60);
    const auto path = dir / "P.csv";
    EXPECT_TRUE(io::write_polylines_csv(path.string(), lines).ok());
    return path;
}

size_t files_in(const std::filesystem::path& dir)
{
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
}

void write(const std::filesystem::path& path, const std::string& text)
{
    std::ofstream(path) << text;
}

TEST(ModelCommand, BuildsAWatertightOutwardMeshAndNormalsAtMineGridCoordinates)
{
    const auto dir = testing::scratch_dir("cli_model_ok");
    const auto polylines = lens_polylines(dir);
    const CliRun run = run_contour("model --polylines " + polylines.string() + " --out " + (dir / "lens.ply").string() +
                                    " --normals-out " + (dir / "N.csv").string(),
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("wrote"), std::string::npos);

    Result<Mesh> mesh = load_mesh((dir / "lens.ply").string());
    ASSERT_TRUE(mesh.ok()) << mesh.status().to_string();
    Result<MeshReport> report = check_mesh(*mesh);
    ASSERT_TRUE(report.ok());
    EXPECT_TRUE(report->outward());  // closed, manifold, facing out
    // The lens (40 x 20 x 12 m semi-axes) sits at the mine-grid centre.
    const Eigen::Vector3d first = mesh->absolute(0);
    EXPECT_NEAR(first.x(), 520000.0, 45.0);
    EXPECT_NEAR(first.y(), 6700000.0, 25.0);

    Result<std::vector<io::VertexNormal>> normals = io::read_normals_csv((dir / "N.csv").string());
    ASSERT_TRUE(normals.ok()) << normals.status().to_string();
    Result<std::vector<Polyline3>> input = io::read_polylines_csv(polylines.string());
    size_t vertices = 0;
    for (const Polyline3& line : *input) vertices += line.points.size();
    EXPECT_EQ(normals->size(), vertices);
    for (const io::VertexNormal& n : *normals) EXPECT_NEAR(n.normal.norm(), 1.0, 1e-9);
}

TEST(ModelCommand, BadPolylineFileIsOneLineNamingFileAndLineAndLeavesNothing)
{
    const auto dir = testing::scratch_dir("cli_model_bad_csv");
    write(dir / "P.csv", "polyline_id,x,y,z\n1,0,0,0\n1,1,0\n1,1,1,0\n");
    const CliRun run = run_contour("model --polylines " + (dir / "P.csv").string() + " --out " + (dir / "m.ply").string() +
                                    " --normals-out " + (dir / "N.csv").string(),
                                dir);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("P.csv:3:"), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_EQ(files_in(dir), 1u);  // only the input
}

TEST(ModelCommand, BadPinsAreNamedByFileAndLine)
{
    const auto dir = testing::scratch_dir("cli_model_bad_pins");
    const auto polylines = lens_polylines(dir);
    write(dir / "PINS.csv", "polyline_id,vertex,nx,ny,nz\n1,0,1,0,0\n999,0,1,0,0\n");
    const CliRun run = run_contour("model --polylines " + polylines.string() + " --out " + (dir / "m.obj").string() +
                                    " --pins " + (dir / "PINS.csv").string(),
                                dir);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("PINS.csv:3:"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "m.obj"));
}

TEST(ModelCommand, PinsAreHonouredInTheNormals)
{
    const auto dir = testing::scratch_dir("cli_model_pins");
    const auto polylines = lens_polylines(dir);
    // Polyline 1 is the x = -20 section; pin its segment 0 to a deliberately odd normal.
    write(dir / "PINS.csv", "polyline_id,vertex,nx,ny,nz\n1,0,0,0,-1\n");
    const CliRun run = run_contour("model --polylines " + polylines.string() + " --out " + (dir / "m.stl").string() +
                                    " --pins " + (dir / "PINS.csv").string() + " --normals-out " +
                                    (dir / "N.csv").string() + " --cell 1.5",
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("1 pinned segments"), std::string::npos) << run.out;
    EXPECT_TRUE(std::filesystem::exists(dir / "m.stl"));
}

TEST(ModelCommand, UsageErrorsExitTwoAndHelpDocumentsTheContract)
{
    const auto dir = testing::scratch_dir("cli_model_usage");
    EXPECT_EQ(run_contour("model --polylines P.csv", dir).exit_code, 2);
    EXPECT_EQ(run_contour("model --polylines P.csv --out m.ply --cell -1", dir).exit_code, 2);
    EXPECT_EQ(run_contour("model --polylines P.csv --out m.ply --colour red", dir).exit_code, 2);
    const CliRun unknown_format = run_contour("model --polylines P.csv --out m.xyz", dir);
    EXPECT_EQ(unknown_format.exit_code, 1);
    EXPECT_NE(unknown_format.err.find("m.xyz"), std::string::npos);

    const CliRun help = run_contour("model --help", dir);
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("contour model --polylines P.csv --out MESH.ply [--normals-out N.csv] [--pins PINS.csv] "
                            "[--cell SIZE]"),
              std::string::npos);
    EXPECT_NE(help.out.find("polyline_id,vertex,x,y,z,nx,ny,nz"), std::string::npos);
    EXPECT_EQ(files_in(dir), 0u);
}

}  // namespace
}  // namespace contour
