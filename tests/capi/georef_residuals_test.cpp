// ct_georef_residuals: each control point's residual of a sketch's placement,
// fitted from its description alone. Through contour.h, against the shared library.
#include "contour.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

// A face 10 m north of the station (azimuth 0), drawn at 100 px a metre:
// pixel (x, y) is E = 520012.4 + (x - 500) / 100, RL = 1000 + (600 - y) / 100.
struct Peg {
    double px, py, e, n, rl;
};

std::vector<Peg> square_of_pegs()
{
    const double pixels[4][2] = {{300, 500}, {700, 500}, {700, 200}, {300, 200}};
    std::vector<Peg> pegs;
    for (const auto& [px, py] : pixels)
        pegs.push_back({px, py, 520012.4 + (px - 500) / 100, 6700041.8, 1000.0 + (600 - py) / 100});
    return pegs;
}

std::string face_with(const std::vector<Peg>& pegs)
{
    std::string json = R"({"sketch_id": 7, "station": "L1000-XC03", "kind": "face",
 "drift": {"station_point": [520012.4, 6700031.8, 1000.0], "azimuth_deg": 0, "face_distance": 10},
 "fit": "similarity", "control_points": [)";
    char text[200];
    for (size_t i = 0; i < pegs.size(); ++i) {
        std::snprintf(text, sizeof text, R"(%s{"pixel": [%.17g, %.17g], "point": [%.17g, %.17g, %.17g]})",
                      i ? ", " : "", pegs[i].px, pegs[i].py, pegs[i].e, pegs[i].n, pegs[i].rl);
        json += text;
    }
    return json + "]}";
}

std::vector<ct_georef_residual> residuals_of(const std::string& description)
{
    size_t count = 0;
    EXPECT_EQ(ct_georef_residuals(description.c_str(), nullptr, 0, &count), CT_OK) << ct_last_error();
    std::vector<ct_georef_residual> out(count);
    EXPECT_EQ(ct_georef_residuals(description.c_str(), out.data(), out.size(), &count), CT_OK) << ct_last_error();
    EXPECT_EQ(count, out.size());
    return out;
}

TEST(GeorefResiduals, ExactPegsFitWithNoResidual)
{
    const std::vector<ct_georef_residual> residuals = residuals_of(face_with(square_of_pegs()));
    ASSERT_EQ(residuals.size(), 4u);
    for (size_t i = 0; i < residuals.size(); ++i) {
        EXPECT_EQ(residuals[i].index, static_cast<int32_t>(i));
        EXPECT_NEAR(residuals[i].in_plane, 0.0, 1e-9) << i;
        EXPECT_NEAR(residuals[i].off_plane, 0.0, 1e-9) << i;
    }
}

TEST(GeorefResiduals, AMistypedPegIsTheWorstAndTheRmsIsTheReports)
{
    std::vector<Peg> pegs = square_of_pegs();
    pegs[2].rl += 0.20;  // in the face's plane
    pegs[0].n += 0.05;   // off it, towards the station's far side
    const std::string description = face_with(pegs);
    const std::vector<ct_georef_residual> residuals = residuals_of(description);
    ASSERT_EQ(residuals.size(), 4u);
    size_t worst = 0;
    double sum = 0;
    for (size_t i = 0; i < residuals.size(); ++i) {
        if (residuals[i].in_plane > residuals[worst].in_plane) worst = i;
        sum += residuals[i].in_plane * residuals[i].in_plane;
        EXPECT_GT(residuals[i].in_plane, 0.0) << i;  // least squares spreads the error over all four
    }
    EXPECT_EQ(worst, 2u);
    EXPECT_NEAR(std::fabs(residuals[0].off_plane), 0.05, 1e-9);
    EXPECT_NEAR(residuals[1].off_plane, 0.0, 1e-9);

    // The same fit as ct_model_add_sketch reports.
    ct_sketch* sketch = nullptr;
    ct_model* model = nullptr;
    ASSERT_EQ(ct_sketch_create(&sketch), CT_OK);
    ASSERT_EQ(ct_model_create(nullptr, &model), CT_OK);
    const double line[] = {300, 400, 700, 300};
    ASSERT_EQ(ct_sketch_add_line(sketch, 1, line, 2, 0), CT_OK);
    ct_georef_report report = CT_GEOREF_REPORT_INIT;
    EXPECT_EQ(ct_model_add_sketch(model, sketch, description.c_str(), &report), CT_OK) << ct_last_error();
    EXPECT_NEAR(report.rms, std::sqrt(sum / 4), 1e-12);
    EXPECT_EQ(report.redundancy, 4);
    ct_model_free(model);
    ct_sketch_free(sketch);
}

TEST(GeorefResiduals, AScalePlacementReportsItsSurveyedReferenceOnly)
{
    const char by_point[] = R"({"sketch_id": 3, "station": "L1000-XC03", "kind": "face",
 "drift": {"station_point": [520012.4, 6700031.8, 1000.0], "azimuth_deg": 0, "face_distance": 10},
 "scale": {"metres_per_pixel": 0.01, "reference": {"pixel": [500, 600], "point": [520012.4, 6700041.9, 1000.0]}}})";
    const std::vector<ct_georef_residual> residuals = residuals_of(by_point);
    ASSERT_EQ(residuals.size(), 1u);
    EXPECT_EQ(residuals[0].index, -1);
    EXPECT_EQ(residuals[0].in_plane, 0.0);
    EXPECT_NEAR(std::fabs(residuals[0].off_plane), 0.1, 1e-9);

    const char by_sketch_metres[] = R"({"sketch_id": 3, "station": "L1000-XC03", "kind": "face",
 "drift": {"station_point": [520012.4, 6700031.8, 1000.0], "azimuth_deg": 0, "face_distance": 10},
 "scale": {"metres_per_pixel": 0.01, "reference": {"pixel": [500, 600], "sketch": [0, 0]}}})";
    EXPECT_TRUE(residuals_of(by_sketch_metres).empty());
}

TEST(GeorefResiduals, BuffersCountsAndBadInputAreAnswered)
{
    const std::string description = face_with(square_of_pegs());
    size_t count = 99;
    ct_georef_residual small[2];
    EXPECT_EQ(ct_georef_residuals(description.c_str(), small, 2, &count), CT_EINVAL);
    EXPECT_EQ(count, 4u);  // the count needed, also when the buffer is too small
    EXPECT_EQ(ct_georef_residuals(description.c_str(), nullptr, 4, &count), CT_EINVAL);
    EXPECT_EQ(ct_georef_residuals(description.c_str(), small, 2, nullptr), CT_EINVAL);
    EXPECT_EQ(ct_georef_residuals(nullptr, small, 2, &count), CT_EINVAL);

    EXPECT_EQ(ct_georef_residuals("{\"sketch_id\": 7,}", nullptr, 0, &count), CT_EPARSE);
    EXPECT_EQ(count, 0u);
    EXPECT_NE(std::string(ct_last_error()).find("sketch description:1:"), std::string::npos) << ct_last_error();

    // Too few points for the fit, and a peg far off the face's plane (a typo), named.
    std::vector<Peg> pegs = square_of_pegs();
    pegs.resize(1);
    EXPECT_EQ(ct_georef_residuals(face_with(pegs).c_str(), nullptr, 0, &count), CT_EINVAL);
    pegs = square_of_pegs();
    pegs[1].n += 3.0;
    EXPECT_EQ(ct_georef_residuals(face_with(pegs).c_str(), nullptr, 0, &count), CT_EINVAL);
    EXPECT_NE(std::string(ct_last_error()).find("control point 2"), std::string::npos) << ct_last_error();
}

}  // namespace
