// Multitopo `.contour` files (Huang, Ju et al. 2017; ../shared/data/multitopo):
//
//   <planes>
//   per plane:  a b c d            plane: normal (a, b, c); the sign of d differs between files
//               <vertices> <edges>
//               x y z              per vertex
//               v0 v1 labelA labelB  per edge: materials on the two sides, 0 = outside
//
// labelA lies on the side n x (v1 - v0) of the edge (n = (a, b, c)), labelB on
// the other: worked out from the data, see tests/support/README.md.
#pragma once

#include "contour/status.hpp"
#include "contour/testdata/reference_set.hpp"

#include <string>
#include <string_view>

namespace contour::testdata {

// Which material is the body: one label, or every label but 0.
inline constexpr int32_t kAllMaterials = -1;

// The boundary edges of the body (one side in it, the other not), chained into
// maximal polylines per plane; closed where they close. Outward: to the side
// that is not the body.
Result<ReferenceSet> load_multitopo(const std::string& path, int32_t material = kAllMaterials);
Result<ReferenceSet> parse_multitopo(std::string_view text, std::string_view name, int32_t material = kAllMaterials);

}  // namespace contour::testdata
