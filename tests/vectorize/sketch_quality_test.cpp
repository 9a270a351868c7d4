// Vectorization quality on a varied, seeded set of simulated sketches (issue 5
// targets: precision and recall >= 0.97 within 2 px of the true centre lines,
// labels, specks and smudges included). The figures are printed.
#include "contour/image_io.hpp"
#include "contour/sketchsim/score.hpp"
#include "contour/sketchsim/sketch.hpp"
#include "contour/vectorize/vectorize.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace contour {
namespace {

constexpr int kPages = 24;

struct SetScore {
    double found_within = 0, found = 0, true_within = 0, truth = 0;
    int true_lines = 0, matched_true = 0, found_lines = 0, matched_found = 0, labels = 0, flagged = 0;
    double worst_precision = 1, worst_recall = 1;
};

TEST(SketchQuality, PrecisionAndRecallWithinTwoPixelsOnAVariedSet)
{
    SetScore total;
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
        total.found_within += s.precision * s.found_length;
        total.found += s.found_length;
        total.true_within += s.recall * s.true_length;
        total.truth += s.true_length;
        total.true_lines += s.true_lines;
        total.matched_true += s.matched_true;
        total.found_lines += s.found_lines;
        total.matched_found += s.matched_found;
        total.labels += s.labels;
        total.flagged += s.labels_flagged;
        total.worst_precision = std::min(total.worst_precision, s.precision);
        total.worst_recall = std::min(total.worst_recall, s.recall);
        hausdorff_medians.push_back(s.hausdorff_median);
    }
    const double precision = total.found_within / total.found;
    const double recall = total.true_within / total.truth;
    std::sort(hausdorff_medians.begin(), hausdorff_medians.end());
    std::printf(
        "set of %d pages: precision %.4f recall %.4f (worst page %.4f / %.4f); lines matched %d/%d true, "
        "%d/%d found; median Hausdorff %.2f px; labels flagged %d/%d\n",
        kPages, precision, recall, total.worst_precision, total.worst_recall, total.matched_true, total.true_lines,
        total.matched_found, total.found_lines, hausdorff_medians[hausdorff_medians.size() / 2], total.flagged,
        total.labels);
    EXPECT_GE(precision, 0.97);
    EXPECT_GE(recall, 0.97);
    EXPECT_GE(total.matched_true, 0.9 * total.true_lines);
    EXPECT_GE(total.flagged, 0.9 * total.labels);
}

}  // namespace
}  // namespace contour
