// The demo end to end on a small field campaign: photos of three drifts
// through the folded vein, then the whole pipeline on them.
#include "contour/demo/field_run.hpp"
#include "contour/demo/sketch_photos.hpp"
#include "contour/demo/truth_error.hpp"
#include "contour/image_io.hpp"
#include "contour/io/polyline_csv.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_file.hpp"
#include "contour/synth/bodies.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "../core/test_support.hpp"

namespace contour {
namespace {

// Within 5 m of a contact vertex: where the drifts went.
bool near_data(const Vec3& v, const std::vector<Polyline3>& contacts)
{
    for (const Polyline3& line : contacts)
        for (const Vec3& p : line.points)
            if ((p - v).squaredNorm() < 25.0) return true;
    return false;
}

// One run serves every check: photographing and modelling take seconds.
TEST(FieldRun, ThreeDriftsOfPhotosBecomeAWatertightModelOnTheTrueContact)
{
    const auto body = synth::make_folded_vein().value();
    const std::filesystem::path dir = testing::scratch_dir("demo_field_run");
    demo::SketchPhotoOptions photos;
    photos.max_drifts = 3;
    const auto set = demo::write_sketch_photos(*body, (dir / "photos").string(), photos);
    ASSERT_TRUE(set.ok()) << set.status().to_string();
    demo::FieldRunOptions options;
    options.photos_dir = (dir / "photos").string();
    options.out_dir = (dir / "out").string();
    options.geologist = [&body](const Vec3& point, const Vec3& normal) {
        return body->value(point + 0.5 * normal) > body->value(point - 0.5 * normal);
    };
    const auto run = demo::run_field_pipeline(options);
    ASSERT_TRUE(run.ok()) << run.status().to_string();

    // Every photo read; its outline set aside; the contacts kept.
    EXPECT_EQ(set->stations.size(), 3u);
    EXPECT_GE(set->sketches, 6);
    EXPECT_EQ(run->sketches, set->sketches);
    EXPECT_GE(run->outline_lines, set->sketches);
    double kept_length = 0.0, worst = 0.0;
    for (const Polyline3& line : run->contacts) {
        EXPECT_EQ(line.kind, LineKind::contact);
        kept_length += line.length();
        for (const Vec3& p : line.points) worst = std::max(worst, synth::distance_to_surface(*body, p));
    }
    // Arcs shorter than the stub limit at window corners go; the rest is traced (94 %).
    EXPECT_GT(kept_length, 0.90 * set->contact_length_m);
    EXPECT_LT(kept_length, 1.05 * set->contact_length_m);
    // 5 cm of hand wobble, drawn, photographed at an angle and traced back: on the true contact
    // (0.15 m at worst).
    EXPECT_LT(worst, 0.25);

    // The files, read back.
    for (const char* name : {"P.csv", "PINS.csv", "N.csv", "orebody.ply", "orebody.obj", "orebody.png"})
        EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / name)) << name;
    const auto p = io::read_polylines_csv((dir / "out" / "P.csv").string());
    ASSERT_TRUE(p.ok()) << p.status().to_string();
    EXPECT_EQ(p->size(), run->contacts.size());
    const auto ply = load_mesh((dir / "out" / "orebody.ply").string());
    ASSERT_TRUE(ply.ok()) << ply.status().to_string();
    EXPECT_EQ(ply->triangles.size(), run->mesh.triangles.size());

    // The pins: suggestions were there to answer.
    EXPECT_GE(run->pins.size(), 1u);
    EXPECT_LE(run->pins.size(), 4u);
    EXPECT_GT(run->normal_stats.nodes, 0);

    // The mesh: closed, outward, and near the truth where the drifts went
    // (three drifts at the vein's lower tip: the model between them is a guess).
    const auto report = check_mesh(run->mesh);
    ASSERT_TRUE(report.ok());
    EXPECT_TRUE(report->outward());
    double sum = 0.0;
    size_t near = 0;
    for (size_t k = 0; k < run->mesh.vertices.size(); ++k) {
        const Vec3 v = run->mesh.absolute(k);
        if (!near_data(v, run->contacts)) continue;
        const double d = synth::distance_to_surface(*body, v);
        sum += d * d;
        ++near;
    }
    ASSERT_GT(near, 100u);
    EXPECT_LT(std::sqrt(sum / static_cast<double>(near)), 1.0);

    // The picture: the model in it, on a background.
    const auto png = load_image((dir / "out" / "orebody.png").string());
    ASSERT_TRUE(png.ok()) << png.status().to_string();
    int64_t lit = 0;
    for (int32_t y = 0; y < png->height(); ++y)
        for (int32_t x = 0; x < png->width(); ++x)
            if (png->view().row(y)[3 * x + 2] > 45) ++lit;
    const double share = static_cast<double>(lit) / (static_cast<double>(png->width()) * png->height());
    EXPECT_GT(share, 0.05);
    EXPECT_LT(share, 0.9);
}

TEST(FieldRun, AFolderWithoutSketchesIsAnError)
{
    const std::filesystem::path dir = testing::scratch_dir("demo_field_run_empty");
    demo::FieldRunOptions options;
    options.photos_dir = dir.string();
    options.out_dir = (dir / "out").string();
    EXPECT_EQ(demo::run_field_pipeline(options).status().code(), Errc::degenerate);
    options.photos_dir = (dir / "missing").string();
    EXPECT_EQ(demo::run_field_pipeline(options).status().code(), Errc::io);
}

}  // namespace
}  // namespace contour
