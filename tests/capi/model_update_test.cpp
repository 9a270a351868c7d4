// ct_model_update keeps the implicit function between updates: an update after
// new polylines or pins solves only what changed, and equals a new model of the
// same data (field values at probe points, normals, mesh).
#include "contour.h"

#include "../normals/ellipsoid_sections.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace {

using contour::Polyline3;
using contour::Vec3;
using contour::testing::Ellipsoid;

const Ellipsoid kLens{Vec3(520000.0, 6700000.0, 1000.0), Vec3(40.0, 20.0, 12.0)};

struct ModelDeleter {
    void operator()(ct_model* m) const { ct_model_free(m); }
};
using ModelPtr = std::unique_ptr<ct_model, ModelDeleter>;

// Cross-cuts at the given offsets along the lens, then a long section and three levels: the
// sections through the centre span the lens's box, so that cross-cuts within it leave the frame be.
std::vector<Polyline3> lens_sections(const std::vector<double>& cross_cuts)
{
    return contour::testing::ellipsoid_sections(kLens, cross_cuts, {0.0}, {-6.0, 0.0, 6.0}, 48);
}

ModelPtr model_of(const std::vector<Polyline3>& lines)
{
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    options.cell_fraction = 1.0 / 50.0;  // coarse: quick, also under the sanitizers
    ct_model* raw = nullptr;
    EXPECT_EQ(ct_model_create(&options, &raw), CT_OK) << ct_last_error();
    ModelPtr model(raw);
    for (const Polyline3& line : lines) {
        std::vector<double> xyz;
        for (const Vec3& p : line.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
        EXPECT_EQ(ct_model_add_polyline(raw, line.id, xyz.data(), line.points.size(), 0, line.closed ? 1 : 0), CT_OK)
            << ct_last_error();
    }
    return model;
}

ct_model_stats stats_of(const ct_model* model)
{
    ct_model_stats stats = CT_MODEL_STATS_INIT;
    EXPECT_EQ(ct_model_stats_get(model, &stats), CT_OK) << ct_last_error();
    return stats;
}

// Points on the lens and 1 and 3 m off it on both sides, where the mesh is decided.
std::vector<double> probe_points()
{
    std::vector<double> xyz;
    for (int i = 1; i < 12; ++i)
        for (int j = 0; j < 16; ++j) {
            const double theta = std::numbers::pi * i / 12.0;
            const double phi = 2.0 * std::numbers::pi * j / 16.0;
            const Vec3 unit(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            const Vec3 on = kLens.centre + unit.cwiseProduct(kLens.semi_axes);
            const Vec3 n = kLens.outward_normal(on);
            for (double d : {-3.0, -1.0, 0.0, 1.0, 3.0}) {
                const Vec3 p = on + d * n;
                xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
            }
        }
    return xyz;
}

std::vector<double> values_of(const ct_model* model, const std::vector<double>& xyz)
{
    std::vector<double> values(xyz.size() / 3);
    EXPECT_EQ(ct_model_values(model, xyz.data(), values.size(), 0, values.data()), CT_OK) << ct_last_error();
    return values;
}

// max |a - b| over the probes, relative to max |b|.
double relative_difference(const ct_model* a, const ct_model* b)
{
    const std::vector<double> xyz = probe_points();
    const std::vector<double> fa = values_of(a, xyz), fb = values_of(b, xyz);
    double worst = 0, scale = 0;
    for (size_t i = 0; i < fb.size(); ++i) {
        worst = std::max(worst, std::abs(fa[i] - fb[i]));
        scale = std::max(scale, std::abs(fb[i]));
    }
    EXPECT_GT(scale, 0.5);  // the probes reach 3 m off the surface
    return worst / scale;
}

std::vector<double> normals_of(const ct_model* model, int64_t id)
{
    size_t n = 0;
    EXPECT_EQ(ct_model_vertex_normals(model, id, nullptr, 0, &n), CT_OK);
    std::vector<double> normals(3 * n);
    EXPECT_EQ(ct_model_vertex_normals(model, id, normals.data(), n, &n), CT_OK);
    return normals;
}

size_t triangles_of(const ct_model* model)
{
    ct_mesh* mesh = nullptr;
    EXPECT_EQ(ct_model_mesh(model, &mesh), CT_OK) << ct_last_error();
    size_t vertices = 0, triangles = 0;
    EXPECT_EQ(ct_mesh_counts(mesh, &vertices, &triangles), CT_OK);
    ct_mesh_free(mesh);
    return triangles;
}

// The updated model and a new one of the same polylines (and pins) agree.
void expect_same_model(const ct_model* updated, const ct_model* fresh, const std::vector<Polyline3>& lines)
{
    EXPECT_LT(relative_difference(updated, fresh), 1e-6);
    for (const Polyline3& line : lines) EXPECT_EQ(normals_of(updated, line.id), normals_of(fresh, line.id));
    const auto a = static_cast<double>(triangles_of(updated)), b = static_cast<double>(triangles_of(fresh));
    EXPECT_NEAR(a, b, 0.01 * b);
    EXPECT_EQ(stats_of(updated).constraints, stats_of(fresh).constraints);
}

TEST(ModelUpdate, AddingACrossCutUpdatesInPlaceAndEqualsANewModel)
{
    const auto all = lens_sections({-30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0});
    std::vector<Polyline3> first = all;
    first.erase(first.begin() + 4);  // the cross-cut at +10 m comes later
    ModelPtr model = model_of(first);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    const ct_model_stats built = stats_of(model.get());
    EXPECT_EQ(built.update_incremental, 0);
    EXPECT_EQ(built.cells_moved, 0);  // solved afresh: nothing kept to iterate on
    EXPECT_EQ(built.moved_iterations, 0);
    ASSERT_GT(built.cells, 1) << "the lens should need the partition of unity";

    const Polyline3& added = all[4];
    std::vector<double> xyz;
    for (const Vec3& p : added.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    ASSERT_EQ(ct_model_add_polyline(model.get(), added.id, xyz.data(), added.points.size(), 0, 1), CT_OK);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    const ct_model_stats updated = stats_of(model.get());
    EXPECT_EQ(updated.update_incremental, 1);
    EXPECT_GT(updated.constraints_added, 0);
    EXPECT_GT(updated.cells_reused, 0);
    EXPECT_LT(updated.cells_solved, updated.cells);
    EXPECT_GT(updated.constraints, built.constraints);

    // A new model of the same polylines in the same order (merging near-duplicates follows it).
    std::vector<Polyline3> in_order = first;
    in_order.push_back(added);
    ModelPtr fresh = model_of(in_order);
    ASSERT_EQ(ct_model_update(fresh.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    EXPECT_EQ(stats_of(fresh.get()).update_incremental, 0);
    expect_same_model(model.get(), fresh.get(), in_order);
}

TEST(ModelUpdate, ASectionThatStretchesTheBoxLeavesFarNormalsAndCellsBe)
{
    const auto lines = lens_sections({-30.0, -10.0, 10.0, 30.0});
    ModelPtr model = model_of(lines);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    const std::vector<double> far_before = normals_of(model.get(), lines[0].id);  // the cross-cut at -30 m

    // A cross-cut through the middle drawn 3 % too high and deep: the box grows by 0.7 m.
    Polyline3 stretched = kLens.section(0, 0.0, 48, 100);
    std::vector<double> xyz;
    for (Vec3& p : stretched.points) {
        p.z() = kLens.centre.z() + 1.03 * (p.z() - kLens.centre.z());
        xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    }
    ASSERT_EQ(ct_model_add_polyline(model.get(), stretched.id, xyz.data(), stretched.points.size(), 0, 1), CT_OK);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    const ct_model_stats updated = stats_of(model.get());
    EXPECT_EQ(updated.update_incremental, 1);
    EXPECT_GT(updated.cells_reused, updated.cells / 4);
    const std::vector<double> far_after = normals_of(model.get(), lines[0].id);
    ASSERT_EQ(far_after.size(), far_before.size());
    for (size_t i = 0; i < far_after.size(); ++i) EXPECT_NEAR(far_after[i], far_before[i], 1e-12) << i;

    std::vector<Polyline3> in_order = lines;
    in_order.push_back(stretched);
    ModelPtr fresh = model_of(in_order);
    ASSERT_EQ(ct_model_update(fresh.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    expect_same_model(model.get(), fresh.get(), in_order);
}

TEST(ModelUpdate, APinReestimatesNormalsAndUpdatesInPlace)
{
    const auto lines = lens_sections({-30.0, -10.0, 10.0, 30.0});
    ModelPtr model = model_of(lines);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    // Pin a cross-cut's segment along the true normal, tilted: its neighbours' normals move too.
    const Polyline3& line = lines[1];
    const Vec3 pin = (kLens.outward_normal(line.points[3]) + Vec3(0.4, 0.0, 0.2)).normalized();
    ASSERT_EQ(ct_model_pin(model.get(), line.id, 3, pin.x(), pin.y(), pin.z()), CT_OK) << ct_last_error();
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    const ct_model_stats pinned = stats_of(model.get());
    EXPECT_EQ(pinned.update_incremental, 1);
    EXPECT_EQ(pinned.pinned_segments, 1);
    EXPECT_GT(pinned.constraints_removed, 0);  // the changed normals' off-surface constraints
    // Moved constraints are solved iteratively on kept factors: counted among the bordered cells.
    EXPECT_GT(pinned.cells_moved, 0);
    EXPECT_LE(pinned.cells_moved, pinned.cells_bordered);
    EXPECT_GE(pinned.moved_iterations, pinned.cells_moved);

    ModelPtr fresh = model_of(lines);
    ASSERT_EQ(ct_model_pin(fresh.get(), line.id, 3, pin.x(), pin.y(), pin.z()), CT_OK);
    ASSERT_EQ(ct_model_update(fresh.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    expect_same_model(model.get(), fresh.get(), lines);

    // Unpinned again, it is the first model again.
    ASSERT_EQ(ct_model_unpin(model.get(), line.id, 3), CT_OK);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    EXPECT_EQ(stats_of(model.get()).update_incremental, 1);
    ModelPtr unpinned = model_of(lines);
    ASSERT_EQ(ct_model_update(unpinned.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    expect_same_model(model.get(), unpinned.get(), lines);
}

TEST(ModelUpdate, DataThatMovesTheFrameIsSolvedAfreshAndStillEqualsANewModel)
{
    const auto all = lens_sections({-30.0, -10.0, 10.0, 30.0});
    // Without the sections through the centre the box is smaller: they move the frame.
    const std::vector<Polyline3> cross_cuts(all.begin(), all.begin() + 4);
    ModelPtr model = model_of(cross_cuts);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    for (size_t i = 4; i < all.size(); ++i) {
        std::vector<double> xyz;
        for (const Vec3& p : all[i].points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
        ASSERT_EQ(ct_model_add_polyline(model.get(), all[i].id, xyz.data(), all[i].points.size(), 0, 1), CT_OK);
    }
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    EXPECT_EQ(stats_of(model.get()).update_incremental, 0);
    ModelPtr grown = model_of(all);
    ASSERT_EQ(ct_model_update(grown.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    expect_same_model(model.get(), grown.get(), all);
}

int cancel_while_meshing(void*, const char* stage, double) { return std::string(stage) == "mesh" ? 0 : 1; }

TEST(ModelUpdate, AnUpdateCancelledAfterItsSolveRefusesValuesUntilTheNext)
{
    const auto lines = lens_sections({-30.0, -10.0, 10.0, 30.0});
    ModelPtr model = model_of(lines);
    EXPECT_EQ(ct_model_values(model.get(), nullptr, 0, 0, nullptr), CT_EINVAL);  // never updated
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    const std::vector<double> xyz = probe_points();

    const Polyline3& removed = lines[1];  // a cross-cut within the box: the frame stays
    ASSERT_EQ(ct_model_remove_polyline(model.get(), removed.id), CT_OK);
    EXPECT_EQ(ct_model_update(model.get(), cancel_while_meshing, nullptr), CT_ECANCELLED);
    std::vector<double> values(xyz.size() / 3);
    EXPECT_EQ(ct_model_values(model.get(), xyz.data(), values.size(), 0, values.data()), CT_EINVAL);
    EXPECT_NE(std::string(ct_last_error()).find("ct_model_update"), std::string::npos);
    EXPECT_EQ(stats_of(model.get()).polylines, static_cast<int32_t>(lines.size()));  // the previous result

    // Put back (now last) and updated again: solved in place.
    std::vector<double> back;
    for (const Vec3& p : removed.points) back.insert(back.end(), {p.x(), p.y(), p.z()});
    ASSERT_EQ(ct_model_add_polyline(model.get(), removed.id, back.data(), removed.points.size(), 0, 1), CT_OK);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    EXPECT_EQ(stats_of(model.get()).update_incremental, 1);
    std::vector<Polyline3> in_order = lines;
    in_order.erase(in_order.begin() + 1);
    in_order.push_back(removed);
    ModelPtr fresh = model_of(in_order);
    ASSERT_EQ(ct_model_update(fresh.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    expect_same_model(model.get(), fresh.get(), in_order);
}

TEST(ModelUpdate, ValuesRefuseBadArguments)
{
    ModelPtr model = model_of(lens_sections({-30.0, -10.0, 10.0, 30.0}));
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    double xyz[6] = {kLens.centre.x(), kLens.centre.y(), kLens.centre.z(), 0, 0, NAN};
    double values[2] = {0, 0};
    EXPECT_EQ(ct_model_values(nullptr, xyz, 1, 0, values), CT_EINVAL);
    EXPECT_EQ(ct_model_values(model.get(), nullptr, 1, 0, values), CT_EINVAL);
    EXPECT_EQ(ct_model_values(model.get(), xyz, 1, 0, nullptr), CT_EINVAL);
    EXPECT_EQ(ct_model_values(model.get(), xyz, 1, 2, values), CT_EINVAL);
    EXPECT_EQ(ct_model_values(model.get(), xyz, 2, 0, values), CT_EINVAL);  // the NaN
    EXPECT_NE(std::string(ct_last_error()).find("point 1"), std::string::npos);
    ASSERT_EQ(ct_model_values(model.get(), xyz, 1, 0, values), CT_OK) << ct_last_error();
    EXPECT_LT(values[0], 0.0);  // the centre is inside
    // A stride: the second point of {centre, pad, pad, pad, centre + 100 m up}.
    double strided[8] = {kLens.centre.x(), kLens.centre.y(), kLens.centre.z(), 0,
                         kLens.centre.x(), kLens.centre.y(), kLens.centre.z() + 100.0, 0};
    ASSERT_EQ(ct_model_values(model.get(), strided, 2, 4, values), CT_OK) << ct_last_error();
    EXPECT_LT(values[0], 0.0);
    EXPECT_GT(values[1], 0.0);
}

TEST(ModelUpdate, AnOlderCallersStatsStructGetsOnlyWhatItKnows)
{
    ModelPtr model = model_of(lens_sections({-30.0, -10.0, 10.0, 30.0}));
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    // A caller of the release before cells_moved: its struct ends there.
    ct_model_stats between = CT_MODEL_STATS_INIT;
    between.struct_size = static_cast<uint32_t>(offsetof(ct_model_stats, cells_moved));
    between.cells_moved = -3;
    between.moved_iterations = -4;
    ASSERT_EQ(ct_model_stats_get(model.get(), &between), CT_OK) << ct_last_error();
    EXPECT_GT(between.cells, 0);
    EXPECT_EQ(between.cells_moved, -3);
    EXPECT_EQ(between.moved_iterations, -4);
    EXPECT_EQ(between.struct_size, offsetof(ct_model_stats, cells_moved));

    ct_model_stats stats = CT_MODEL_STATS_INIT;
    stats.struct_size = static_cast<uint32_t>(offsetof(ct_model_stats, update_incremental));
    stats.cells = -5;  // beyond the caller's struct: never written
    ASSERT_EQ(ct_model_stats_get(model.get(), &stats), CT_OK) << ct_last_error();
    EXPECT_GT(stats.constraints, 0);
    EXPECT_EQ(stats.cells, -5);
    EXPECT_EQ(stats.struct_size, offsetof(ct_model_stats, update_incremental));
    stats.struct_size = static_cast<uint32_t>(offsetof(ct_model_stats, update_incremental) - 1);
    EXPECT_EQ(ct_model_stats_get(model.get(), &stats), CT_EINVAL);
}

}  // namespace
