// PINS.csv: parse anything; what parses must format and read back the same,
// and validating it against a small fixed set of polylines must not crash
// (the fuzz bytes pick ids and vertices, in range or not).
#include "contour/io/pins_csv.hpp"
#include "fuzz_support.hpp"

#include <vector>

namespace {

std::vector<contour::Polyline3> some_polylines() {
    contour::Polyline3 open;
    open.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    contour::Polyline3 closed;
    closed.points = {{0, 0, 10}, {2, 0, 10}, {2, 2, 10}, {0, 2, 10}};
    closed.closed = true;
    return {open, closed};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > contour::fuzz::kMaxLen) return 0;
    auto parsed = contour::io::parse_pins_csv(contour::fuzz::as_text(data, size), "fuzz.csv");
    if (!parsed.ok()) return 0;
    static const std::vector<contour::Polyline3> polylines = some_polylines();
    static_cast<void>(contour::io::validate_pins(*parsed, polylines, "fuzz.csv"));
    auto text = contour::io::format_pins_csv(*parsed);
    if (!text.ok()) return 0;
    auto again = contour::io::parse_pins_csv(*text, "formatted.csv");
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(again->size() == parsed->size());
    for (size_t i = 0; i < parsed->size(); ++i) {
        FUZZ_CHECK((*again)[i].polyline_id == (*parsed)[i].polyline_id);
        FUZZ_CHECK((*again)[i].vertex == (*parsed)[i].vertex);
        FUZZ_CHECK((*again)[i].normal == (*parsed)[i].normal);
    }
    return 0;
}
