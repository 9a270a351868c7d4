// The sketch half of the C ABI: vectorize a caller's pixels, hand-made
// lines, georeference into a model. Through contour.h, against the shared library.
#include "contour.h"
#include "contour/atomic_file.hpp"

#include "../core/test_support.hpp"
#include "../normals/ellipsoid_sections.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace {

struct SketchDeleter {
    void operator()(ct_sketch* s) const { ct_sketch_free(s); }
};
struct ModelDeleter {
    void operator()(ct_model* m) const { ct_model_free(m); }
};
using SketchPtr = std::unique_ptr<ct_sketch, SketchDeleter>;
using ModelPtr = std::unique_ptr<ct_model, ModelDeleter>;

// A white BGR page with padded rows and two ink strokes: a horizontal line
// at y = 150 and a diagonal, each 5 px wide.
struct Page {
    int32_t width = 480, height = 320;
    size_t stride = 480 * 3 + 16;
    std::vector<uint8_t> pixels = std::vector<uint8_t>(stride * 320, 255);

    void ink(int32_t x, int32_t y)
    {
        for (int32_t dy = -2; dy <= 2; ++dy)
            for (int32_t dx = -2; dx <= 2; ++dx) {
                uint8_t* p = &pixels[static_cast<size_t>(y + dy) * stride + 3 * static_cast<size_t>(x + dx)];
                p[0] = p[1] = p[2] = 20;
            }
    }
    Page()
    {
        for (int32_t x = 60; x <= 420; ++x) ink(x, 150);
        for (int32_t k = 0; k <= 200; ++k) ink(120 + k, 40 + k);
    }
};

std::vector<double> line_points(const ct_sketch* sketch, size_t index, int64_t* id)
{
    size_t n = 0;
    EXPECT_EQ(ct_sketch_line(sketch, index, id, nullptr, 0, &n), CT_OK) << ct_last_error();
    std::vector<double> xy(2 * n);
    EXPECT_EQ(ct_sketch_line(sketch, index, id, xy.data(), n, &n), CT_OK) << ct_last_error();
    return xy;
}

TEST(SketchApi, VectorizesACallersPixels)
{
    Page page;
    ct_sketch* raw = nullptr;
    ASSERT_EQ(ct_vectorize(page.pixels.data(), page.width, page.height, page.stride, CT_PIXELS_BGR8, nullptr, &raw),
              CT_OK)
        << ct_last_error();
    SketchPtr sketch(raw);
    size_t lines = 0;
    ASSERT_EQ(ct_sketch_line_count(sketch.get(), &lines), CT_OK);
    ASSERT_GE(lines, 2u);  // the two strokes, split where they cross
    bool horizontal_found = false;
    for (size_t i = 0; i < lines; ++i) {
        int64_t id = -1;
        const std::vector<double> xy = line_points(sketch.get(), i, &id);
        bool all_on_the_row = true;
        for (size_t k = 0; k < xy.size(); k += 2) {
            EXPECT_GE(xy[k], 0.0);
            EXPECT_LT(xy[k], page.width);
            all_on_the_row = all_on_the_row && std::abs(xy[k + 1] - 150.0) <= 4.0;  // a junction may sit off the row
        }
        horizontal_found = horizontal_found || (all_on_the_row && std::abs(xy[0] - xy[xy.size() - 2]) > 60.0);
    }
    EXPECT_TRUE(horizontal_found);
    size_t regions = 0;
    EXPECT_EQ(ct_sketch_text_regions(sketch.get(), nullptr, 0, &regions), CT_OK);
    EXPECT_EQ(regions, 0u);

    // A crop that leaves out the diagonal's upper part still finds the horizontal line.
    ct_vectorize_options options = CT_VECTORIZE_OPTIONS_INIT;
    options.crop = CT_CROP_RECTANGLE;
    options.crop_x = 40;
    options.crop_y = 120;
    options.crop_width = 400;
    options.crop_height = 60;
    ASSERT_EQ(ct_vectorize(page.pixels.data(), page.width, page.height, page.stride, CT_PIXELS_BGR8, &options, &raw),
              CT_OK)
        << ct_last_error();
    SketchPtr cropped(raw);
    ASSERT_EQ(ct_sketch_line_count(cropped.get(), &lines), CT_OK);
    EXPECT_GE(lines, 1u);
}

TEST(SketchApi, BadImagesAreRefused)
{
    Page page;
    ct_sketch* raw = nullptr;
    const uint8_t* data = page.pixels.data();
    EXPECT_EQ(ct_vectorize(nullptr, 10, 10, 30, CT_PIXELS_BGR8, nullptr, &raw), CT_EINVAL);
    EXPECT_EQ(ct_vectorize(data, page.width, page.height, page.stride, CT_PIXELS_BGR8, nullptr, nullptr), CT_EINVAL);
    EXPECT_EQ(ct_vectorize(data, 0, page.height, page.stride, CT_PIXELS_BGR8, nullptr, &raw), CT_EINVAL);
    EXPECT_EQ(ct_vectorize(data, page.width, page.height, 10, CT_PIXELS_BGR8, nullptr, &raw),
              CT_EINVAL);  // stride too small
    EXPECT_EQ(ct_vectorize(data, page.width, page.height, page.stride, 99, nullptr, &raw), CT_EINVAL);
    EXPECT_NE(ct_vectorize(data, 100000, 100000, 300000, CT_PIXELS_BGR8, nullptr, &raw),
              CT_OK);  // past the pixel limit
    EXPECT_EQ(raw, nullptr);
    ct_vectorize_options options = CT_VECTORIZE_OPTIONS_INIT;
    options.crop = 7;
    EXPECT_EQ(ct_vectorize(data, page.width, page.height, page.stride, CT_PIXELS_BGR8, &options, &raw), CT_EINVAL);
    options.crop = CT_CROP_CORNERS;
    options.corners[3] = std::nan("");
    EXPECT_EQ(ct_vectorize(data, page.width, page.height, page.stride, CT_PIXELS_BGR8, &options, &raw), CT_EINVAL);
    options.struct_size = 2;
    EXPECT_EQ(ct_vectorize(data, page.width, page.height, page.stride, CT_PIXELS_BGR8, &options, &raw), CT_EINVAL);

    const std::string dir = contour::testing::scratch_dir("capi_sketch").string();
    const std::string text = dir + "/not_an_image.png";
    ASSERT_TRUE(contour::write_file_atomically(text, std::string_view("polyline_id,x,y\n")).ok());
    EXPECT_NE(ct_vectorize_file(text.c_str(), nullptr, &raw), CT_OK);
    EXPECT_NE(std::string(ct_last_error()).find("not_an_image.png"), std::string::npos) << ct_last_error();
    EXPECT_EQ(ct_vectorize_file((dir + "/missing.png").c_str(), nullptr, &raw), CT_EIO);
    EXPECT_EQ(ct_vectorize_file(nullptr, nullptr, &raw), CT_EINVAL);
    EXPECT_EQ(raw, nullptr);
}

TEST(SketchApi, HandMadeLinesRoundTrip)
{
    ct_sketch* raw = nullptr;
    ASSERT_EQ(ct_sketch_create(&raw), CT_OK);
    SketchPtr sketch(raw);
    const double open[] = {10, 20, 30, 40, 50, 45};
    const double ring[] = {0, 0, 10, 0, 10, 10, 0, 0};  // ends where it starts: closed
    ASSERT_EQ(ct_sketch_add_line(sketch.get(), 7, open, 3, 0), CT_OK);
    ASSERT_EQ(ct_sketch_add_line(sketch.get(), 8, ring, 4, 2), CT_OK);
    EXPECT_EQ(ct_sketch_add_line(sketch.get(), 7, open, 3, 0), CT_EINVAL);  // id taken
    EXPECT_EQ(ct_sketch_add_line(sketch.get(), 9, open, 1, 0), CT_EINVAL);
    EXPECT_EQ(ct_sketch_add_line(sketch.get(), 9, open, 3, 1), CT_EINVAL);
    EXPECT_EQ(ct_sketch_add_line(sketch.get(), 9, open, SIZE_MAX / 2, 2), CT_ENOMEM);
    int64_t id = 0;
    EXPECT_EQ(line_points(sketch.get(), 0, &id), std::vector<double>(open, open + 6));
    EXPECT_EQ(id, 7);
    EXPECT_EQ(line_points(sketch.get(), 1, &id), std::vector<double>(ring, ring + 8));
    size_t n = 0;
    double small[2];
    EXPECT_EQ(ct_sketch_line(sketch.get(), 0, &id, small, 1, &n), CT_EINVAL);
    EXPECT_EQ(n, 3u);
    EXPECT_EQ(ct_sketch_line(sketch.get(), 2, &id, nullptr, 0, &n), CT_EINVAL);
}

// A face drawn to scale (100 px a metre), its floor centre at pixel (500, 600).
const char kFace[] = R"({"sketch_id": 13, "station": "L1000-XC03", "kind": "face",
 "drift": {"station_point": [520012.4, 6700031.8, 1000.0], "azimuth_deg": 30, "face_distance": 12.5},
 "scale": {"metres_per_pixel": 0.01, "reference": {"pixel": [500, 600], "sketch": [0, 0]}},
 "polyline_id_offset": 13000})";

TEST(SketchApi, GeoreferencesIntoTheModelAndReplacesACorrectedSketch)
{
    ct_sketch* raw_sketch = nullptr;
    ASSERT_EQ(ct_sketch_create(&raw_sketch), CT_OK);
    SketchPtr sketch(raw_sketch);
    const double contact[] = {300, 500, 500, 400, 700, 350};
    const double wall[] = {250, 600, 250, 200};
    ASSERT_EQ(ct_sketch_add_line(sketch.get(), 1, contact, 3, 0), CT_OK);
    ASSERT_EQ(ct_sketch_add_line(sketch.get(), 2, wall, 2, 0), CT_OK);
    ct_model* raw_model = nullptr;
    ASSERT_EQ(ct_model_create(nullptr, &raw_model), CT_OK);
    ModelPtr model(raw_model);

    ct_georef_report report = CT_GEOREF_REPORT_INIT;
    ASSERT_EQ(ct_model_add_sketch(model.get(), sketch.get(), kFace, &report), CT_OK) << ct_last_error();
    EXPECT_EQ(report.polylines_added, 2);
    EXPECT_EQ(report.polylines_replaced, 0);
    size_t count = 0;
    ASSERT_EQ(ct_model_polyline_count(model.get(), &count), CT_OK);
    EXPECT_EQ(count, 2u);
    // The lines lie on the face: 12.5 m from the station along azimuth 30.
    EXPECT_EQ(ct_model_pin(model.get(), 13001, 0, std::sin(M_PI / 6), std::cos(M_PI / 6), 0.0), CT_OK)
        << ct_last_error();

    // The corrected sketch replaces the first version, pins included.
    ASSERT_EQ(ct_model_add_sketch(model.get(), sketch.get(), kFace, &report), CT_OK) << ct_last_error();
    EXPECT_EQ(report.polylines_added, 2);
    EXPECT_EQ(report.polylines_replaced, 2);
    ASSERT_EQ(ct_model_polyline_count(model.get(), &count), CT_OK);
    EXPECT_EQ(count, 2u);
    EXPECT_EQ(ct_model_unpin(model.get(), 13001, 0), CT_ENOTFOUND);

    // Bad descriptions change nothing and say where they are wrong.
    EXPECT_EQ(ct_model_add_sketch(model.get(), sketch.get(), "{\"sketch_id\": 14,}", &report), CT_EPARSE);
    EXPECT_NE(std::string(ct_last_error()).find("sketch description:1:"), std::string::npos) << ct_last_error();
    EXPECT_EQ(ct_model_add_sketch(model.get(), sketch.get(), nullptr, &report), CT_EINVAL);
    ASSERT_EQ(ct_model_polyline_count(model.get(), &count), CT_OK);
    EXPECT_EQ(count, 2u);
}

TEST(SketchApi, GeoreferencedPointsLieOnTheFacePlane)
{
    ct_sketch* raw_sketch = nullptr;
    ASSERT_EQ(ct_sketch_create(&raw_sketch), CT_OK);
    SketchPtr sketch(raw_sketch);
    const double contact[] = {300, 500, 500, 400, 700, 350};
    ASSERT_EQ(ct_sketch_add_line(sketch.get(), 1, contact, 3, 0), CT_OK);
    ct_model* raw_model = nullptr;
    ASSERT_EQ(ct_model_create(nullptr, &raw_model), CT_OK);
    ModelPtr model(raw_model);
    ASSERT_EQ(ct_model_add_sketch(model.get(), sketch.get(), kFace, nullptr), CT_OK) << ct_last_error();
    int64_t id = 0;
    int closed = -1;
    size_t n = 0;
    double xyz[9];
    ASSERT_EQ(ct_model_polyline(model.get(), 0, &id, &closed, xyz, 3, &n), CT_OK) << ct_last_error();
    EXPECT_EQ(id, 13001);
    EXPECT_EQ(closed, 0);
    ASSERT_EQ(n, 3u);
    const double ahead[2] = {std::sin(M_PI / 6), std::cos(M_PI / 6)};
    const double face[3] = {520012.4 + 12.5 * ahead[0], 6700031.8 + 12.5 * ahead[1], 1000.0};
    for (size_t i = 0; i < 3; ++i) {
        const double along = (xyz[3 * i] - face[0]) * ahead[0] + (xyz[3 * i + 1] - face[1]) * ahead[1];
        EXPECT_NEAR(along, 0.0, 1e-9) << "vertex " << i;  // on the face
    }
    // Pixel (500, 600) is the face's floor centre; (300, 500) is 2 m left of it and 1 m up.
    EXPECT_NEAR(xyz[2], 1000.0 + 1.0, 1e-9);
    EXPECT_NEAR(std::hypot(xyz[0] - face[0], xyz[1] - face[1]), 2.0, 1e-9);
    EXPECT_EQ(ct_model_polyline(model.get(), 1, &id, &closed, xyz, 3, &n), CT_EINVAL);
}

// A lens (the ellipsoid of the model tests) and a face 30 m east of its centre,
// whose floor is 5 m above the centre's RL: the lens's top contact crosses the face.
const contour::testing::Ellipsoid kLens{contour::Vec3(520000.0, 6700000.0, 1000.0), contour::Vec3(40.0, 20.0, 12.0)};
const char kEastFace[] = R"({"sketch_id": 21, "station": "L1005-E", "kind": "face",
 "drift": {"station_point": [520020.0, 6700000.0, 1005.0], "azimuth_deg": 90, "face_distance": 10},
 "scale": {"metres_per_pixel": 0.01, "reference": {"pixel": [500, 600], "sketch": [0, 0]}},
 "polyline_id_offset": 21000})";

// The contact where the lens meets that face (x = 30 m), `raise` metres above the truth,
// as mine-grid points and as the face sketch's pixels (the geologist's right is south).
struct FaceContact {
    std::vector<double> xyz, pixels;
};
FaceContact east_face_contact(double raise)
{
    FaceContact c;
    for (int i = 0; i <= 10; ++i) {
        const double y = -2.5 + 0.5 * i;
        const double z = 12.0 * std::sqrt(1.0 - 0.75 * 0.75 - (y / 20.0) * (y / 20.0)) + raise;
        c.xyz.insert(c.xyz.end(), {520030.0, 6700000.0 + y, 1000.0 + z});
        c.pixels.insert(c.pixels.end(), {500.0 - y / 0.01, 600.0 - (z - 5.0) / 0.01});
    }
    return c;
}

ModelPtr lens_model()
{
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    options.cell_fraction = 1.0 / 50.0;
    ct_model* raw = nullptr;
    EXPECT_EQ(ct_model_create(&options, &raw), CT_OK) << ct_last_error();
    for (const contour::Polyline3& line :
         contour::testing::ellipsoid_sections(kLens, {-20.0, 0.0, 20.0}, {-8.0, 8.0}, {-5.0, 0.0, 5.0}, 48)) {
        std::vector<double> xyz;
        for (const contour::Vec3& p : line.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
        EXPECT_EQ(ct_model_add_polyline(raw, line.id, xyz.data(), line.points.size(), 0, line.closed ? 1 : 0), CT_OK)
            << ct_last_error();
    }
    return ModelPtr(raw);
}

void add_face_sketch(ct_model* model, const FaceContact& contact, ct_georef_report* report)
{
    ct_sketch* raw = nullptr;
    ASSERT_EQ(ct_sketch_create(&raw), CT_OK);
    SketchPtr sketch(raw);
    ASSERT_EQ(ct_sketch_add_line(sketch.get(), 1, contact.pixels.data(), contact.pixels.size() / 2, 0), CT_OK);
    ASSERT_EQ(ct_model_add_sketch(model, sketch.get(), kEastFace, report), CT_OK) << ct_last_error();
}

double largest_magnitude(const ct_model* model, const std::vector<double>& xyz)
{
    std::vector<double> values(xyz.size() / 3);
    EXPECT_EQ(ct_model_values(model, xyz.data(), values.size(), 0, values.data()), CT_OK) << ct_last_error();
    double largest = 0.0;
    for (double v : values) largest = std::max(largest, std::fabs(v));
    return largest;
}

TEST(SketchApi, ACorrectedSketchMovesTheModelToItsNewLines)
{
    const FaceContact truth = east_face_contact(0.0);
    ModelPtr model = lens_model();
    ct_georef_report report = CT_GEOREF_REPORT_INIT;
    // First drawn a metre too high: the model follows the drawing, not the truth.
    add_face_sketch(model.get(), east_face_contact(1.0), &report);
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    EXPECT_GT(largest_magnitude(model.get(), truth.xyz), 0.5);

    // The corrected sketch (same sketch id) replaces its line; the update follows it.
    add_face_sketch(model.get(), truth, &report);
    EXPECT_EQ(report.polylines_replaced, 1);
    size_t count = 0;
    ASSERT_EQ(ct_model_polyline_count(model.get(), &count), CT_OK);
    int64_t id = 0;
    std::vector<double> xyz(truth.xyz.size());
    size_t vertices = 0;
    ASSERT_EQ(ct_model_polyline(model.get(), count - 1, &id, nullptr, xyz.data(), xyz.size() / 3, &vertices), CT_OK);
    EXPECT_EQ(id, 21001);
    ASSERT_EQ(vertices, truth.xyz.size() / 3);
    for (size_t i = 0; i < xyz.size(); ++i) EXPECT_NEAR(xyz[i], truth.xyz[i], 1e-9) << i;
    ASSERT_EQ(ct_model_update(model.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    EXPECT_LT(largest_magnitude(model.get(), truth.xyz), 0.05);

    // ... and equals a model built afresh from the corrected data.
    ModelPtr fresh = lens_model();
    add_face_sketch(fresh.get(), truth, nullptr);
    ASSERT_EQ(ct_model_update(fresh.get(), nullptr, nullptr), CT_OK) << ct_last_error();
    std::vector<double> probes;
    for (int i = -4; i <= 4; ++i)
        for (int k = -3; k <= 3; ++k)
            probes.insert(probes.end(), {520000.0 + 9.0 * i, 6700000.0 + 2.0 * k, 1000.0 + 2.5 * k});
    std::vector<double> updated(probes.size() / 3), rebuilt(probes.size() / 3);
    ASSERT_EQ(ct_model_values(model.get(), probes.data(), updated.size(), 0, updated.data()), CT_OK);
    ASSERT_EQ(ct_model_values(fresh.get(), probes.data(), rebuilt.size(), 0, rebuilt.data()), CT_OK);
    for (size_t i = 0; i < updated.size(); ++i) EXPECT_NEAR(updated[i], rebuilt[i], 1e-6) << i;
}

}  // namespace
