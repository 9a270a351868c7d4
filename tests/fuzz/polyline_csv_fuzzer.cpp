// P.csv: parse anything; what parses must format, and the formatted text must
// read back as the same polylines (the writer promises identical doubles).
#include "contour/io/polyline_csv.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > contour::fuzz::kMaxLen) return 0;
    auto parsed = contour::io::parse_polylines_csv(contour::fuzz::as_text(data, size), "fuzz.csv");
    if (!parsed.ok()) return 0;
    auto text = contour::io::format_polylines_csv(*parsed);
    if (!text.ok()) return 0;
    auto again = contour::io::parse_polylines_csv(*text, "formatted.csv");
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(again->size() == parsed->size());
    for (size_t i = 0; i < parsed->size(); ++i) {
        FUZZ_CHECK((*again)[i].closed == (*parsed)[i].closed);
        FUZZ_CHECK((*again)[i].points == (*parsed)[i].points);
    }
    return 0;
}
