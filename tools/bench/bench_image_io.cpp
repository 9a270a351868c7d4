// Decoding a photographed page is the first stage of every capture: a 12 MP
// JPEG must decode well inside the 0.5 s the vectorization budget allows.
#include "contour/image_io.hpp"

#include "bench_main.hpp"

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <vector>

namespace {

std::vector<uint8_t> make_jpeg(int width, int height)
{
    cv::Mat page(height, width, CV_8UC3, cv::Scalar(225, 230, 235));
    for (int i = 0; i < 40; ++i)
        cv::line(page, {i * width / 40, 0}, {width - i * width / 60, height}, cv::Scalar(30, 30, 30), 3);
    cv::randn(page, cv::Scalar::all(200), cv::Scalar::all(12));
    std::vector<uint8_t> bytes;
    cv::imencode(".jpg", page, bytes, {cv::IMWRITE_JPEG_QUALITY, 90});
    return bytes;
}

void BM_decode_jpeg(benchmark::State& state)
{
    const int width = static_cast<int>(state.range(0));
    const int height = width * 3 / 4;
    const std::vector<uint8_t> bytes = make_jpeg(width, height);
    for (auto _ : state) {
        auto image = contour::decode_image(bytes);
        if (!image.ok()) state.SkipWithError(image.status().message().c_str());
        benchmark::DoNotOptimize(image);
    }
    state.counters["megapixels"] = width * double(height) / 1e6;
}
BENCHMARK(BM_decode_jpeg)->Arg(1600)->Arg(4000)->Unit(benchmark::kMillisecond);

}  // namespace

CONTOUR_BENCHMARK_MAIN()
