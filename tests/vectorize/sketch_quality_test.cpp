// Vectorization quality on a varied, seeded set of simulated sketches (issue 5
// targets: precision and recall >= 0.97 within 2 px of the true centre lines,
// labels, specks and smudges included), beside the plain route of the issue
// (Otsu + ximgproc::thinning + findContours) on the same pages. The figures
// are printed.
#include "vectorize/crop.hpp"
#include "vectorize/illumination.hpp"

#include "contour/image_io.hpp"
#include "contour/sketchsim/score.hpp"
#include "contour/sketchsim/sketch.hpp"
#include "contour/vectorize/thinning.hpp"
#include "contour/vectorize/vectorize.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstring>

namespace contour {
namespace {

constexpr int kPages = 24;
constexpr int kPlainRouteEvery = 3;

struct SetScore {
    double found_within = 0, found = 0, true_within = 0, truth = 0;
    int true_lines = 0, matched_true = 0, found_lines = 0, matched_found = 0, labels = 0, flagged = 0;
    double worst_precision = 1, worst_recall = 1;
};

void add(SetScore& set, const sketchsim::SketchScore& s)
{
    set.found_within += s.precision * s.found_length;
    set.found += s.found_length;
    set.true_within += s.recall * s.true_length;
    set.truth += s.true_length;
    set.true_lines += s.true_lines;
    set.matched_true += s.matched_true;
    set.found_lines += s.found_lines;
    set.matched_found += s.matched_found;
    set.labels += s.labels;
    set.flagged += s.labels_flagged;
    set.worst_precision = std::min(set.worst_precision, s.precision);
    set.worst_recall = std::min(set.worst_recall, s.recall);
}

double precision_of(const SetScore& set)
{
    return set.found_within / set.found;
}
double recall_of(const SetScore& set)
{
    return set.true_within / set.truth;
}

// The plain route on the same crop: Otsu's threshold of the gray drawing,
// ximgproc's thinning rule (Zhang-Suen, its default) and every contour of the
// skeleton as a polyline, in input pixels. thin() gives ximgproc's skeleton
// pixel for pixel (vectorize.*ThinningMatchesXimgproc*) in a hundredth of the
// time, which matters here: unevenly lit paper thresholds to large blobs that
// ximgproc takes seconds to thin. flatten_light first divides out the lamp's
// light as the pipeline does, to show what the rest of it adds. A contour runs
// along both sides of a one-pixel line: lengths double, the shares do not.
std::vector<Polyline2> plain_route(const ImageView& photo, const CropRegion& crop, bool flatten_light)
{
    Result<detail::Drawing> drawing = detail::crop_to_gray(photo, crop);
    EXPECT_TRUE(drawing.ok()) << drawing.status().to_string();
    if (!drawing.ok()) return {};
    Image& gray = drawing->gray;
    if (flatten_light) {
        const int32_t cell = default_vectorize_options(gray.width(), gray.height()).background_cell;
        EXPECT_TRUE(detail::flatten_illumination(gray, cell).ok());
    }
    const cv::Mat mat(gray.height(), gray.width(), CV_8UC1, const_cast<uint8_t*>(gray.data()),
                      static_cast<size_t>(gray.stride()));
    cv::Mat ink;
    cv::threshold(mat, ink, 0, 1, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
    Image binary = *Image::allocate(ink.cols, ink.rows, PixelFormat::gray8);
    for (int y = 0; y < ink.rows; ++y) std::memcpy(binary.row(y), ink.ptr(y), static_cast<size_t>(ink.cols));
    EXPECT_TRUE(thin(binary, ThinningRule::zhang_suen).ok());
    const cv::Mat skeleton(binary.height(), binary.width(), CV_8UC1, binary.data(),
                           static_cast<size_t>(binary.stride()));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(skeleton, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    std::vector<Polyline2> lines;
    for (const std::vector<cv::Point>& contour : contours) {
        if (contour.size() < 2) continue;
        Polyline2 line;
        line.id = static_cast<int64_t>(lines.size());
        for (const cv::Point& p : contour)
            line.points.push_back(detail::to_input_pixels(drawing->to_input, Vec2(p.x, p.y)));
        lines.push_back(std::move(line));
    }
    return lines;
}

TEST(SketchQuality, PrecisionAndRecallWithinTwoPixelsOnAVariedSet)
{
    SetScore total, plain, plain_flattened;
    std::vector<double> hausdorff_medians;
    for (int k = 0; k < kPages; ++k) {
        const sketchsim::SketchOptions options =
            sketchsim::varied_sketch_options(1000 + static_cast<uint64_t>(k), 1200, 900);
        const sketchsim::SimulatedSketch sketch = sketchsim::generate_sketch(options);
        // The photo goes through the decoder a user's file would.
        Result<Image> photo = decode_image(sketch.encoded);
        ASSERT_TRUE(photo.ok()) << photo.status().to_string();
        const CropRegion crop =
            options.perspective > 0 ? CropRegion::corners_of(sketch.page_corners) : CropRegion::whole_image();
        Result<VectorizeResult> result = vectorize_image(photo->view(), crop);
        ASSERT_TRUE(result.ok()) << result.status().to_string();
        const sketchsim::SketchScore s = sketchsim::score_sketch(sketch, result->polylines, result->text_regions);
        std::printf("page %2d (%s%s%s, jpeg %d): %s\n", k, options.pencil ? "pencil" : "ink",
                    options.squared_paper ? ", squared" : "", options.perspective > 0 ? ", perspective" : "",
                    options.jpeg_quality, sketchsim::to_string(s).c_str());
        add(total, s);
        hausdorff_medians.push_back(s.hausdorff_median);
        // Every third page is enough to place the plain route far below the pipeline:
        // scoring its tens of thousands of contour pieces is most of this test's time.
        if (k % kPlainRouteEvery != 0) continue;
        for (const bool flatten_light : {false, true}) {
            const sketchsim::SketchScore p =
                sketchsim::score_sketch(sketch, plain_route(photo->view(), crop, flatten_light), {});
            std::printf("        plain route%s: %s\n", flatten_light ? ", light flattened" : "",
                        sketchsim::to_string(p).c_str());
            add(flatten_light ? plain_flattened : plain, p);
        }
    }
    const double precision = precision_of(total), recall = recall_of(total);
    std::sort(hausdorff_medians.begin(), hausdorff_medians.end());
    std::printf(
        "set of %d pages: precision %.4f recall %.4f (worst page %.4f / %.4f); lines matched %d/%d true, "
        "%d/%d found; median Hausdorff %.2f px; labels flagged %d/%d\n",
        kPages, precision, recall, total.worst_precision, total.worst_recall, total.matched_true, total.true_lines,
        total.matched_found, total.found_lines, hausdorff_medians[hausdorff_medians.size() / 2], total.flagged,
        total.labels);
    for (const SetScore* p : {&plain, &plain_flattened})
        std::printf(
            "plain route%s on every third page: precision %.4f recall %.4f (worst page %.4f / %.4f); lines "
            "matched %d/%d true, %d/%d found\n",
            p == &plain ? "" : ", light flattened", precision_of(*p), recall_of(*p), p->worst_precision,
            p->worst_recall, p->matched_true, p->true_lines, p->matched_found, p->found_lines);
    EXPECT_GE(precision, 0.97);
    EXPECT_GE(recall, 0.97);
    EXPECT_GT(precision, precision_of(plain_flattened));
    EXPECT_GT(precision_of(plain_flattened), precision_of(plain));
    EXPECT_GE(total.matched_true, 0.9 * total.true_lines);
    EXPECT_GE(total.flagged, 0.9 * total.labels);
}

}  // namespace
}  // namespace contour
