// N.csv: the reader must refuse or accept anything without crashing, and what
// it accepts must keep its documented order (contiguous ids, vertex 0, 1, ...).
#include "contour/io/normals_csv.hpp"
#include "fuzz_support.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > contour::fuzz::kMaxLen) return 0;
    auto parsed = contour::io::parse_normals_csv(contour::fuzz::as_text(data, size), "fuzz.csv");
    if (!parsed.ok()) return 0;
    for (size_t i = 0; i < parsed->size(); ++i) {
        const auto& row = (*parsed)[i];
        FUZZ_CHECK(row.position.allFinite() && row.normal.allFinite());
        if (i == 0 || row.polyline_id != (*parsed)[i - 1].polyline_id) {
            FUZZ_CHECK(row.vertex == 0);
        } else {
            FUZZ_CHECK(row.vertex == (*parsed)[i - 1].vertex + 1);
        }
    }
    return 0;
}
