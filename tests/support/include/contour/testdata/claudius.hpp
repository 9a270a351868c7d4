// Claudius (Loop3D ImplicitBenchmark; ../shared/data/implicit-benchmark):
// seismic horizon picks on a vertical section, mine-grid-sized coordinates
// (northing ~7.8e6 m, Z = -3 x two-way time, positive up).
//
//   claudius-<S>Section.csv   X;Y;Z;Strati;Cutoff             horizon picks (Strati: 0 top ... 330 bottom)
//   claudius-Dips.csv         X;Y;Z;OrientX;OrientY;OrientZ;Cutoff  gradient of Strati: points down
//
// Cutoff (a random number for decimation) is ignored.
#pragma once

#include "contour/status.hpp"
#include "contour/testdata/reference_set.hpp"

#include <string>
#include <string_view>

namespace contour::testdata {

// One open polyline per (section file, Strati value), ordered along the
// section's horizontal direction. outward_in_plane: the in-section normal on the
// younger, upper side. orientations: the dips, negated so that they point up,
// to the younger side.
Result<ReferenceSet> load_claudius(const std::string& directory);

// The parts, for in-memory tests; name (a file name) appears in messages and
// descriptions. Each section gets the next plane_index.
Status parse_claudius_section(std::string_view text, std::string_view name, ReferenceSet& set);
Status parse_claudius_dips(std::string_view text, std::string_view name, ReferenceSet& set);

}  // namespace contour::testdata
