// Speed of vectorization (issue 5):
//   - a whole 12 MP photo to polylines: target <= 0.5 s on this machine;
//   - thinning: at least 10 times faster than Debian OpenCV 4.6's
//     cv::ximgproc::thinning, with the same skeleton (tests/vectorize checks
//     the identity; here the same binary page goes through both).
// The pages are simulated sketches (tools/sketchsim), as the quality tests use.
#include "contour/image_io.hpp"
#include "contour/sketchsim/sketch.hpp"
#include "contour/vectorize/thinning.hpp"
#include "contour/vectorize/vectorize.hpp"

#include "bench_main.hpp"

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include <cstring>
#include <map>

namespace {

using contour::sketchsim::SimulatedSketch;

// One page per size and framing, drawn once. Size 0: 1200 x 900 (1.1 MP),
// 1: 4000 x 3000 (12 MP). Framing 0: the page fills the photo; 1: photographed
// at an angle on a dark table (then only the four corners make sense).
const SimulatedSketch& page(int64_t size, int64_t framing = 0)
{
    static std::map<std::pair<int64_t, int64_t>, SimulatedSketch> pages;
    auto it = pages.find({size, framing});
    if (it == pages.end()) {
        const int w = size == 0 ? 1200 : 4000, h = size == 0 ? 900 : 3000;
        contour::sketchsim::SketchOptions o = contour::sketchsim::varied_sketch_options(5, w, h);
        o.perspective = framing == 0 ? 0.0 : 0.04;
        o.jpeg_quality = 85;
        it = pages.emplace(std::make_pair(size, framing), contour::sketchsim::generate_sketch(o)).first;
    }
    return it->second;
}

double megapixels(const SimulatedSketch& s)
{
    return s.photo.width() * static_cast<double>(s.photo.height()) / 1e6;
}

// The page that fills its photo, thresholded as the pipeline would (Otsu,
// closing), ink = 255.
cv::Mat binary_page(int64_t size)
{
    const SimulatedSketch& s = page(size);
    const cv::Mat bgr(s.photo.height(), s.photo.width(), CV_8UC3, const_cast<uint8_t*>(s.photo.data()));
    cv::Mat gray, ink;
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, ink, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
    cv::morphologyEx(ink, ink, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    return ink;
}

// Arguments: size (0: 1.1 MP, 1: 12 MP), cropping (0: whole photo, 1: four corners).
void BM_vectorize_photo(benchmark::State& state)
{
    const SimulatedSketch& s = page(state.range(0), state.range(1));
    const contour::CropRegion crop =
        state.range(1) == 0 ? contour::CropRegion::whole_image() : contour::CropRegion::corners_of(s.page_corners);
    size_t polylines = 0;
    for (auto _ : state) {
        auto result = contour::vectorize_image(s.photo.view(), crop);
        if (!result.ok()) {
            state.SkipWithError(result.status().message().c_str());
            return;
        }
        polylines = result->polylines.size();
        benchmark::DoNotOptimize(result);
    }
    state.SetLabel(state.range(1) == 0 ? "whole photo" : "four corners, rectified");
    state.counters["megapixels"] = megapixels(s);
    state.counters["polylines"] = static_cast<double>(polylines);
}
BENCHMARK(BM_vectorize_photo)->Args({0, 0})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond);

// The same from the JPEG file's bytes: what `contour vectorize` does.
void BM_decode_and_vectorize(benchmark::State& state)
{
    const SimulatedSketch& s = page(state.range(0), 1);
    for (auto _ : state) {
        auto image = contour::decode_image(s.encoded);
        if (!image.ok()) {
            state.SkipWithError(image.status().message().c_str());
            return;
        }
        auto result = contour::vectorize_image(image->view(), contour::CropRegion::corners_of(s.page_corners));
        benchmark::DoNotOptimize(result);
    }
    state.SetLabel("JPEG bytes, four corners");
    state.counters["megapixels"] = megapixels(s);
}
BENCHMARK(BM_decode_and_vectorize)->Arg(1)->Unit(benchmark::kMillisecond);

// Arguments: size, rule (0: Zhang-Suen, ximgproc's default; 1: Guo-Hall, the pipeline's).
void BM_thinning_ours(benchmark::State& state)
{
    const cv::Mat ink = binary_page(state.range(0));
    const auto rule = state.range(1) == 0 ? contour::ThinningRule::zhang_suen : contour::ThinningRule::guo_hall;
    contour::Image binary = *contour::Image::allocate(ink.cols, ink.rows, contour::PixelFormat::gray8);
    for (auto _ : state) {
        state.PauseTiming();
        for (int y = 0; y < ink.rows; ++y) {
            const uint8_t* src = ink.ptr(y);
            uint8_t* dst = binary.row(y);
            for (int x = 0; x < ink.cols; ++x) dst[x] = src[x] ? 1 : 0;
        }
        state.ResumeTiming();
        const contour::Status s = contour::thin(binary, rule);
        if (!s.ok()) state.SkipWithError(s.message().c_str());
    }
    state.SetLabel(state.range(1) == 0 ? "Zhang-Suen" : "Guo-Hall");
    state.counters["megapixels"] = ink.cols * static_cast<double>(ink.rows) / 1e6;
}
BENCHMARK(BM_thinning_ours)->Args({0, 0})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond);

void BM_thinning_ximgproc(benchmark::State& state)
{
    const cv::Mat ink = binary_page(state.range(0));
    const int rule = state.range(1) == 0 ? cv::ximgproc::THINNING_ZHANGSUEN : cv::ximgproc::THINNING_GUOHALL;
    cv::Mat skeleton;
    for (auto _ : state) cv::ximgproc::thinning(ink, skeleton, rule);
    state.SetLabel(state.range(1) == 0 ? "Zhang-Suen" : "Guo-Hall");
    state.counters["megapixels"] = ink.cols * static_cast<double>(ink.rows) / 1e6;
}
// Seconds per call at 12 MP: one iteration per repetition is enough.
BENCHMARK(BM_thinning_ximgproc)->Args({0, 0})->Args({1, 0})->Args({1, 1})->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

CONTOUR_BENCHMARK_MAIN()
