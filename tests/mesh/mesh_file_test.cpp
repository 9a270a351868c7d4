#include "contour/mesh/mesh_file.hpp"

#include "contour/atomic_file.hpp"
#include "contour/mesh/dxf.hpp"
#include "contour/mesh/marching_cubes.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/obj.hpp"
#include "contour/mesh/ply.hpp"
#include "contour/mesh/stl.hpp"
#include "contour/mesh/surpac.hpp"

#include "../core/test_support.hpp"
#include "analytic_fields.hpp"
#include "mesh_test_shapes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <random>

namespace contour {
namespace {

// A lens at mine-grid coordinates with centimetre-irregular offsets and normals.
const Mesh& lens()
{
    static const Mesh mesh = [] {
        const testing::EllipsoidField field(testing::mine_centre + Vec3(0.123456, 0.987654, 0.5), Vec3(30, 12, 6));
        MarchingCubesOptions options;
        options.cell_size = 1.1;
        return marching_cubes(field, options).value();
    }();
    return mesh;
}

const char* extensions[] = {".ply", ".obj", ".stl", ".dxf", ".dtm"};

// Same triangles in the same order, corners within `tolerance` metres (absolute coordinates).
void expect_same_surface(const Mesh& a, const Mesh& b, double tolerance, const std::string& what)
{
    ASSERT_EQ(a.triangles.size(), b.triangles.size()) << what;
    double worst = 0;
    for (size_t t = 0; t < a.triangles.size(); ++t)
        for (size_t k = 0; k < 3; ++k)
            worst = std::max(worst, (a.absolute(a.triangles[t][k]) - b.absolute(b.triangles[t][k])).norm());
    EXPECT_LE(worst, tolerance) << what;
}

TEST(MeshFile, EveryFormatRoundTripsMineGridCoordinatesToTheCentimetre)
{
    const auto dir = testing::scratch_dir("mesh_file_round_trip");
    for (const char* extension : extensions) {
        const std::string path = (dir / (std::string("lens") + extension)).string();
        ASSERT_TRUE(save_mesh(path, lens()).ok()) << extension;
        const Result<Mesh> back = load_mesh(path);
        ASSERT_TRUE(back.ok()) << back.status().to_string();
        // Text formats keep every double; float formats keep well under a centimetre.
        const bool text = std::string(extension) != ".ply" && std::string(extension) != ".stl";
        expect_same_surface(lens(), *back, text ? 1e-6 : 1e-3, extension);
        EXPECT_EQ(back->vertices.size(), lens().vertices.size()) << extension;
        EXPECT_TRUE(is_outward(*back)) << extension;
        for (const Vec3& v : back->vertices) EXPECT_LT(v.norm(), 100) << extension;  // relative, small
    }
    // PLY and OBJ carry the normals.
    for (const char* extension : {".ply", ".obj"}) {
        const Result<Mesh> back = load_mesh((dir / (std::string("lens") + extension)).string());
        ASSERT_TRUE(back.ok());
        ASSERT_EQ(back->normals.size(), lens().normals.size()) << extension;
        for (size_t v = 0; v < back->normals.size(); ++v) EXPECT_LT((back->normals[v] - lens().normals[v]).norm(), 1e-6f);
    }
}

// A mesh stored with a zero origin and absolute vertices must still come out of the float
// formats to the centimetre: they re-base before converting to float.
TEST(MeshFile, FloatFormatsRebaseAbsoluteVertices)
{
    Mesh absolute = lens();
    for (Vec3& v : absolute.vertices) v += absolute.origin;
    absolute.origin = Vec3::Zero();
    for (const char* extension : {".ply", ".stl"}) {
        Result<std::string> bytes = std::string(extension) == ".ply" ? encode_ply(absolute) : encode_stl(absolute);
        ASSERT_TRUE(bytes.ok());
        const Result<Mesh> back = std::string(extension) == ".ply" ? decode_ply(*bytes, "a.ply") : decode_stl(*bytes, "a.stl");
        ASSERT_TRUE(back.ok()) << back.status().to_string();
        expect_same_surface(absolute, *back, 1e-3, extension);
    }
}

TEST(MeshFile, FloatFormatsRefuseAMeshBeyondTheirRange)
{
    // What a PLY reader accepts (double coordinates) may lie farther apart than floats reach: the
    // float writers refuse it by name instead of writing a file whose coordinates read back as inf.
    Mesh wide = lens();
    wide.vertices[3] = Vec3(0, 0, 1e243);
    for (const char* format : {"PLY", "STL"}) {
        const Result<std::string> bytes = std::string(format) == "PLY" ? encode_ply(wide) : encode_stl(wide);
        ASSERT_FALSE(bytes.ok()) << format;
        EXPECT_EQ(bytes.status().code(), Errc::invalid_argument);
        EXPECT_NE(bytes.status().message().find("vertex"), std::string::npos) << bytes.status().message();
    }
}

TEST(MeshFile, ExtensionChoosesTheFormat)
{
    EXPECT_EQ(*mesh_format_from_path("a/b/Model.PLY"), MeshFormat::ply);
    EXPECT_EQ(*mesh_format_from_path("x.dtm"), MeshFormat::surpac_dtm);
    const Result<MeshFormat> unknown = mesh_format_from_path("dir.v2/mesh");
    EXPECT_EQ(unknown.status().code(), Errc::invalid_argument);
    EXPECT_EQ(save_mesh("/tmp/whatever.vtk", lens()).code(), Errc::invalid_argument);

    const auto dir = testing::scratch_dir("mesh_file_surpac_pair");
    ASSERT_TRUE(save_mesh((dir / "body.dtm").string(), testing::cube_mesh()).ok());
    EXPECT_TRUE(std::filesystem::exists(dir / "body.str"));
    const Result<std::string> dtm = read_file((dir / "body.dtm").string());
    ASSERT_TRUE(dtm.ok());
    EXPECT_EQ(dtm->substr(0, 9), "body.str,");
    const Result<std::string> str = read_file((dir / "body.str").string());
    ASSERT_TRUE(str.ok());
    EXPECT_NE(str->find("\n1, 0, 0, 0,\n"), std::string::npos);
    EXPECT_NE(str->find("\n0, 0.000, 0.000, 0.000,\n0, 0.000, 0.000, 0.000, END\n"), std::string::npos);
}

TEST(MeshFile, SurpacWritesNorthingBeforeEasting)
{
    Mesh m = testing::tetrahedron_mesh();
    m.origin = Vec3(520000.5, 6700000.25, 1000);
    const Result<SurpacFiles> files = encode_surpac(m, "t.str");
    ASSERT_TRUE(files.ok());
    EXPECT_NE(files->str.find("\n1, 6700000.25, 520000.5, 1000,\n"), std::string::npos) << files->str;
    EXPECT_NE(files->dtm.find("\n1, 1, 3, 2,\n"), std::string::npos) << files->dtm;
}

TEST(MeshFile, FailedWritesLeaveNothingBehind)
{
    const auto dir = testing::scratch_dir("mesh_file_fail");
    for (const char* extension : extensions) {
        EXPECT_EQ(save_mesh((dir / "missing" / (std::string("m") + extension)).string(), lens()).code(), Errc::io);
        Mesh broken = testing::cube_mesh();
        broken.triangles.push_back({0, 1, 99});
        EXPECT_EQ(save_mesh((dir / (std::string("broken") + extension)).string(), broken).code(), Errc::invalid_argument);
    }
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

struct BadInput {
    const char* what;
    std::string bytes;
    Errc code;
    const char* message;  // a part of the message
};

void expect_refused(const std::function<Result<Mesh>(std::string_view, const std::string&)>& decode,
                    const std::string& name, const BadInput& bad)
{
    const Result<Mesh> result = decode(bad.bytes, name);
    ASSERT_FALSE(result.ok()) << bad.what;
    EXPECT_EQ(result.status().code(), bad.code) << bad.what << ": " << result.status().message();
    EXPECT_NE(result.status().message().find(bad.message), std::string::npos) << bad.what << ": " << result.status().message();
    EXPECT_EQ(result.status().message().rfind(name, 0), 0u) << "names the file: " << result.status().message();
    EXPECT_EQ(result.status().message().find('\n'), std::string::npos) << "one line: " << result.status().message();
}

TEST(MeshFile, PlyReaderRejectsBadInputNamingTheLine)
{
    const std::string good = *encode_ply(testing::cube_mesh());
    const size_t body = good.find("end_header\n") + 11;
    const BadInput cases[] = {
        {"not ply", "PLY\n", Errc::parse, "m.ply:1: not a PLY file"},
        {"ascii", "ply\nformat ascii 1.0\nend_header\n", Errc::unsupported, "m.ply:2: PLY format 'ascii'"},
        {"no end", "ply\nformat binary_little_endian 1.0\n", Errc::parse, "no 'end_header'"},
        {"bad count", "ply\nformat binary_little_endian 1.0\nelement vertex -3\nend_header\n", Errc::parse, "m.ply:3:"},
        {"huge count", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                       "property float z\nend_header\n",
         Errc::parse, "m.ply:3: element 'vertex' claims 4000000000 entries"},
        {"bad type", "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty quad x\nend_header\n", Errc::parse,
         "m.ply:4: unknown property type 'quad'"},
        {"element twice", "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nelement vertex 0\nend_header\n",
         Errc::parse, "m.ply:5: element 'vertex' declared twice"},
        {"counts beyond the data", good.substr(0, body + 40), Errc::parse, "m.ply:5: element 'vertex' claims 8 entries"},
        {"truncated", good.substr(0, good.size() - 5), Errc::parse, "m.ply: byte"},
        {"index out of range", good.substr(0, good.size() - 4) + std::string("\x63\0\0\0", 4), Errc::parse,
         "refers to vertex 99 of 8"},
    };
    for (const BadInput& bad : cases) expect_refused(decode_ply, "m.ply", bad);
}

TEST(MeshFile, ObjReaderRejectsBadInputNamingTheLine)
{
    const BadInput cases[] = {
        {"few coordinates", "v 1 2 3\nv 1 2\n", Errc::parse, "m.obj:2: expected 3 coordinates"},
        {"not a number", "# x\nv 1 2 3\nv 1 abc 3\n", Errc::parse, "m.obj:3: not a finite number: 'abc'"},
        {"nan", "v 1 nan 3\n", Errc::parse, "m.obj:1:"},
        {"bad index", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", Errc::parse, "m.obj:4: bad vertex reference '4'"},
        {"zero index", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", Errc::parse, "m.obj:4:"},
        {"two vertices", "v 0 0 0\nv 1 0 0\nf 1 2\n", Errc::parse, "m.obj:3: a face needs at least 3"},
    };
    for (const BadInput& bad : cases) expect_refused(decode_obj, "m.obj", bad);
    // Negative indices and v/t/n forms are read.
    const Result<Mesh> ok = decode_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf -3/1/1 -2/1/1 -1/1/1\n", "m.obj");
    ASSERT_TRUE(ok.ok()) << ok.status().to_string();
    EXPECT_EQ(ok->triangles.size(), 1u);
    EXPECT_EQ(ok->normals.size(), 3u);
}

TEST(MeshFile, StlReaderRejectsBadInput)
{
    const std::string good = *encode_stl(testing::cube_mesh());
    std::string nan = good;
    for (size_t b = 84 + 12; b < 84 + 16; ++b) nan[b] = static_cast<char>(0xFF);
    const BadInput cases[] = {
        {"short", "abc", Errc::parse, "m.stl: shorter than an STL header"},
        {"ascii", "solid cube\n facet normal 0 0 1\n", Errc::unsupported, "ASCII STL"},
        {"truncated", good.substr(0, good.size() - 10), Errc::parse, "m.stl: byte 80: claims 12 triangles, the file holds 11"},
        {"nan", nan, Errc::parse, "m.stl: byte 84: triangle 0 has a non-finite corner"},
    };
    for (const BadInput& bad : cases) expect_refused(decode_stl, "m.stl", bad);
}

TEST(MeshFile, DxfReaderRejectsBadInputNamingTheLine)
{
    const std::string face = "0\nSECTION\n2\nENTITIES\n0\n3DFACE\n8\nL\n10\n0\n20\n0\n30\n0\n11\n1\n21\n0\n31\n0\n";
    const BadInput cases[] = {
        {"code", "0\nSECTION\nX\nENTITIES\n", Errc::parse, "m.dxf:3: group code is not an integer: 'X'"},
        {"no value", "0\nSECTION\n2\n", Errc::parse, "m.dxf:3: group code without a value"},
        {"no eof", "0\nSECTION\n2\nENTITIES\n0\nENDSEC\n", Errc::parse, "ends without '0 EOF'"},
        {"bad coordinate", "0\nSECTION\n2\nENTITIES\n0\n3DFACE\n10\n1e999\n", Errc::parse, "m.dxf:8: coordinate is not a finite"},
        {"missing corner", face + "0\nENDSEC\n0\nEOF\n", Errc::parse, "m.dxf:5: 3DFACE without corner 3"},
    };
    for (const BadInput& bad : cases) expect_refused(decode_dxf, "m.dxf", bad);
}

TEST(MeshFile, SurpacReaderRejectsBadInputNamingTheLine)
{
    const SurpacFiles good = *encode_surpac(testing::tetrahedron_mesh(), "t.str");
    const auto decode_with_str = [&good](std::string_view dtm, const std::string& name) {
        return decode_surpac(good.str, "t.str", dtm, name);
    };
    const auto decode_with_dtm = [&good](std::string_view str, const std::string& name) {
        return decode_surpac(str, name, good.dtm, "t.dtm");
    };
    const std::string head = "t.str,1-Jan-25,,\n0, 0.000, 0.000, 0.000, END\nOBJECT, 1,\nTRISOLATION, 1, neighbours=no,validated=true,closed=yes\n";
    const BadInput dtm_cases[] = {
        {"index", head + "1, 1, 2, 9,\nEND\n", Errc::parse, "t.dtm:5: point '9' is not in 1..4"},
        {"fields", head + "1, 1, 2,\nEND\n", Errc::parse, "t.dtm:5: expected 'id, a, b, c'"},
        {"no end", head + "1, 1, 2, 3,\n", Errc::parse, "t.dtm: no END line"},
    };
    for (const BadInput& bad : dtm_cases) expect_refused(decode_with_str, "t.dtm", bad);
    const BadInput str_cases[] = {
        {"number", "t,1-Jan-25,,\n0, 0, 0, 0, 0, 0, 0\n1, 2, x, 3,\n0, 0, 0, 0, END\n", Errc::parse, "t.str:3: coordinate"},
        {"fields", "t,1-Jan-25,,\n1, 2, 3\n", Errc::parse, "t.str:2: expected 'string, Y, X, Z'"},
        {"no end", "t,1-Jan-25,,\n1, 2, 3, 4,\n", Errc::parse, "t.str: no end record"},
    };
    for (const BadInput& bad : str_cases) expect_refused(decode_with_dtm, "t.str", bad);

    // A header may not send the reader outside the DTM's directory.
    const auto dir = testing::scratch_dir("mesh_file_surpac_escape");
    const std::string path = (dir / "evil.dtm").string();
    ASSERT_TRUE(write_file_atomically(path, std::string_view("../../etc/passwd,x,,\nEND\n")).ok());
    const Result<Mesh> evil = read_surpac_dtm(path);
    EXPECT_EQ(evil.status().code(), Errc::parse);
    EXPECT_NE(evil.status().message().find(":1: the header does not name a string file"), std::string::npos);
}

// Random damage to valid files: every reader answers with a mesh or a one-line error, never
// a crash (run under ASan + UBSan too).
TEST(MeshFile, ReadersSurviveRandomMutations)
{
    const Mesh small = testing::cube_mesh(Vec3(520000, 6700000, 1000));
    const SurpacFiles surpac = *encode_surpac(small, "c.str");
    struct Target {
        const char* name;
        std::string bytes;
        std::function<Result<Mesh>(std::string_view)> decode;
    };
    const Target targets[] = {
        {"ply", *encode_ply(small), [](std::string_view b) { return decode_ply(b, "m.ply"); }},
        {"obj", *encode_obj(small), [](std::string_view b) { return decode_obj(b, "m.obj"); }},
        {"stl", *encode_stl(small), [](std::string_view b) { return decode_stl(b, "m.stl"); }},
        {"dxf", *encode_dxf(small), [](std::string_view b) { return decode_dxf(b, "m.dxf"); }},
        {"dtm", surpac.dtm, [&surpac](std::string_view b) { return decode_surpac(surpac.str, "c.str", b, "c.dtm"); }},
        {"str", surpac.str, [&surpac](std::string_view b) { return decode_surpac(b, "c.str", surpac.dtm, "c.dtm"); }},
    };
    std::mt19937_64 rng(42);
    const char interesting[] = {'\0', '\n', '\r', ',', '-', '9', 'e', '/', ' ', '\xFF', '\x7F'};
    for (const Target& target : targets) {
        int accepted = 0;
        for (int trial = 0; trial < 1500; ++trial) {
            std::string bytes = target.bytes;
            const int edits = 1 + static_cast<int>(rng() % 4);
            for (int e = 0; e < edits && !bytes.empty(); ++e) {
                const size_t at = rng() % bytes.size();
                switch (rng() % 5) {
                    case 0: bytes[at] = static_cast<char>(rng()); break;
                    case 1: bytes[at] = interesting[rng() % sizeof interesting]; break;
                    case 2: bytes.erase(at, 1 + rng() % 8); break;
                    case 3: bytes.insert(at, 1, interesting[rng() % sizeof interesting]); break;
                    case 4: bytes.resize(at); break;
                }
            }
            const Result<Mesh> result = target.decode(bytes);
            if (result.ok()) {
                ++accepted;
                EXPECT_TRUE(validate_mesh(*result).ok()) << target.name;
            } else {
                EXPECT_EQ(result.status().message().find('\n'), std::string::npos) << target.name;
                EXPECT_FALSE(result.status().message().empty()) << target.name;
            }
        }
        EXPECT_LT(accepted, 1500) << target.name;
    }
}

}  // namespace
}  // namespace contour
