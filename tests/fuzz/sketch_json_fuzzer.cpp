// SKETCH.json: the strict JSON reader must refuse or accept anything without
// crashing, and whatever description it accepts (any numbers the fuzzer put
// there) must place a few fixed lines or refuse them, never give a
// non-finite mine-grid point.
#include "contour/georef/georeference.hpp"
#include "contour/georef/sketch_json.hpp"
#include "fuzz_support.hpp"

#include <vector>

namespace {

std::vector<contour::Polyline2> some_lines() {
    contour::Polyline2 open;
    open.points = {{10, 20}, {400, 30}, {800, 900}};
    contour::Polyline2 closed;
    closed.points = {{100, 100}, {200, 100}, {200, 200}};
    closed.closed = true;
    closed.id = 1;
    return {open, closed};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > contour::fuzz::kMaxLen) return 0;
    auto sketch = contour::georef::parse_sketch_json(contour::fuzz::as_text(data, size), "SKETCH.json");
    if (!sketch.ok()) return 0;
    static const std::vector<contour::Polyline2> lines = some_lines();
    auto placed = contour::georef::georeference(*sketch, lines);
    if (!placed.ok()) return 0;
    FUZZ_CHECK(placed->polylines.size() == lines.size());
    for (const auto& polyline : placed->polylines) {
        for (const auto& point : polyline.points) FUZZ_CHECK(point.allFinite());
    }
    return 0;
}
