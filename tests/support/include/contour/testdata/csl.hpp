// OReX `.csl` files (Sawdayee et al.; ../shared/data/orex):
//
//   CSLC
//   <planes> <labels>
//   per plane:      id <vertices> <components> A B C D    plane: A x + B y + C z + D = 0
//                   x y z                                 per vertex
//   per component:  n[h<parent>] label i0 ... i(n-1)      a closed loop; h marks a hole inside loop <parent>
//
// Outward is worked out from each loop's signed area in its plane, not from
// the file's stated winding: away from an outer loop's interior, into a hole.
#pragma once

#include "contour/status.hpp"
#include "contour/testdata/reference_set.hpp"

#include <string>
#include <string_view>

namespace contour::testdata {

// One closed polyline per loop; description says "hole" for holes.
Result<ReferenceSet> load_csl(const std::string& path);
Result<ReferenceSet> parse_csl(std::string_view text, std::string_view name);

}  // namespace contour::testdata
